/*---------------------------------------------------------------------------*\
  twoPhaseSph: WaveGauges

  Free-surface elevation at vertical lines (wave gauges), as OpenFOAM's
  interfaceHeight: for the paper's sloshing (gauge 0.05 m from the left
  wall, Faltinsen et al. 2000) and dam-break gauges (Zhou et al. 1999).

  Method: along the vertical line x = x_g the kernel-summed colour of the
  liquid,

      C(y) = sum_b V_b W(|(x_g, y) - r_b|),   V_b = m_b / rho_b,

  over the particles b of the gauge's phase, is about 1 inside the liquid
  and 0 outside; it crosses 0.5 at the free surface (on a flat lattice
  exactly at the surface, half a spacing above the top particle row). The
  line is scanned from ymax downwards in steps of dx/4; the first sample
  with C >= 0.5 and the sample above it bracket the surface, whose
  elevation is then found by linear interpolation of C = 0.5 between them.
  Accuracy: the bracketing is exact to dx/4, the interpolation reduces the
  error to a small fraction of that on a smooth surface (unit tests: flat
  surface within dx/4, sloped surface within dx/2). Splashes and droplets
  above the surface are ignored as long as their colour stays below 0.5
  (a single particle reaches about 0.27 with the cubic spline, h = 1.3 dx);
  a detached sheet thicker than about one particle layer is taken as the
  surface, as a real gauge would see it. Water at the top of the line
  (within the kernel support 2h below ymax: a film on a tank's lid, spray
  that hits it) is not the surface when the line is dry below it: the scan
  goes on under that gap (before 2026-12-24 such a gauge read the lid).

  `scan fromBottom;` instead gives the top of the water column standing on
  the gauge's foot (water connected to the floor; a cavity in the column
  ends it, wetLength below does not): the particles of the phase within 1.5 dx of the line are
  walked up from ymin while the vertical gaps stay below 2 dx; the column's
  top is that top particle's y + dx/2, refined to the C = 0.5 crossing just
  above it where the column is deeper than 2h (there the floor no longer
  truncates the colour). It ignores what flies above the column (the
  falling jets of a dam break) and sees thin layers down to one particle,
  which the floor-truncated colour function misses. No particle within
  1.5 dx of ymin is dry (the floor, below).

  `scan wetLength;` instead gives the floor plus the wetted length of the
  line, as a resistance (wire) wave probe measures it: its conductance
  grows with the length of wire in water, wherever along the wire that
  water is, so a crest over an air cavity counts with its thickness and the
  cavity does not (OpenFOAM's interfaceHeight integrates the volume
  fraction along its line for the same reason). The length is the column
  standing on the floor up to the kernel support above the floor (the
  particles walked up as fromBottom does: there the colour is truncated by
  the floor), plus, above that, every stretch where C >= 0.5 (the samples
  dx/4 apart, each crossing interpolated). A flat surface reads its
  elevation (as fromTop); spray below C 0.5 does not count; water detached
  from the floor within the support above it (a cavity that low) is not
  seen. Why (2026-12-25): in the Zhou dam break at dx 0.01 the reflected
  bore plunges over a cavity 0.1-0.3 m high that reaches the gauge H1
  (0.495 m from the wall) at t sqrt(g/H) 5.9-7.5; fromBottom then reads
  the few centimetres under the cavity, the measured record 0.5-0.7 H.

  The elevation is absolute (the y coordinate of the surface [m]). A dry
  line (C < 0.5 everywhere; fromBottom: no column) gives the floor under it,
  the top of the wall and body particles within dx of the line (+ dx/2: the
  solid's surface), or ymin where there is none; a line submerged up to
  ymax gives ymax. Without a y range the line spans the particles' vertical extent
  (fluid, walls and bodies) plus the kernel support above it.

      gauges
      {
          type            waveGauges;
          gaugeLocations  ((0.05 0 1.05) (0.5 0 1.05));  // (x ymin ymax) [m]
          // or:  x (0.05 0.5);  yRange (0 1.05);  (yRange optional)
          phase           water;     // default: the liquid (largest rho0)
          scan            fromTop;   // fromTop (default) | fromBottom | wetLength
          frame           lab;       // lab (default) | tank
      }

  `frame tank;` (SamplingFrame.H) fixes the gauges to a moving tank, as an
  experiment's gauges are: x and the y range are tank-frame coordinates
  (the geometry's at t = 0), the line is the tank's vertical (it tilts with
  a rolling tank) and the elevation is the tank-frame y of the surface on
  it. The particles are mapped into the tank frame before the scan, so
  everything above holds in that frame.

  Output postProcessing/<name>/<startTime>/height, one column per gauge:

      # Gauge 0 x 0.05 y (0 1.05)
      # Time              0                 1
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObjectBase.H"
#include "ParticleSubsetSearch.H"
#include "SamplingFrame.H"

#include <string>
#include <vector>

namespace sph
{

class WaveGauges : public FunctionObjectBase
{
public:
    static constexpr const char* typeName = "waveGauges";

    WaveGauges(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out);

    struct Gauge { double x, ymin, ymax; bool autoRange; };
    const std::vector<Gauge>& gauges() const { return gauges_; }

    //- Elevations of the last sample, one per gauge
    const std::vector<double>& lastValues() const { return values_; }

protected:
    void sample(const SolverData& d) override;

private:
    SamplingFrame frame_;
    std::vector<Gauge> gauges_;
    int phase_ = -1;            //!< phase of the colour function (-1: all fluid)
    enum class Scan { fromTop, fromBottom, wetLength };
    Scan scan_ = Scan::fromTop;
    SampleTable* table_ = nullptr;
    std::vector<double> values_;
    ParticleSubsetSearch search_;
    std::vector<double> strip_;

    //- scan fromBottom: top of the connected column on the line x
    double connectedColumnTop(double x, double y0, double y1, double dx);
};

} // namespace sph
