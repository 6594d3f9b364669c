/*---------------------------------------------------------------------------*\
  twoPhaseSph: PressureInterpolationBoundary_Gong2016

  The improved dynamic boundary of Gong et al. (2016), their Fig. 1 and
  eq. (15). Wall particles keep their positions (or prescribed motion) like
  dynamic-boundary particles, but their pressure is interpolated from the
  fluid next to the wall instead of coming from their own continuity
  equation:

  1. The wall surface (the gmsh curve) is divided into segments dS_i, time-
     independent: one per first-layer wall particle, centred on its foot
     point, of length dx along the wall (the paper: "characteristic length
     proportional to the smoothing length"; dx = h / hByDx).
  2. Every fluid particle a within the projection distance d (default 3h,
     the paper's value) of the wall, measured along the segment's normal, and
     whose foot falls inside segment i, is projected onto it; the projected
     pressure adds the hydrostatic part, P_proj = P_a + rho_a g_eff.(r_proj
     - r_a), with g_eff = g - a_wall for accelerating walls.
     P_i is the arithmetic mean of the projected pressures in segment i.
  3. Eq. (15): P_B = sum_i P_i dS_i / sum_i dS_i over the segments of the
     sensor S_sensor of wall particle B that hold at least one projected
     point: the segments of the same wall patch whose centres lie within
     sensorRadius (default 2h) of B's foot point.
  4. Resolved ambiguity (several wall layers): the paper gives the pressure
     "at the boundary". A particle of layer k lies (k + 1/2) dx inside the
     wall, so with `layerExtrapolation on` (default) we continue the
     hydrostatic profile into the wall, P_B += rhobar g_eff.(r_B - r_foot),
     rhobar the mean density of the projected particles. Without it a still
     water column sinks by a fraction of dx until the wall pressures rise.
  5. The wall particle's density follows from P_B through the EOS of the
     wall particle's phase (a two-phase case gives each phase its own).
  A wall particle with no fluid in its sensor gets P = chi and rho = rho0.
  6. Resolved ambiguity (two phases): eq. (15) averages "the nearby fluid
     particles", whatever their phase, so where water and air meet at a wall
     the air sees the water's pressure: in the still two-layer column the
     side wall next to the air's bottom rows carries the mean of two water
     and three air segments, ~200 Pa above the air (chi + 4 Pa), which
     pushes the air off the wall at ~3,000 m/s^2 (dp / (rho_air h)). That is
     the paper's reading (default). With `perPhase on` each phase k gets its
     own P_B^k: the mean of phase k's projected pressures in B's segments,
     each carried hydrostatically from its segment's centre to B,
     P_i^k + rho_i^k g_eff.(r_B - r_i) (r_B the foot point without
     layerExtrapolation), weighted by the segment's count of phase-k
     particles (a segment that holds one air particle next to the water
     counts as one particle, not as a segment). The carry matters at a phase boundary:
     there a sensor holds phase k's segments on one side of B only, and
     their plain mean is the pressure ~h away (measured: the water's top
     row then sees the side wall above it ~240 Pa too high and the air
     creeps down into the corner). A phase whose particles reach none of
     B's segments sees P_B. The wall particle's own P (written, and read
     by the wall probes) and density stay eq. (15) over all phases; the
     pair terms of a phase-k particle use P_B^k (WallPhaseStates.H).

  Reference: K. Gong, S. Shao, H. Liu, B. Wang, S.-K. Tan (2016), Two-phase
  SPH simulation of fluid-structure interactions, J. Fluids Struct. 65,
  155-179, section "Improved Solid Boundary Treatment", eq. (15).
\*---------------------------------------------------------------------------*/
#pragma once

#include "BoundaryTreatment.H"

#include <cstdint>
#include <vector>

namespace sph
{

class PressureInterpolationBoundary_Gong2016 : public BoundaryTreatment
{
    std::vector<std::int64_t> segmentIds_;        //!< id of the layer-0 particle of each segment
    std::vector<std::uint32_t> sensorStart_;      //!< CSR over wall particle ids
    std::vector<std::uint32_t> sensorSegments_;
    std::vector<double> segP_, segRho_;
    std::vector<std::uint32_t> segCount_;
    std::vector<std::int64_t> wallIds_;           //!< ids of all wall particles
    double segLength_ = 0.0, distance_ = 0.0;
    // coefficients (the boundary dictionary; see the header for defaults)
    double projectionDistance_ = 3.0;   //!< d / h of eq. (15) and Fig. 1: the paper's 3h
    double sensorRadius_ = 2.0;         //!< S_sensor half length / h
    bool layerExtrapolation_ = true;    //!< hydrostatic continuation to each wall layer
    bool perPhase_ = false;             //!< each phase's own eq. (15) (point 6 of the header)
    static constexpr std::size_t maxPhases = 8;
    std::size_t nPhases_ = 1;           //!< > 1: perPhase with several phases
    std::vector<double> segPk_, segRhok_;   //!< per segment and phase (perPhase)
    std::vector<std::uint32_t> segCountk_;
    std::vector<double> segFx_, segFy_;     //!< segment centres (perPhase)

    //- Steps 1-2: the mean projected pressure and density of each segment
    void projectOntoSegments(const SolverData& d);
    //- Steps 3-5: eq. (15) for every wall particle: p, rho and c
    void interpolateWallPressures(SolverData& d) const;

public:
    static constexpr const char* typeName = "pressureInterpolation";
    static std::vector<std::string> coefficientKeys()
    {
        return {"projectionDistance", "sensorRadius", "layerExtrapolation", "perPhase"};
    }
    //- Reads projectionDistance (default 3, 0.5..10), sensorRadius (2,
    //  0.1..10), layerExtrapolation (on), perPhase (off)
    explicit PressureInterpolationBoundary_Gong2016(const Dictionary& coeffs);

    std::string name() const override { return typeName; }
    double projectionDistance() const { return projectionDistance_; }
    void init(SolverData& d) override;
    void updateWalls(SolverData& d) override;
    bool wallsIntegrateDensity() const override { return false; }
    //- A wall particle's sensor: segments within sensorRadius of its foot, each
    //  fed by the fluid within the projection distance (and half a segment
    //  along it)
    double fluidReach(const SolverData& d) const override
    {
        return maxWallDepth(d.p) + sensorRadius_ * d.schemes.h + segLength_ + distance_ + d.schemes.support();
    }

    std::size_t nSegments() const { return segmentIds_.size(); }
};

} // namespace sph
