/*---------------------------------------------------------------------------*\
  twoPhaseSph: BoundaryTreatment

  How wall (and body) particles get their pressure and density each step,
  chosen by `boundary { type ...; }` in system/sphSchemes:

  - dynamic               DynamicBoundary_GomezGesteira2004.H
  - pressureInterpolation PressureInterpolationBoundary_Gong2016.H

  One virtual call per step (not per pair): the stage, not the hot loop.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SolverData.H"

#include <memory>
#include <string>

namespace sph
{

class BoundaryTreatment
{
public:
    virtual ~BoundaryTreatment() = default;
    virtual std::string name() const = 0;
    //- Called once after the particles are loaded (walls do not change)
    virtual void init(SolverData&) {}
    //- Set p and rhon (and c) of every wall particle at level n; the fluid's
    //  p and rhon are already set and the cell list is current.
    virtual void updateWalls(SolverData&) = 0;
    //- Whether wall densities follow the continuity equation (eq. 3)
    virtual bool wallsIntegrateDensity() const = 0;
};

std::unique_ptr<BoundaryTreatment> makeBoundaryTreatment(BoundaryType t);

} // namespace sph
