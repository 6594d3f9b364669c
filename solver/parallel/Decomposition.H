/*---------------------------------------------------------------------------*\
  twoPhaseSph: Decomposition

  How a case is split over processors (MPI ranks): every processor owns an
  axis-aligned box of the plane, the boxes tile it (the outer ones reach to
  +-inf), and a particle belongs to the box that holds its position,
  xmin <= x < xmax and ymin <= y < ymax. Boxes rather than particle lists
  because particles move: ownership must follow from a position alone (the
  solver migrates a particle that crosses into another box).

  Read from system/decomposeParDict, OpenFOAM's keys where they apply:

      numberOfSubdomains  4;
      method              hierarchical;   // simple | hierarchical | rcb
      hierarchicalCoeffs  { n (2 2); order xy; }
      simpleCoeffs        { n (2 2); }

  simple        n (nx ny): nx slabs in x and ny in y, each direction cut at
                the quantiles of all fluid particles' coordinates (OpenFOAM's
                simpleGeomDecomp); processor i + nx j. The boxes hold equal
                counts only where the fluid fills a rectangle.
  hierarchical  n (nx ny), order xy (or yx): first nx slabs in x by count,
                then each slab cut into ny boxes by its own count (yx: y
                first); processor i + nx j. Balanced for any fluid shape.
  rcb           recursive coordinate bisection: the fluid's bounding box is
                cut across its longer side at the count that gives each
                half its share of processors (N1 = N/2, N2 = N - N1), and so
                on: balanced for any N (no n needed).

  Re-balancing during a parallel run (SphSolver; both optional):

      rebalanceInterval   100;    // steps between checks (0, the default: never)
      maxImbalance        1.2;    // cut again when the most fluid particles of a
                                  // processor exceed this times the mean

  Counted (balanced): the fluid particles, whose pair sums are 76-82 % of a
  step (README "Speed"); wall and body particles follow the boxes. A cut
  lies midway between two distinct particle coordinates: a row of a lattice
  is never split. `n` may have a third component (OpenFOAM's z), which must
  be 1; `delta` (OpenFOAM's skew of 3D cutting planes) is accepted and has no
  effect; the other methods' Coeffs dictionaries of an OpenFOAM template are
  allowed and ignored; `coeffs { ... }` may stand for the method's own.
  Errors name the file, the line and the key (numberOfSubdomains against n,
  a method we do not have, a cut that would leave a processor without fluid).
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sph
{

//- The box a processor owns: [x0, x1) x [y0, y1)
struct Subdomain
{
    double x0, y0, x1, y1;
    bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

class Decomposition
{
public:
    enum class Method { simple, hierarchical, rcb };

    explicit Decomposition(std::vector<Subdomain> boxes) : boxes_(std::move(boxes)) {}

    //- The decomposition of system/decomposeParDict d, cut at the fluid
    //  particles' positions (x, y). FatalError naming d's file, line and key.
    static Decomposition fromDict(const Dictionary& d, const std::vector<double>& x, const std::vector<double>& y);

    //- From a state file's 'subdomains' attribute (4 per processor); FatalError
    //  naming `where` when they do not tile the plane
    static Decomposition fromFlat(const std::vector<double>& flat, const std::string& where);
    std::vector<double> flat() const;

    std::size_t size() const { return boxes_.size(); }
    const std::vector<Subdomain>& subdomains() const { return boxes_; }
    const Subdomain& operator[](std::size_t i) const { return boxes_[i]; }

    //- The processor whose box holds (x, y); -1 for a position that is not a
    //  number (the boxes tile the plane, so every finite one has an owner)
    int owner(double x, double y) const;

    //- Whether the boxes tile the plane: disjoint, covering; "" if so, else why
    std::string tilingProblem() const;

private:
    std::vector<Subdomain> boxes_;
};

//- Which subdomain a method's name stands for (for messages and tests)
const std::vector<std::string>& decompositionMethods();

} // namespace sph
