/*---------------------------------------------------------------------------*\
  twoPhaseSph: Probes

  Point probes, as OpenFOAM's `probes`: the value of fields at fixed points,
  by the kernel-weighted Shepard interpolation over the fluid particles b
  (all phases) within the kernel support (2h) of the probe point a:

      f(r_a) = sum_b f_b W_ab V_b / sum_b W_ab V_b,   V_b = m_b / rho_b

  This reproduces a constant field exactly and a linear field up to the
  first moment of the particles in the support: on a full regular lattice
  that is a lattice-aliasing residue (hydrostatics, cubic spline, h = 1.3
  dx: below 0.004 rho g dx), but where the support is cut by the free
  surface or a wall the average is taken over particles on one side only:
  in hydrostatics 1 dx below the free surface p is too high by 0.1 rho g dx
  (0.3 rho g dx at dx/2), and at a point on a wall too low by 0.6 rho g dx
  (see wallProbes). A probe with no fluid particle within 2h gives NaN
  (written "nan", as OpenFOAM does).

      wallPressure
      {
          type            probes;
          fields          (p U);
          probeLocations  ((0 0.2) (0.5 0.3));  // (x y) [m]
          wallProbes      on;                   // default off
      }

  fields: p [Pa], rho [kg/m^3], U (or u) [m/s] (two columns per probe,
  <probe>_x and <probe>_y; the stored leapfrog velocity u^{n-1/2}), phase
  (volume fraction of the liquid, the phase with the largest rho0) and
  alpha.<phaseName> (volume fraction of that phase: Shepard interpolation of
  its indicator function). One file per field,
  postProcessing/<name>/<startTime>/<field>:

      # Probe 0 (0 0.2)
      # Probe 1 (0.5 0.3)
      # Time              0                 1

  wallProbes on: pressure sensors mounted on a wall. A probe whose point
  lies within 0.5 dx of a wall (or body) surface - the surface as given by
  the wall particles' foot points (wx, wy) and normals (nx, ny) - also uses
  the wall particles of layer 0 within 2h for the pressure:

      p(r_a) = sum_{b fluid or wall layer 0} p_b W_ab V_b / sum W_ab V_b

  The layer-0 wall particles sit dx/2 behind the surface and the first
  fluid row dx/2 in front of it, so the average is centred much closer to
  the surface: in hydrostatics the error at a wall point drops from
  -0.6 rho g dx (fluid only) to -0.1 rho g dx (cubic spline, h = 1.3 dx;
  unit test ProbeTest.C). The wall
  particles' pressure comes from the boundary treatment (dynamic: their EOS;
  pressureInterpolation: eq. 15 of Gong et al. 2016). The other fields use
  the fluid particles only. A wall probe stays NaN while no fluid is within
  2h (a dry sensor). A wall probe is attached to its nearest layer-0 wall
  particle when the function object is constructed and moves with it
  (sensors on a rolling or surging tank, on a falling wedge); for a fixed
  wall it stays where it was put. Probes further from a wall are fixed in
  space, as in OpenFOAM, unless `frame tank;` (SamplingFrame.H) fixes them
  to the moving tank: probeLocations are then tank-frame coordinates (the
  geometry's at t = 0), as for the gauges of an experiment. Velocities are
  always written in the lab frame.

      frame           lab;                  // lab (default) | tank

  interpolationScheme MLS (default shepard; beyond OpenFOAM's probes, issue
  13): p, rho and U from a first-order moving-least-squares fit of the fluid
  particles alone (the density re-initialisation's MLS), exact for a linear
  field also where a wall or the free surface cuts the support: at a wall
  point the hydrostatic pressure is read to round-off whatever the wall
  particles hold, so wall treatments are compared on one sensor (with
  wallProbes on the probe still follows its wall, but no wall particle
  enters). Where the fit is ill-conditioned (a few particles at a splash's
  tip) the Shepard value is kept. Phase fractions stay Shepard averages (in
  [0, 1]).
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObjectBase.H"
#include "ParticleSubsetSearch.H"
#include "SamplingFrame.H"

#include <cstdint>
#include <string>
#include <vector>

namespace sph
{

class Probes : public FunctionObjectBase
{
public:
    static constexpr const char* typeName = "probes";

    Probes(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out);

    //- Field names accepted in `fields` (besides alpha.<phase>)
    static const std::vector<std::string>& fieldNames();

    //- Current probe locations in the lab (wall probes follow their wall,
    //  tank-frame probes the tank)
    const std::vector<Vector2>& locations() const { return locations_; }
    //- Whether probe i is a wall probe
    bool isWallProbe(std::size_t i) const { return anchors_[i].id >= 0; }

    //- Values of the last sample: field k (in the order of `fields`),
    //  probe i; two values per probe (x, y) for U
    const std::vector<std::vector<double>>& lastValues() const { return values_; }

protected:
    void sample(const SolverData& d) override;

private:
    enum class Kind { p, rho, U, alpha };
    struct Field { std::string name; Kind kind; int phase; SampleTable* table; };
    //- Attachment of a wall probe: r = x_b + s t_b + q n_b, t = (-n_y, n_x)
    struct Anchor { std::int64_t id = -1; double s = 0, q = 0; };

    std::vector<Field> fields_;
    SamplingFrame frame_;
    std::vector<Vector2> given_;       //!< probeLocations as given (in frame_)
    std::vector<Vector2> locations_;   //!< where they are now (lab)
    std::vector<Anchor> anchors_;
    std::vector<std::vector<double>> values_;
    bool mls_ = false;                 //!< interpolationScheme MLS
    ParticleSubsetSearch fluid_, wall_;

    void attachToWalls(const SolverData& d, const Dictionary& dict);
    //- One output table per field, headed by the probes' locations and kinds
    void addTables();
    void moveWithWalls(const SolverData& d);
};

} // namespace sph
