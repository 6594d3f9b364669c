/*---------------------------------------------------------------------------*\
  Unit tests of the decomposition over processors (solver/parallel/):
  Decomposition's methods (balance on lattices and an L-shaped fluid, the
  boxes tile the plane, cuts between lattice rows), the decomposeParDict's
  errors (file, line, key), the processor state's attributes in the state
  file, and decomposeState / reconstructState (a split state put back
  together is the serial one bitwise; states that do not fit are refused,
  naming the file).
\*---------------------------------------------------------------------------*/
#include "DecomposedState.H"
#include "Decomposition.H"
#include "Dictionary.H"
#include "Error.H"
#include "StateFile.H"
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <numeric>
#include <random>

using namespace sph;

namespace
{

std::string fatalMessage(const std::function<void()>& f)
{
    try { f(); }
    catch (const FatalError& e) { return e.what(); }
    ADD_FAILURE() << "expected a FatalError";
    return "";
}

Dictionary dict(const std::string& text) { return Dictionary::parse(text, "system/decomposeParDict"); }

//- an nx x ny lattice of spacing dx from (x0, y0), cell-centred
void lattice(std::vector<double>& x, std::vector<double>& y, int nx, int ny, double x0 = 0, double y0 = 0,
             double dx = 0.01)
{
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) { x.push_back(x0 + (i + 0.5) * dx); y.push_back(y0 + (j + 0.5) * dx); }
}

std::vector<std::size_t> counts(const Decomposition& d, const std::vector<double>& x, const std::vector<double>& y)
{
    std::vector<std::size_t> c(d.size(), 0);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        const int o = d.owner(x[i], y[i]);
        EXPECT_GE(o, 0);
        if (o >= 0) ++c[static_cast<std::size_t>(o)];
    }
    return c;
}

double imbalance(const std::vector<std::size_t>& c)
{
    const double mean = static_cast<double>(std::accumulate(c.begin(), c.end(), std::size_t{0})) / c.size();
    return static_cast<double>(*std::max_element(c.begin(), c.end())) / mean;
}

} // namespace

TEST(Decomposition, RcbBalancesAnyCountWithinALatticeRow)
{
    std::vector<double> x, y;
    lattice(x, y, 40, 20);
    // 4 of 800: two cuts in x then one in each half, 200 each (exact)
    const Decomposition d4 = Decomposition::fromDict(dict("numberOfSubdomains 4; method rcb;"), x, y);
    for (const auto c : counts(d4, x, y)) EXPECT_EQ(c, 200u);
    // 3, 5, 7: a cut moves to the nearest lattice line, so a box is off by at most a row or
    // column of the piece it was cut from (at most 40 particles here): within 10 % of the mean
    for (const int n : {3, 5, 7})
    {
        const Decomposition d = Decomposition::fromDict(dict("numberOfSubdomains " + std::to_string(n) + "; method rcb;"), x, y);
        ASSERT_EQ(d.size(), static_cast<std::size_t>(n));
        EXPECT_EQ(d.tilingProblem(), "");
        EXPECT_LT(imbalance(counts(d, x, y)), 1.10) << n << " subdomains";
    }
}

TEST(Decomposition, CutsLieBetweenLatticeLinesAndTheBoxesTileThePlane)
{
    std::vector<double> x, y;
    lattice(x, y, 30, 10);
    const Decomposition d = Decomposition::fromDict(dict("numberOfSubdomains 3; method simple; simpleCoeffs { n (3 1); delta 0.001; }"), x, y);
    // 30 columns into 3: cuts at x = 0.1 and 0.2, midway between columns 9|10 and 19|20
    EXPECT_NEAR(d[0].x1, 0.10, 1e-12);
    EXPECT_NEAR(d[1].x1, 0.20, 1e-12);
    EXPECT_EQ(d[0].x0, -std::numeric_limits<double>::infinity());
    EXPECT_EQ(d[2].x1, std::numeric_limits<double>::infinity());
    // every point of the plane has one owner: random points far outside the fluid too
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    for (int k = 0; k < 2000; ++k) EXPECT_GE(d.owner(u(rng), u(rng)), 0);
    EXPECT_EQ(d.owner(std::nan(""), 0.0), -1);
    // the state file's flat form round-trips and is checked
    EXPECT_EQ(Decomposition::fromFlat(d.flat(), "f").flat(), d.flat());
    std::vector<double> overlap = d.flat();
    overlap[2] = 0.15;   // processor 0 reaches into processor 1's box
    EXPECT_NE(fatalMessage([&] { Decomposition::fromFlat(overlap, "p.h5"); }).find("p.h5: the subdomains do not tile"),
              std::string::npos);
}

TEST(Decomposition, HierarchicalBalancesAnLShapedFluidWhereSimpleCannot)
{
    // an L: a 40 x 10 floor layer and a 10 x 30 column on its left end
    std::vector<double> x, y;
    lattice(x, y, 40, 10);
    lattice(x, y, 10, 30, 0.0, 0.10);
    const auto simple = counts(Decomposition::fromDict(dict("numberOfSubdomains 4; method simple; simpleCoeffs { n (2 2); }"), x, y), x, y);
    const auto hier = counts(Decomposition::fromDict(dict("numberOfSubdomains 4; method hierarchical; hierarchicalCoeffs { n (2 2); order xy; }"), x, y), x, y);
    const auto yx = counts(Decomposition::fromDict(dict("numberOfSubdomains 4; method hierarchical; coeffs { n (2 2 1); order yx; }"), x, y), x, y);
    // simple: the quantiles of x and y cut the L's empty corner (297 of the mean 175 in one
    // box: 1.70); hierarchical: balanced to a lattice column or row of its slab (the x cut at 9 columns, 360 | 340,
    // then 185 | 175 in y: 1.057)
    EXPECT_GT(imbalance(simple), 1.3) << imbalance(simple);
    EXPECT_LT(imbalance(hier), 1.10);
    EXPECT_LT(imbalance(yx), 1.10);
}

TEST(Decomposition, DictionaryErrorsNameTheFileLineAndKey)
{
    std::vector<double> x, y;
    lattice(x, y, 10, 10);
    const auto msg = [&](const std::string& text) {
        return fatalMessage([&] { Decomposition::fromDict(dict(text), x, y); });
    };
    const std::string n = msg("numberOfSubdomains 4;\nmethod simple;\nsimpleCoeffs\n{\n    n (3 1);\n}\n");
    EXPECT_NE(n.find("system/decomposeParDict:5"), std::string::npos) << n;
    EXPECT_NE(n.find("makes 3 subdomains, numberOfSubdomains is 4"), std::string::npos) << n;
    EXPECT_NE(msg("numberOfSubdomains 2; method scotch;").find("use rcb"), std::string::npos);
    EXPECT_NE(msg("numberOfSubdomains 2; method rbc;").find("rcb"), std::string::npos);
    EXPECT_NE(msg("numberOfSubdomains 2; method simple;").find("needs n (nx ny) in simpleCoeffs"), std::string::npos);
    EXPECT_NE(msg("numberOfSubdomains 2; method simple; simpleCoeffs { n (2 1 2); }").find("z component"), std::string::npos);
    EXPECT_NE(msg("numberOfSubdomains 200; method rcb;").find("at least one fluid particle each"), std::string::npos);
    EXPECT_NE(msg("numberOfSubdomains 2; method rcb; numberOfSubdomain 2;").find("numberOfSubdomains"), std::string::npos);
    EXPECT_NE(msg("numberOfSubdomains 2; method hierarchical; hierarchicalCoeffs { n (2 1); order xz; }").find("order"), std::string::npos);
    // a lattice of 10 columns cannot be cut into 20 slabs in x
    EXPECT_NE(msg("numberOfSubdomains 20; method simple; simpleCoeffs { n (20 1); }").find("too few distinct"), std::string::npos);
    // an OpenFOAM template's other Coeffs are ignored
    EXPECT_NO_THROW(Decomposition::fromDict(dict("numberOfSubdomains 2; method rcb; scotchCoeffs {} manualCoeffs { dataFile \"d\"; } distributed no; roots ();"), x, y));
}

TEST(Decomposition, TheAnnotatedDictionaryIsRead)
{
    // etc/caseDicts/annotated/decomposeParDict: every key documented there is accepted
    const auto file = std::filesystem::path(SPH_SOURCE_DIR) / "etc" / "caseDicts" / "annotated" / "decomposeParDict";
    std::vector<double> x, y;
    lattice(x, y, 20, 20);
    const Decomposition d = Decomposition::fromDict(Dictionary::read(file), x, y);
    ASSERT_EQ(d.size(), 4u);
    for (const auto c : counts(d, x, y)) EXPECT_EQ(c, 100u);
}

namespace
{
ParticleSet somePairs(StateInfo& info)
{
    ParticleSet p;
    for (int i = 0; i < 12; ++i)
    {
        const auto k = p.push(0.1 * i, 0.05 * (i % 3), 1.0 + i, 1000.0 + i, i % 4 == 0 ? ParticleKind::wall : ParticleKind::fluid, 0);
        p.u[k] = 0.01 * i; p.p[k] = 3.0 * i; p.drho[k] = -0.5 * i; p.id[k] = 100 - 3 * i;   // ids not in order
        if (p.kind[k] != 0) { p.layer[k] = 0; p.group[k] = 0; p.nx[k] = 0; p.ny[k] = 1; }
    }
    info.time = 0.25; info.step = 77; info.dt = 1e-4; info.dx = 0.01; info.h = 0.013;
    info.phaseNames = {"water"}; info.groupNames = {"walls"};
    info.wallWork = 1.5; info.wallImpulse[0] = -2.0; info.wallImpulse[1] = 3.0;
    info.guardImpulse[0] = 0.25; info.guardCorrections = 9;
    info.bodies.push_back({"wedge", 1, 2, 0.1, 0, -1, 0, 0, -9.81, 0});
    return p;
}
} // namespace

TEST(DecomposedState, SplitAndPutBackIsTheSerialStateInIdOrder)
{
    StateInfo info;
    ParticleSet p = somePairs(info);
    std::vector<double> fx, fy;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.isFluid(i)) { fx.push_back(p.x[i]); fy.push_back(p.y[i]); }
    }
    const Decomposition dec = Decomposition::fromDict(dict("numberOfSubdomains 3; method rcb;"), fx, fy);
    const auto parts = decomposeState(p, info, dec);
    ASSERT_EQ(parts.size(), 3u);
    std::size_t total = 0;
    for (std::size_t n = 0; n < parts.size(); ++n)
    {
        total += parts[n].particles.size();
        EXPECT_EQ(parts[n].info.processor, static_cast<int>(n));
        for (std::size_t i = 0; i < parts[n].particles.size(); ++i)
            EXPECT_EQ(dec.owner(parts[n].particles.x[i], parts[n].particles.y[i]), static_cast<int>(n));
        if (n > 0) { EXPECT_EQ(parts[n].info.wallWork, 0.0); EXPECT_EQ(parts[n].info.guardCorrections, 0); }
        EXPECT_EQ(parts[n].info.bodies.size(), 1u);
    }
    EXPECT_EQ(total, p.size());

    // through the files: the processor attributes survive
    sphtest::TmpDir tmp("sphDecomposition");
    std::vector<ProcessorState> back(parts.size());
    std::vector<std::string> files;
    for (std::size_t n = 0; n < parts.size(); ++n)
    {
        const auto f = tmp.path / ("p" + std::to_string(n) + ".h5");
        writeState(f, parts[n].particles, parts[n].info);
        readState(f, back[n].particles, back[n].info);
        EXPECT_EQ(back[n].info.processor, static_cast<int>(n));
        EXPECT_EQ(back[n].info.subdomains, dec.flat());
        files.push_back(f.string());
    }
    const ProcessorState whole = reconstructState(back, files);
    ParticleSet sorted = p;
    sortById(sorted);
    sorted.forEachReal([&](const char* name, const auto& a) {
        whole.particles.forEachReal([&](const char* wn, const auto& b) {
            if (std::string(name) == wn) { EXPECT_EQ(a, b) << name; }
        });
    });
    EXPECT_EQ(whole.particles.id, sorted.id);
    EXPECT_EQ(whole.particles.kind, sorted.kind);
    EXPECT_EQ(whole.info.processor, -1);
    EXPECT_TRUE(whole.info.subdomains.empty());
    EXPECT_EQ(whole.info.wallWork, info.wallWork);
    EXPECT_EQ(whole.info.wallImpulse[1], info.wallImpulse[1]);
    EXPECT_EQ(whole.info.guardCorrections, info.guardCorrections);
    EXPECT_EQ(whole.info.step, info.step);

    // a processor's share is summed; one from another time, a wrong index and a doubled
    // particle are refused, naming the file
    auto more = back;
    more[2].info.guardCorrections = 5;
    EXPECT_EQ(reconstructState(more, files).info.guardCorrections, 14);
    auto late = back;
    late[1].info.step = 78;
    EXPECT_NE(fatalMessage([&] { reconstructState(late, files); }).find(files[1] + ": time"), std::string::npos);
    auto swapped = back;
    std::swap(swapped[0], swapped[1]);
    EXPECT_NE(fatalMessage([&] { reconstructState(swapped, files); }).find("attribute 'processor' is 1, not 0"), std::string::npos);
    auto twice = back;
    twice[1].particles.append(twice[0].particles);
    EXPECT_NE(fatalMessage([&] { reconstructState(twice, files); }).find("in more than one processor's state"), std::string::npos);
}
