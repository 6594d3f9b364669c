/*---------------------------------------------------------------------------*\
  twoPhaseSph: SpongeLayers

  Absorbing (sponge) layers beyond the paper's equations: named boxes next
  to chosen walls in which the fluid's velocity is damped smoothly towards
  zero, so that waves running into them are absorbed instead of reflected.
  Gong et al. (2016) put such a layer on the lateral walls of the wedge-
  entry tank (citing Gong et al. 2009) without giving its form; this is the
  usual velocity-damping zone, in system/sphSchemes:

      sponge
      {
          right
          {
              box         ((5 0) (7 1));   // or: min (5 0); max (7 1);
              towards     (1 0);           // the side where the damping grows
              strength    6;               // [1/s] the rate at the outer edge
          }
      }

  Rate. s is the distance from the box's inner edge along the unit vector t
  = towards / |towards|, over the box's width along t (the range of t.r over
  its corners), so s = 0 on the inner edge and 1 on the outer edge; the
  damping rate is

      beta(s) = strength f(s),   f(s) = s^2 (3 - 2 s)   (0 <= s <= 1)

  inside the closed box and 0 outside it. f rises from 0 with zero slope and
  reaches 1 with zero slope: across the zone beta and its gradient are
  continuous (the wave meets no sudden change at the inner edge), and beta
  is flat at its full value next to the wall. Which smooth profile matters
  little: the 1D linear shallow-water equations with the same damping of u
  (staggered grid, 5 mm), run for the regression test's tank, zone and wave
  packet, return 0.58 % of a plain wall's reflected energy with f at its
  best strength (6), 0.60 % with (1 - cos(pi s))/2 (within 0.011 of f),
  0.48 % with s (which has a kink at the inner edge) and 0.36 % with s^2 (at
  strength 8). f is chosen for its continuous derivative; it needs no cosine
  per particle.

  For a towards not along an axis the levels of s are lines normal to t and
  the ramp runs from the box's innermost corner to its outermost.
  Overlapping zones add their rates (the same as applying each zone's factor
  in turn). A particle beyond the outer edge is outside the box and
  undamped: let the box reach the wall (or pass it), and cover the water
  column up to above the highest surface.

  Damping. The velocity of every fluid particle (all phases) in a zone is
  multiplied by exp(-beta dt): the exact solution over dt of du/dt = -beta u,
  so the damping is stable at any beta dt and never reverses a velocity.
  The solver applies it after the leapfrog kick of eq. (12) and before the
  drift of eq. (13), at the positions of level n (those the accelerations
  were computed at), with dt the kick's interval dtAvg = (dt^{n-1} + dt^n)/2
  (the time between the stored half-step velocities u^{n-1/2} and
  u^{n+1/2}): the drift moves the particles with the damped velocity, so
  positions and velocities stay consistent and a restart is bitwise the
  same. Damping is towards zero velocity: a sponge is for fixed walls (in a
  moving tank the fluid next to the walls would be pulled to rest in the lab
  frame).

  Choosing the zone: a width of about one wavelength of the waves to absorb
  and a strength of one to two times their angular frequency omega. Measured
  (tests/regression/spongeWave.sh: a wave packet of wavelength 2 m, omega =
  4.4 rad/s, in water 0.2 m deep at dx = 0.02, a 2 m zone, the energy it
  returns as a fraction of what a plain wall returns): strength 1.5: 0.094,
  2: 0.074, 3: 0.042, 4: 0.058, 6: 0.059, 8: 0.064, 12: 0.077. Too weak lets
  the wave through to the wall and back; too strong reflects it at the
  zone's entrance. Between the two the figure is that of the SPH wave more
  than of the zone: the linear model above returns 0.006 at strength 6;
  most of the SPH figure comes back from the zone's first metre (a
  nonlinear crest, a/d = 0.2, at 10 particle rows), with the incident
  packet's tail (0.010) that the measurement window also holds.

  Cost: nothing without a sponge dictionary (active() is false: the solver
  skips it); otherwise one box test per fluid
  particle and zone per step, and an exp for those inside.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"

#include <cmath>
#include <string>
#include <vector>

namespace sph
{

class SpongeLayers
{
public:
    struct Zone
    {
        std::string name;
        Vector2 min{0, 0}, max{0, 0};   //!< box corners [m]
        Vector2 towards{1, 0};          //!< unit vector, inner edge -> outer edge
        double strength = 0.0;          //!< beta at the outer edge [1/s]
        double s0 = 0.0, width = 1.0;   //!< t.r at the inner edge, and the box's extent along t [m]
    };

    //- No zones: inactive
    SpongeLayers() = default;

    //- From the `sponge` sub-dictionary of system/sphSchemes: one sub-
    //  dictionary per zone (its name is a label). FatalError naming the file,
    //  line and key for a bad box, a zero `towards`, a negative strength, an
    //  unknown key or an entry that is not a zone sub-dictionary.
    static SpongeLayers fromDictionary(const Dictionary& spongeDict);

    //- A zone built in code (tests); towards need not be a unit vector
    static Zone makeZone(const std::string& name, Vector2 min, Vector2 max, Vector2 towards,
                         double strength);
    void add(const Zone& z) { zones_.push_back(z); }

    bool active() const { return !zones_.empty(); }
    const std::vector<Zone>& zones() const { return zones_; }

    //- The damping profile f(s): 0 at s <= 0, 1 at s >= 1, C1 in between
    static double profile(double s)
    {
        if (s <= 0.0) return 0.0;
        if (s >= 1.0) return 1.0;
        return s * s * (3.0 - 2.0 * s);
    }

    //- Damping rate beta at (x, y) [1/s]: the sum over the zones containing it
    double rate(double x, double y) const
    {
        double beta = 0.0;
        for (const Zone& z : zones_)
        {
            if (x < z.min[0] || x > z.max[0] || y < z.min[1] || y > z.max[1]) continue;
            const double s = (z.towards[0] * x + z.towards[1] * y - z.s0) / z.width;
            beta += z.strength * profile(s);
        }
        return beta;
    }

    //- The velocity factor exp(-rate dt) at (x, y): 1 outside every zone. The
    //  solver's kick loop multiplies each fluid particle's velocity by it,
    //  with the kick's dtAvg, between the kick and the drift (SphSolver.C)
    double factor(double x, double y, double dt) const
    {
        const double beta = rate(x, y);
        return beta > 0.0 ? std::exp(-beta * dt) : 1.0;
    }

private:
    std::vector<Zone> zones_;
};

} // namespace sph
