/*---------------------------------------------------------------------------*\
  twoPhaseSph: Extremes

  Bounding box of the fluid particles (all phases, or one phase): the front
  position of a dam break (xMax, compared with Martin & Moyce 1952), the
  run-up height on a wall (yMax), the spread of a splash.

      front
      {
          type            extremes;
          phase           water;        // optional; default all fluid
      }

  Output postProcessing/<name>/<startTime>/extremes.dat with the columns
  xMin xMax yMin yMax [m] (particle centres; NaN when there is no fluid
  particle of the phase).
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObjectBase.H"

#include <string>
#include <vector>

namespace sph
{

class Extremes : public FunctionObjectBase
{
public:
    static constexpr const char* typeName = "extremes";

    Extremes(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out);

    //- xMin xMax yMin yMax of the last sample
    const std::vector<double>& lastValues() const { return values_; }

protected:
    void sample(const SolverData& d) override;

private:
    int phase_ = -1;    //!< -1: all fluid
    SampleTable* table_ = nullptr;
    std::vector<double> values_;
};

} // namespace sph
