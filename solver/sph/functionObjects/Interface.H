/*---------------------------------------------------------------------------*\
  twoPhaseSph: Interface

  The water-air interface (or the free surface) as a contour line, like the
  black interface lines of the paper's Fig. 15: the 0.5 iso-line of a field
  sampled on a grid over the fluid, by marching squares.

      interface
      {
          type            interface;
          phase           water;        // default: the liquid (largest rho0)
          spacing         0.005;        // grid spacing [m]; default dx/2
          executeControl  adjustableRunTime;
          executeInterval 0.01;
      }

  The field at a grid node r:
  - when the case has fluid particles of more than one phase: the volume
    fraction of the phase, alpha(r) = sum_b chi_b V_b W(r - r_b) / sum_b V_b
    W(r - r_b) over all fluid particles within 2h (Shepard; the interface is
    alpha = 0.5 and walls truncate both phases alike, so it meets a wall
    without bending), at nodes inside the fluid (sum_b V_b W >= 0.5, so the
    line ends where the fluid ends, dx/2 from a wall);
  - with one phase only: its colour C(r) = sum_b V_b W(r - r_b) (as the wave
    gauges: 0.5 at a flat free surface; near a wall the truncated support
    lowers C, so the line leaves a wall about h from it).
  Other nodes carry no value; a cell is contoured when its
  four nodes have values. The saddle cells of marching squares are resolved
  by the mean of the four corners. The line is accurate to a fraction of
  the grid spacing where the particles resolve the interface (unit test:
  a flat interface within dx/10, a circle's length within 2 %).

  Output, per sample: VTK/<name>/interface_<step>.vtp (VTK poly data, one
  line cell per segment; open VTK/<name>.vtp.series in ParaView for the time
  series, next to the particles' VTK/fluid.vtu.series; before 2026-12-24
  under postProcessing/<name>/<startTime>/) and a row of
  postProcessing/<name>/<startTime>/interface.dat: the contour's length [m]
  and its number of segments. In the toStdout mode of probeParticles only
  the table is printed.
\*---------------------------------------------------------------------------*/
#pragma once

#include "FunctionObjectBase.H"
#include "ParticleSubsetSearch.H"
#include "VtkWriter.H"

#include <array>
#include <string>
#include <vector>

namespace sph
{

class Interface : public FunctionObjectBase
{
public:
    static constexpr const char* typeName = "interface";

    Interface(const std::string& name, const Dictionary& dict, const SolverData& d, const SampleOutput& out);

    //- Segments (x0 y0 x1 y1) of the last sample and their total length
    const std::vector<std::array<double, 4>>& segments() const { return segments_; }
    double length() const { return length_; }

protected:
    void sample(const SolverData& d) override;

private:
    int phase_ = 0;
    double spacing_ = 0.0;     //!< 0: dx/2
    SampleTable* table_ = nullptr;
    ParticleSubsetSearch search_;
    std::vector<std::array<double, 4>> segments_;
    double length_ = 0.0;
    std::vector<VtkSeriesEntry> series_;
    bool firstWrite_ = true;

    void writeVtp(const SolverData& d);
};

//- Marching squares: the iso-line f = iso of a field on a regular grid of
//  nx x ny nodes (origin x0, y0, spacing s; f[j * nx + i], NaN = no value);
//  appends the segments (x0 y0 x1 y1) to out
void marchingSquares(const std::vector<double>& f, std::size_t nx, std::size_t ny, double x0, double y0, double s,
                     double iso, std::vector<std::array<double, 4>>& out);

} // namespace sph
