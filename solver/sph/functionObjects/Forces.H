/*---------------------------------------------------------------------------*\
  twoPhaseSph: Forces

  The fluid's force and moment on a rigid body of constant/motionProperties
  (RigidBodies.H), or on wall patches, fixed or moving with the tank, in the
  layout of OpenFOAM's forces function object:

      wedgeForces
      {
          type            forces;
          body            wedge;        // a body of constant/motionProperties
          executeControl  timeStep;
          executeInterval 10;
      }
      wallForces
      {
          type            forces;
          patches         (rightWall);  // patches of system/boundaryDict
          CofR            (3.22 0);     // moments about it; default (0 0)
      }

  `body` and `patches` exclude each other; a body's own patch is refused
  under `patches` (its load is the body's).

  Output, postProcessing/<name>/<startTime>/:
  - forces.dat: total_x total_y total_z pressure_x pressure_y pressure_z
    viscous_x viscous_y viscous_z [N/m] (z: 0 in 2D), the reaction of the
    pair forces of the body's (the patches') particles on the fluid
    (pressure: eq. 4; viscous: artificial viscosity eq. 7 and laminar
    viscosity), WallLoads.H. It does not include the wall-penetration
    guard's corrections (WallPenetrationGuard.H), which are not forces of
    the pair loop;
  - moment.dat: the same columns for the moment about the body's centre of
    mass (patches: about CofR) [N m/m] (only z is not 0 in 2D);
  - bodyState.dat (bodies only): x y theta [m m rad] (centre of mass,
    rotation since t = 0), u v omega (free bodies: the leapfrog's half-step
    velocity V^{n+1/2} of the step just taken; prescribed ones: at the
    sample time), ax ay alpha (the acceleration of that step: F/M + g on
    free directions).
  The load is that of the last step's start level (as walls.dat of the
  energy function object); at the start time no step has evaluated it, so
  forces.dat and moment.dat begin with the first step (bodyState.dat with
  the start). probeParticles (saved times, no step) writes
  nan for the load and, from a state file, the free bodies' saved state;
  a prescribed body is only sampled during a run.
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObjectBase.H"

#include <string>
#include <vector>

namespace sph
{

class Forces : public FunctionObjectBase
{
public:
    static constexpr const char* typeName = "forces";

    Forces(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out);

protected:
    void sample(const SolverData& d) override;

    //- The patches whose load this object reads (empty for a body)
    std::vector<std::string> loadedPatches() const override { return patches_; }

private:
    std::string body_;
    std::vector<std::string> patches_;
    Vector2 cofR_{0, 0};
    void samplePatches(const SolverData& d);
    SampleTable* forces_ = nullptr;
    SampleTable* moment_ = nullptr;
    SampleTable* state_ = nullptr;
};

} // namespace sph
