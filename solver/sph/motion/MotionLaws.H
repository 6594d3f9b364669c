/*---------------------------------------------------------------------------*\
  twoPhaseSph: MotionLaws

  The motion laws of MotionLaw.H. Oscillations start with the ramp
      r(t) = (1 - cos(pi t / T_r)) / 2 for t < T_r, else 1   (rampTime T_r)
  and give exact derivatives (the ramp's included), so that walls carry
  their exact velocity and acceleration (the pressure-interpolation boundary
  uses the effective gravity g - a_wall). A table holds its end values
  before the first and after the last row, at rest.
\*---------------------------------------------------------------------------*/
#pragma once

#include "MotionLaw.H"

namespace sph
{

//- Amplitude, frequency and ramp of an oscillation, q(t) = r(t) A f(omega t)
class Oscillation : public MotionLaw
{
protected:
    double amplitude_ = 0, omega_ = 0, rampTime_ = 0;
    bool cosine_ = false;

    //- Reads amplitude, omega or period, rampTime
    explicit Oscillation(const Dictionary& d);
    //- q, q', q'' at time t
    void value(double t, double& q, double& q1, double& q2) const;
};

class OscillatingLinear : public Oscillation
{
    Vector2 direction_{1, 0};

public:
    static constexpr const char* typeName = "oscillatingLinear";
    static std::vector<std::string> coefficientKeys()
    {
        return {"amplitude", "omega", "period", "direction", "function", "rampTime"};
    }
    OscillatingLinear(const Dictionary& d, const std::filesystem::path&);
    std::string name() const override { return typeName; }
    RigidState state(double t) const override;
};

class OscillatingRotating : public Oscillation
{
    Vector2 origin_{0, 0};

public:
    static constexpr const char* typeName = "oscillatingRotating";
    static std::vector<std::string> coefficientKeys()
    {
        return {"amplitude", "omega", "period", "origin", "rampTime"};
    }
    OscillatingRotating(const Dictionary& d, const std::filesystem::path&);
    std::string name() const override { return typeName; }
    RigidState state(double t) const override;
    Vector2 origin() const override { return origin_; }
};

class TableMotion : public MotionLaw
{
public:
    //- Natural cubic spline through (t_i, f_i)
    struct Spline
    {
        std::vector<double> t, f, m;   //!< knots, values, second derivatives
        void fit(std::vector<double> tt, std::vector<double> ff);
        //- value, first and second derivative at s (held constant outside)
        void eval(double s, double& v, double& d1, double& d2) const;
    };

private:
    Vector2 origin_{0, 0};
    Spline tx_, ty_, tth_;

public:
    static constexpr const char* typeName = "table";
    static std::vector<std::string> coefficientKeys() { return {"file", "origin"}; }
    //- Reads the rows of `file` (relative to caseDir): t x y theta [s m m rad]
    TableMotion(const Dictionary& d, const std::filesystem::path& caseDir);
    std::string name() const override { return typeName; }
    RigidState state(double t) const override;
    Vector2 origin() const override { return origin_; }
};

class ConstantVelocity : public MotionLaw
{
    Vector2 velocity_{0, 0};

public:
    static constexpr const char* typeName = "constantVelocity";
    static std::vector<std::string> coefficientKeys() { return {"velocity"}; }
    ConstantVelocity(const Dictionary& d, const std::filesystem::path&);
    std::string name() const override { return typeName; }
    RigidState state(double t) const override;
};

} // namespace sph
