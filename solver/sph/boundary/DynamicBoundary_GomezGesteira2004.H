/*---------------------------------------------------------------------------*\
  twoPhaseSph: DynamicBoundary_GomezGesteira2004

  The "standard" dynamic boundary of Gong et al. (2016): wall particles obey
  the continuity equation (3) and the equation of state like fluid particles,
  but keep their prescribed position and velocity. The repulsion comes from
  the pressure that builds up as fluid approaches the wall.

  Reference: M. Gomez-Gesteira, R.A. Dalrymple (2004), Using a three-
  dimensional smoothed particle hydrodynamics method for wave impact on a
  tall structure, J. Waterway Port Coastal Ocean Eng. 130, 63-69.
\*---------------------------------------------------------------------------*/
#pragma once

#include "BoundaryTreatment.H"

namespace sph
{

class DynamicBoundary_GomezGesteira2004 : public BoundaryTreatment
{
public:
    static constexpr const char* typeName = "dynamic";
    static std::vector<std::string> coefficientKeys() { return {}; }
    explicit DynamicBoundary_GomezGesteira2004(const Dictionary&) {}

    std::string name() const override { return typeName; }
    void updateWalls(SolverData& d) override;
    bool wallsIntegrateDensity() const override { return true; }
};

} // namespace sph
