/*---------------------------------------------------------------------------*\
  twoPhaseSph: PrescribedMotion

  Rigid prescribed motion of wall patches (a sloshing tank), from
  constant/motionProperties:

      motion
      {
          type        oscillatingLinear;   // none | oscillatingLinear | oscillatingRotating
                                           // | table | constantVelocity
          patches     (tank);              // optional: default every wall patch
          // oscillatingLinear:   X(t) = r(t) A f(omega t) e,  f = sin or cos
          amplitude   0.032;               // A [m]
          omega       4.8332;              // [rad/s] (or: period [s])
          direction   (1 0);               // e, normalised
          function    cos;                 // sin | cos; default sin
          // oscillatingRotating: theta(t) = r(t) theta0 sin(omega t) about origin
          // origin (0.5 0); amplitude 0.05;  (theta0 [rad])
          rampTime    0;                   // T_r [s]; r(t) = (1 - cos(pi t/T_r))/2 for t < T_r, else 1
          // constantVelocity: X(t) = velocity t; velocity (0 -6.15); (no ramp)
          // table: file "constant/tankMotion.dat"; origin (0.5 0);
          //   columns t x y theta (s, m, m, rad), '#' comments; X = (x, y), theta
          //   about origin, natural cubic splines in t (continuous accelerations);
          //   before the first / after the last row the end values hold, at rest
      }

  The law of each type is a class of MotionLaws.H, chosen from the table in
  MotionLaw.C; this class moves the patches with it.

  The geometry made by makeBoundaryParticles is the position at t = 0: the
  walls move by X(t) - X(0) and turn by theta(t) - theta(0) about the moving
  origin, so X = A cos(omega t) starts at rest where the geometry is.
  Positions, normals and foot points are advanced step by step with the
  exact increments (a restart continues bitwise); velocities and
  accelerations are the exact derivatives at each time (centripetal and
  tangential terms included), so the pressure-interpolation boundary can
  use the effective gravity g - a_wall.

\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"
#include "MotionLaw.H"
#include "SolverData.H"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sph
{

//- The rigid map of the tank frame at one time: r = c + R (r0 - o)
struct RigidMap
{
    double cosT = 1, sinT = 0;   //!< R: rotation by theta(t) - theta(0)
    Vector2 o{0, 0}, c{0, 0};    //!< origin at t = 0 and now
    Vector2 toLab(const Vector2& r0) const
    {
        const double rx = r0[0] - o[0], ry = r0[1] - o[1];
        return {c[0] + cosT * rx - sinT * ry, c[1] + sinT * rx + cosT * ry};
    }
    Vector2 toTank(const Vector2& r) const
    {
        const double rx = r[0] - c[0], ry = r[1] - c[1];
        return {o[0] + cosT * rx + sinT * ry, o[1] - sinT * rx + cosT * ry};
    }
};

class PrescribedMotion
{
    std::shared_ptr<const MotionLaw> law_;   //!< null: no motion
    Vector2 origin_{0, 0};                   //!< the law's origin at t = 0
    bool explicitPatches_ = false;       //!< patches given (not the default: every wall patch)
    std::vector<char> moves_;            //!< per group

    //- The moving patches: `patches`, or every wall patch
    void readPatches(const Dictionary& d, const std::vector<std::string>& groupNames);

public:
    static PrescribedMotion read(const std::filesystem::path& caseDir, const std::vector<std::string>& groupNames);
    //- caseDir resolves a table's file name
    static PrescribedMotion fromDictionary(const Dictionary& d, const std::vector<std::string>& groupNames,
                                           const std::filesystem::path& caseDir = ".");

    //- One motion dictionary (the `motion` of motionProperties or of a body;
    //  withPatches: a `patches` key is allowed)
    static PrescribedMotion fromMotionDict(const Dictionary& d, const std::vector<std::string>& groupNames,
                                           const std::filesystem::path& caseDir, bool withPatches);

    //- Move exactly these groups (a body's patches)
    void moveOnly(const std::vector<char>& groups);
    //- Do not move these groups (the bodies' patches) when the patches were
    //  the default; FatalError when they were listed explicitly
    void exclude(const std::vector<char>& groups, const std::vector<std::string>& groupNames);

    bool active() const { return law_ != nullptr; }
    //- The law's type name ("none" without motion)
    std::string type() const { return law_ ? law_->name() : "none"; }
    const Vector2& origin() const { return origin_; }

    //- Displacement of the origin and rotation at time t, with derivatives
    RigidState state(double t) const { return law_ ? law_->state(t) : RigidState{}; }

    //- The tank frame: a point r0 given in the geometry's coordinates (the
    //  walls' position at t = 0) is at toLab(r0, t) at time t:
    //      r = c(t) + R(theta(t) - theta(0)) (r0 - origin),
    //      c(t) = origin + X(t) - X(0)
    //  (the identity without motion). toTank is its inverse.
    RigidMap frameAt(double t) const;
    Vector2 toLab(const Vector2& r0, double t) const { return frameAt(t).toLab(r0); }
    Vector2 toTank(const Vector2& r, double t) const { return frameAt(t).toTank(r); }

    bool moves(int group) const { return group >= 0 && group < static_cast<int>(moves_.size()) && moves_[group]; }

    //- Set wall velocities and accelerations (P.u, P.v, P.ax, P.ay) at time t
    void setKinematics(SolverData& d, double t) const;

    //- Move the walls from t to t + dt (positions, normals, foot points),
    //  then set their kinematics at t + dt
    void advance(SolverData& d, double t, double dt) const;
};

} // namespace sph
