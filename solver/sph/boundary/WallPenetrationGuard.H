/*---------------------------------------------------------------------------*\
  twoPhaseSph: WallPenetrationGuard

  A kinematic safeguard beyond the paper: no fluid particle may come closer
  to a wall surface than minWallDistance (default 0.25 dx; a particle at
  rest sits 0.5 dx from it). After each position update, a fluid particle
  found closer than that to the surface element of a first-layer wall
  particle (foot point f, normal n, length dx) is put back on the minimum
  distance along n, and its velocity component into the wall is replaced by
  the wall's (an inelastic collision with the wall).

  Why: neither boundary treatment of Gong et al. (2016) guarantees non-
  penetration. The dynamic boundary repels through the density its
  particles build up; the pressure-interpolation boundary gives the wall the
  fluid's own (hydrostatically projected) pressure, so a particle driven at
  the wall in an impact (the jet running up the wall of the Zhou et al. dam
  break) meets no pressure rise and can cross the surface by a fraction of
  dx. The guard touches only such particles; in calm flow it never acts.
  `boundary { minWallDistance 0; }` switches it off.

  A segment reaches half way to the next first-layer particle of the same
  face (same patch, normals within 30 deg) on each side: dx/2 on a
  straight wall. Where it has no such neighbour (the end of a face: a
  corner, the end of an open curve) it reaches a whole dx, so the last
  dx/2 of a face is covered too. That matters at a body's sharp convex
  corner, where makeBoundaryParticles keeps only one of the two faces'
  first particles (the other is too close to it): without the extension
  the other face had no segment for its first dx (a wedge's apex:
  tests/regression/wedgeWagner.sh found a fluid particle inside).

  At an acute convex corner (a wedge's 30 deg chine) the body is thinner
  than dx/2 near the tip, no first-layer particle fits there, and the end
  segments stop 1.5-2.5 dx short of the corner: there an end segment
  reaches to the corner (where its face's line meets the other face's),
  for particles behind both faces only (inside the tip; one below the
  other face is in the fluid). Concave corners and right-angle or obtuse
  ones (the corner within dx) keep dx. tests/regression/
  gong2016LabTutorial.sh found an air particle 0.01 dx inside a chine's tip.

  Only particles at most 0.5 dx behind the minimum distance are corrected:
  those that can have crossed in the last step. A particle further behind a
  segment is on the far side of a thin body, not through it.

  Bookkeeping (issue 13): what the put-backs' velocity changes give the
  fluid, sum m du, is added to StateInfo::guardImpulse (walls.dat's
  guardImpulseX/Y: with the walls' impulse and gravity's it closes the
  fluid's momentum balance) and each correction to guardCorrections (the
  log's "guard" figure per step, the run summary's share of the fluid per
  step); both are in the state file, so a restart continues them.

  Serial loop over the wall segments, deterministic; cost ~ one box search
  per segment.
\*---------------------------------------------------------------------------*/
#pragma once

#include "SolverData.H"

#include <cstdint>
#include <vector>

namespace sph
{

class WallPenetrationGuard
{
    std::vector<std::int64_t> segmentIds_;   //!< ids of the layer-0 wall particles
    std::vector<double> reachMinus_, reachPlus_;   //!< per segment: extent along -t and +t, t = (-n_y, n_x)
    //- A face's end reaching an acute convex corner: in the segment's frame
    //  (t, n), the corner at corner t (corner < 0: the -t side) and the other
    //  face's normal (nbt, nbn)
    struct Tip
    {
        std::size_t segment;
        double corner, nbt, nbn;
    };
    std::vector<Tip> tips_;                        //!< sorted by segment
    double minWallDistance_ = 0.25;   //!< / dx (boundary/minWallDistance)
    double minDistance_ = 0.0, halfLength_ = 0.0, reach_ = 0.0;
    std::size_t corrections_ = 0;

    //- Each segment's reach along its face: half way to the same face's
    //  next segment (idx: particle index of segment k, byX: segments by x);
    //  endMinus/endPlus: no same-face neighbour on that side
    void faceReach(const ParticleSet& P, const std::vector<std::size_t>& idx, const std::vector<std::size_t>& byX,
                   std::vector<char>& endMinus, std::vector<char>& endPlus, double dx);
    //- A face's end that reaches an acute convex corner (the tips)
    void cornerReach(const ParticleSet& P, const std::vector<std::size_t>& idx, const std::vector<std::size_t>& byX,
                     const std::vector<char>& endMinus, const std::vector<char>& endPlus, double dx);

public:
    WallPenetrationGuard() = default;
    //- minWallDistance of the `boundary` dictionary of system/sphSchemes:
    //  default 0.25 dx, 0..0.5 (0: off); why 0.25 in the header
    explicit WallPenetrationGuard(const Dictionary& sphSchemes);
    double minWallDistance() const { return minWallDistance_; }

    void init(const SolverData& d);
    //- Correct positions and velocities after the drift of a step (the
    //  cell list is that of the step's start; the search reaches 2h further)
    void apply(SolverData& d);
    bool active() const { return minDistance_ > 0.0 && !segmentIds_.empty(); }
    //- Total number of corrections made so far
    std::size_t corrections() const { return corrections_; }
};

} // namespace sph
