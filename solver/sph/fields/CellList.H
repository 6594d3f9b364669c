/*---------------------------------------------------------------------------*\
  twoPhaseSph: CellList

  Cell-linked list for the neighbour search. The domain box is split into
  square cells of side >= the kernel support; particles are ordered by cell
  (row-major cell index, counting sort, stable so that the order inside a
  cell is deterministic), so that the three cells of a row of the 3x3 stencil
  are one contiguous index range and neighbours are close in memory.

  Usage per step (CellSort.H does the first three):
      cells.build(x, y);            // order = permutation sorting by cell
      ... gather every field by cells.order() ...
      cells.markSorted();           // the ranges now refer to the sorted indices
      cells.forEachNeighbourRange(xi, yi, [&](std::size_t b, std::size_t e){ ... });
\*---------------------------------------------------------------------------*/
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sph
{

class CellList
{
    double x0_ = 0, y0_ = 0, cell_ = 1, invCell_ = 1;
    int nx_ = 1, ny_ = 1;
    long gx0_ = 0, gy0_ = 0;                 // global index of the first cell
    std::vector<std::uint32_t> cellOf_;     // cell of particle i (unsorted order)
    std::vector<std::uint32_t> start_;      // nCells + 1 prefix offsets
    std::vector<std::uint32_t> order_;      // sorted position -> original index
    std::vector<std::uint32_t> count_;

public:
    //- Domain box [xmin,xmax] x [ymin,ymax] and minimum cell size
    void setDomain(double xmin, double ymin, double xmax, double ymax, double minCell)
    {
        // Cells are those of one global grid anchored at the origin (cell
        // index floor(x / cell)), whatever the box: a restarted run, whose
        // box may be computed from other particle positions, bins and orders
        // the particles exactly as the uninterrupted run (bitwise restarts).
        cell_ = minCell;
        invCell_ = 1.0 / cell_;
        gx0_ = static_cast<long>(std::floor(xmin * invCell_));
        gy0_ = static_cast<long>(std::floor(ymin * invCell_));
        x0_ = static_cast<double>(gx0_) * cell_;
        y0_ = static_cast<double>(gy0_) * cell_;
        nx_ = std::max(1, static_cast<int>(static_cast<long>(std::floor(xmax * invCell_)) - gx0_ + 1));
        ny_ = std::max(1, static_cast<int>(static_cast<long>(std::floor(ymax * invCell_)) - gy0_ + 1));
        start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
        count_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
    }

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    double cellSize() const { return cell_; }
    double xmin() const { return x0_; }
    double ymin() const { return y0_; }
    double xmax() const { return x0_ + nx_ * cell_; }
    double ymax() const { return y0_ + ny_ * cell_; }

    int cellX(double x) const
    {
        return static_cast<int>(std::clamp(static_cast<long>(std::floor(x * invCell_)) - gx0_, 0L, static_cast<long>(nx_ - 1)));
    }
    int cellY(double y) const
    {
        return static_cast<int>(std::clamp(static_cast<long>(std::floor(y * invCell_)) - gy0_, 0L, static_cast<long>(ny_ - 1)));
    }

    //- Bin the particles; afterwards order() sorts them by cell
    void build(const std::vector<double>& x, const std::vector<double>& y)
    {
        const std::size_t n = x.size();
        cellOf_.resize(n);
        order_.resize(n);
        std::fill(count_.begin(), count_.end(), 0u);
        for (std::size_t i = 0; i < n; ++i)
        {
            const std::uint32_t c = static_cast<std::uint32_t>(cellY(y[i]) * nx_ + cellX(x[i]));
            cellOf_[i] = c;
            ++count_[c];
        }
        start_[0] = 0;
        for (std::size_t c = 0; c < count_.size(); ++c) start_[c + 1] = start_[c] + count_[c];
        // stable counting sort
        std::copy(start_.begin(), start_.end() - 1, count_.begin());
        for (std::size_t i = 0; i < n; ++i) order_[count_[cellOf_[i]]++] = static_cast<std::uint32_t>(i);
    }

    //- Permutation: sorted position -> index before sorting
    const std::vector<std::uint32_t>& order() const { return order_; }

    //- After build: each cell's particles ordered by key[index] (ascending,
    //  keys unique): the order no longer depends on the order the particles
    //  came in (a parallel run's, whose ranks receive particles in any order)
    template<class Key> void orderCellsBy(const Key& key)
    {
        for (std::size_t c = 0; c + 1 < start_.size(); ++c)
            if (start_[c + 1] - start_[c] > 1)
                std::sort(order_.begin() + start_[c], order_.begin() + start_[c + 1],
                          [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
    }

    //- After the caller reordered the particles with order(): the cell
    //  ranges already fit the new order (same counts per cell), so only the
    //  permutation becomes the identity (saves a second build)
    void markSorted()
    {
        for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<std::uint32_t>(i);
    }

    //- Whether the particles are already in cell order (no permute needed)
    bool isIdentity() const
    {
        for (std::size_t i = 0; i < order_.size(); ++i) if (order_[i] != i) return false;
        return true;
    }

    //- Call f(begin, end) for the three contiguous index ranges (rows of the
    //  3x3 stencil) that contain every particle within one cell of (x, y).
    //  Valid once the particles are sorted with order().
    template<class F>
    __attribute__((always_inline)) void forEachNeighbourRange(double x, double y, F&& f) const
    {
        const int cx = cellX(x), cy = cellY(y);
        const int xa = std::max(cx - 1, 0), xb = std::min(cx + 1, nx_ - 1);
        for (int j = std::max(cy - 1, 0); j <= std::min(cy + 1, ny_ - 1); ++j)
        {
            const std::size_t row = static_cast<std::size_t>(j) * nx_;
            const std::uint32_t b = start_[row + xa], e = start_[row + xb + 1];
            if (b < e) f(b, e);
        }
    }

    //- Ranges covering the box [x-r, x+r] x [y-r, y+r] (any r)
    template<class F>
    void forEachRangeInBox(double x, double y, double r, F&& f) const
    {
        const int xa = cellX(x - r), xb = cellX(x + r);
        for (int j = cellY(y - r); j <= cellY(y + r); ++j)
        {
            const std::size_t row = static_cast<std::size_t>(j) * nx_;
            const std::uint32_t b = start_[row + xa], e = start_[row + xb + 1];
            if (b < e) f(b, e);
        }
    }
};

} // namespace sph
