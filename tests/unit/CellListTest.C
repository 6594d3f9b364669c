// Neighbour search: cell list ranges contain exactly the brute-force
// neighbours within the support, for random and for sorted sets.
#include "CellList.H"

#include <gtest/gtest.h>
#include <random>
#include <set>

using namespace sph;

namespace
{

void check(std::vector<double> x, std::vector<double> y, double support)
{
    CellList cl;
    cl.setDomain(-0.1, -0.1, 1.1, 0.7, support);
    cl.build(x, y);
    // sort like the solver does
    std::vector<double> xs(x.size()), ys(y.size());
    for (std::size_t i = 0; i < x.size(); ++i) { xs[i] = x[cl.order()[i]]; ys[i] = y[cl.order()[i]]; }
    cl.build(xs, ys);
    ASSERT_TRUE(cl.isIdentity());
    const double s2 = support * support;
    for (std::size_t a = 0; a < xs.size(); ++a)
    {
        std::set<std::size_t> fromCells, brute;
        cl.forEachNeighbourRange(xs[a], ys[a], [&](std::size_t b0, std::size_t b1) {
            for (std::size_t b = b0; b < b1; ++b)
                if ((xs[a] - xs[b]) * (xs[a] - xs[b]) + (ys[a] - ys[b]) * (ys[a] - ys[b]) < s2) fromCells.insert(b);
        });
        for (std::size_t b = 0; b < xs.size(); ++b)
            if ((xs[a] - xs[b]) * (xs[a] - xs[b]) + (ys[a] - ys[b]) * (ys[a] - ys[b]) < s2) brute.insert(b);
        ASSERT_EQ(fromCells, brute) << "particle " << a;
    }
}

} // namespace

TEST(CellList, RandomSetMatchesBruteForce)
{
    std::mt19937 gen(42);
    std::uniform_real_distribution<double> ux(0.0, 1.0), uy(0.0, 0.6);
    std::vector<double> x(1500), y(1500);
    for (std::size_t i = 0; i < x.size(); ++i) { x[i] = ux(gen); y[i] = uy(gen); }
    check(x, y, 0.052);
}

TEST(CellList, LatticeMatchesBruteForce)
{
    std::vector<double> x, y;
    for (int i = 0; i < 40; ++i) for (int j = 0; j < 25; ++j) { x.push_back(0.005 + 0.01 * i); y.push_back(0.005 + 0.01 * j); }
    check(x, y, 0.026);
}

TEST(CellList, CountingSortIsStable)
{
    std::vector<double> x = {0.5, 0.1, 0.5, 0.1}, y = {0.1, 0.1, 0.1, 0.1};
    CellList cl;
    cl.setDomain(0, 0, 1, 1, 0.2);
    cl.build(x, y);
    EXPECT_EQ(cl.order(), (std::vector<std::uint32_t>{1, 3, 0, 2}));
}
