/*---------------------------------------------------------------------------*\
  twoPhaseSph: RigidBodies

  Rigid bodies made of boundary particles (a wedge entering water), driven
  by the fluid or moved by a prescribed motion, from the `bodies`
  dictionary of constant/motionProperties:

      bodies
      {
          wedge
          {
              patches         (wedge);      // wall/body patches of system/boundaryDict
              centreOfMass    (3 4.3);      // at t = 0 [m]
              dofs            (y);          // free: any of x y rotation; () = held
              mass            241;          // [kg/m] (per unit depth); needed with x or y
              momentOfInertia 2.1;          // about the centre of mass [kg m^2/m]; with rotation
              velocity        (0 -6.15);    // at t = 0 [m/s]; default (0 0)
              angularVelocity 0;            // at t = 0 [rad/s]; default 0
              // or, instead of dofs/mass/...: a prescribed motion (the types of
              // PrescribedMotion.H, e.g. constant-velocity entry):
              // motion { type constantVelocity; velocity (0 -6.15); }
          }
      }

  The fluid's load on a body is the reaction of the pair forces of its
  particles on the fluid particles (pair term WallLoads.H):
  F = -sum_a m_a sum_{b in body} a_ab, moment M = -sum_a m_a sum_b
  (r_b - X) x a_ab about the centre of mass X, pressure (eq. 4) and viscous
  (artificial, eq. 7, and laminar) parts kept apart. So the fluid's and the
  bodies' momentum change only by gravity and the fixed walls, to rounding
  (SolverTest FreeBodyConservesMomentum).

  A free body follows the fluid's leapfrog (eqs. 11-13), with its own
  acceleration A^n = F^n / M + g on its free directions (held ones: 0) and
  angular acceleration M^n / I:
      V^{n+1/2} = V^{n-1/2} + (dt^{n-1} + dt^n)/2 A^n,  X^{n+1} = X^n + dt^n V^{n+1/2}
  and the same for the angle. Its particles are moved rigidly,
  r <- X^{n+1} + R(dtheta) (r - X^n) (normals and foot points with them).
  The particles carry the body's velocity predicted to the next level,
  V^{n+1/2} + dt^n/2 A^n (as the fluid's u^n in preSolve), plus omega x r;
  and its acceleration A^n (+ rotation terms), one step behind: the
  pressure-interpolation boundary's effective gravity g - a_wall (eq. 15)
  uses it, as the fluid's acceleration at the new level is not known before
  the forces are.

  A prescribed body moves with its PrescribedMotion (X and the angle exact
  at every time); its load is computed the same way (the force on a wedge
  entering at constant speed).

  Cost: advance() finds a body's particles by a scan of the particle arrays
  (a kind and group test per particle, per body and step); the cell sort
  reorders the arrays, so an index list would have to be rebuilt after
  every sort. Measured (callgrind, zhao1996 -test, one body): the scans are
  below 1 % of a step, the load sum collectLoads 1.0 %; with many bodies a
  list rebuilt after the sort would pay.

  Restart: centre, angle and the half-step velocities are kept in the state
  file (StateInfo::bodies); a body missing from it starts from the
  dictionary (a state file of makeBoundaryParticles).
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"
#include "PrescribedMotion.H"
#include "SolverData.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

class RigidBodies
{
public:
    struct Body
    {
        std::string name;
        std::vector<char> groups;        //!< per wall group: belongs to the body
        bool prescribed = false;
        PrescribedMotion motion;         //!< prescribed bodies
        Vector2 X0{0, 0};                //!< centre of mass at t = 0
        bool freeX = false, freeY = false, freeRotation = false;
        double mass = 0, inertia = 0;
        Vector2 V0{0, 0};
        double omega0 = 0;
    };

private:
    std::vector<Body> bodies_;

    //- Prescribed body j's kinematics at time t into d.bodies[j]
    void setPrescribedState(SolverData& d, std::size_t j, double t) const;
    //- Velocity and acceleration of body j's particles from d.bodies[j]
    //  (prediction dtHalf ahead for free bodies)
    void setParticleKinematics(SolverData& d, std::size_t j, double dtHalf) const;

public:
    //- Read the `bodies` of constant/motionProperties (none if absent)
    static RigidBodies read(const std::filesystem::path& caseDir, const std::vector<std::string>& groupNames);
    static RigidBodies fromDictionary(const Dictionary& motionProperties, const std::vector<std::string>& groupNames,
                                      const std::filesystem::path& caseDir = ".");

    bool active() const { return !bodies_.empty(); }
    std::size_t size() const { return bodies_.size(); }
    const Body& body(std::size_t j) const { return bodies_[j]; }

    //- The wall groups that belong to some body
    std::vector<char> bodyGroups(std::size_t nGroups) const;

    //- Set up d.bodies (from d.info.bodies when the state file has them, else
    //  from the dictionary), d.bodyOfGroup, and the particles' kinematics
    void init(SolverData& d);

    //- The fluid's load on each body from d.loadShare, slots 0 .. size() - 1
    //  (WallLoads.H; serial: the same sum
    //  at any thread count)
    void collectLoads(SolverData& d) const;

    //- Move the bodies from t to t + dt: kick with dtAvg = (dt^{n-1} + dt)/2
    //  and drift free bodies, move prescribed ones; their particles follow;
    //  d.info.bodies is updated for a state file
    void advance(SolverData& d, double t, double dt, double dtAvg) const;
};

} // namespace sph
