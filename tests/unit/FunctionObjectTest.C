/*---------------------------------------------------------------------------*\
  Unit tests of the function object machinery (system/functions, the type
  table, execute control, output tables, -stdout mode) and of the energy
  and extremes function objects on particle sets with known values.
\*---------------------------------------------------------------------------*/
#include "FunctionObject.H"
#include "Energy.H"
#include "Extremes.H"
#include "FunctionObjectBase.H"

#include "Error.H"
#include "PostProcessingFile.H"
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace
{

namespace fs = std::filesystem;
using namespace sph;

using sphtest::TmpDir;

SolverData data(const std::string& phaseText = "phases (water); water { rho0 1000; c0 20; }")
{
    SolverData d;
    d.schemes.dx = 0.01;
    d.schemes.h = 0.013;
    d.phases = PhaseProperties::fromDictionary(Dictionary::parse(phaseText, "phaseProperties"));
    return d;
}

FunctionObjectList build(const std::string& text, const SolverData& d, const fs::path& caseDir,
                         FunctionObjectOptions o = {})
{
    return FunctionObjectList::fromDictionary(Dictionary::parse(text, "system/functions"), caseDir, d, 0.0, o);
}

std::string errorOf(const std::string& text, const SolverData& d, const fs::path& caseDir,
                    FunctionObjectOptions o = {})
{
    try
    {
        build(text, d, caseDir, o);
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "no error";
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

} // namespace


TEST(FunctionObjectList, TypeTable)
{
    EXPECT_EQ(FunctionObjectList::typeNames(),
              (std::vector<std::string>{"probes", "waveGauges", "energy", "extremes", "interface", "cavity", "forces"}));
}

TEST(FunctionObjectList, UnknownTypeListsTheValidOnes)
{
    TmpDir tmp("sphFunctionObjectTest");
    const auto m = errorOf("front { type extreme; }", data(), tmp.path);
    for (const auto& t : FunctionObjectList::typeNames()) EXPECT_TRUE(contains(m, t)) << m;
    EXPECT_TRUE(contains(m, "extreme")) << m;
    EXPECT_TRUE(contains(m, "system/functions:1")) << m;
}

TEST(FunctionObjectList, UnknownKeyIsNamed)
{
    TmpDir tmp("sphFunctionObjectTest");
    auto m = errorOf("e\n{\n    type energy;\n    executeIntervall 3;\n}\n", data(), tmp.path);
    EXPECT_TRUE(contains(m, "executeIntervall")) << m;
    EXPECT_TRUE(contains(m, "did you mean 'executeInterval'")) << m;
    EXPECT_TRUE(contains(m, "system/functions:4")) << m;
    m = errorOf("e { type energy; writeControl timeStep; }", data(), tmp.path);
    EXPECT_TRUE(contains(m, "writeControl") && contains(m, "executeControl")) << m;
    m = errorOf("e { type energy; libs (sampling); }", data(), tmp.path);
    EXPECT_TRUE(contains(m, "libs")) << m;
    m = errorOf("e { type energy; executeControl runTime; }", data(), tmp.path);
    EXPECT_TRUE(contains(m, "adjustableRunTime")) << m;
    m = errorOf("e { type energy; executeControl adjustableRunTime; }", data(), tmp.path);
    EXPECT_TRUE(contains(m, "executeInterval")) << m;
    m = errorOf("e { type energy; executeInterval 0.001; }", data(), tmp.path);
    EXPECT_TRUE(contains(m, "counts steps") && contains(m, "adjustableRunTime")) << m;
    m = errorOf("e { type energy; region fluid; }", data(), tmp.path);
    EXPECT_TRUE(contains(m, "region")) << m;
    m = errorOf("notADict 3;", data(), tmp.path);
    EXPECT_TRUE(contains(m, "notADict") && contains(m, "sub-dictionary")) << m;
}

TEST(FunctionObjectList, ReadCaseFileSelectionAndDisabled)
{
    TmpDir tmp("sphFunctionObjectTest");
    const SolverData d = data();
    EXPECT_EQ(FunctionObjectList::read(tmp.path, d, 0.0).size(), 0u) << "no system/functions: none";
    FunctionObjectOptions only;
    only.only = "front";
    EXPECT_THROW(FunctionObjectList::read(tmp.path, d, 0.0, only), FatalError);

    fs::create_directories(tmp.path / "system");
    std::ofstream(tmp.path / "system" / "functions")
        << "FoamFile { version 2.0; format ascii; class dictionary; object functions; }\n"
           "energy { type energy; }\n"
           "front { type extremes; region none; }\n"
           "off { type energy; enabled off; }\n";
    auto all = FunctionObjectList::read(tmp.path, d, 0.25);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].name(), "energy");
    EXPECT_EQ(all[1].name(), "front");
    EXPECT_TRUE(fs::exists(tmp.path / "postProcessing" / "front" / "0.25" / "extremes.dat"));
    EXPECT_FALSE(fs::exists(tmp.path / "postProcessing" / "off"));

    auto one = FunctionObjectList::read(tmp.path, d, 0.0, only);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].name(), "front");
    only.only = "off";   // named explicitly: built although disabled
    EXPECT_EQ(FunctionObjectList::read(tmp.path, d, 0.0, only).size(), 1u);
    only.only = "nothing";
    try
    {
        FunctionObjectList::read(tmp.path, d, 0.0, only);
        FAIL() << "expected an error";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_TRUE(contains(m, "nothing") && contains(m, "energy front off")) << m;
    }
}

// timeStep: every executeInterval-th step, never twice for one step;
// adjustableRunTime: the first step at or after each multiple of the
// interval; force: always.
TEST(FunctionObjectList, ExecuteControl)
{
    auto control = [](const std::string& text) { return ExecuteControl(Dictionary::parse(text, "f")); };
    StateInfo info;
    {
        auto c = control("type energy; executeInterval 3;");
        std::vector<std::int64_t> sampled;
        for (std::int64_t s = 0; s <= 10; ++s)
        {
            info.step = s;
            if (c.due(info, false)) sampled.push_back(s);
            EXPECT_FALSE(c.due(info, false)) << "twice in step " << s;
        }
        EXPECT_EQ(sampled, (std::vector<std::int64_t>{0, 3, 6, 9}));
        info.step = 10;
        EXPECT_TRUE(c.due(info, true));
    }
    {
        auto c = control("type energy; executeControl adjustableRunTime; executeInterval 0.01;");
        std::vector<double> sampled;
        for (int s = 0; s <= 12; ++s)
        {
            info.time = 0.003 * s;
            info.step = s;
            if (c.due(info, false)) sampled.push_back(info.time);
        }
        // multiples 0, 0.01, 0.02, 0.03 reached at 0, 0.012, 0.021, 0.03
        ASSERT_EQ(sampled.size(), 4u);
        EXPECT_DOUBLE_EQ(sampled[1], 0.012);
        EXPECT_DOUBLE_EQ(sampled[2], 0.021);
        EXPECT_NEAR(sampled[3], 0.03, 1e-15);   // 10 * 0.003 rounds below 0.03: tolerance 1e-6 interval
    }
    {
        auto c = control("type energy;");
        int n = 0;
        for (int s = 0; s < 5; ++s)
        {
            info.step = s;
            n += c.due(info, false) ? 1 : 0;
        }
        EXPECT_EQ(n, 5) << "default: every step";
    }
    EXPECT_THROW(control("type energy; executeInterval 0;"), FatalError);
}

// Energy of a known set, exact to 1e-12 relative (a handful of products):
// gravity not along an axis tests the dot product; wall particles excluded.
TEST(Energy, KnownSetPerPhase)
{
    TmpDir tmp("sphFunctionObjectTest");
    SolverData d = data("phases (water air); water { rho0 1000; c0 20; } air { rho0 1; c0 200; gamma 1.4; }");
    d.g = {1.5, -9.0};
    ParticleSet& p = d.p;
    auto add = [&](double x, double y, double m, double u, double v, ParticleKind k, int ph) {
        const std::size_t i = p.push(x, y, m, 1.0, k, ph);
        p.u[i] = u;
        p.v[i] = v;
    };
    add(0.1, 0.2, 0.1, 1.0, 2.0, ParticleKind::fluid, 0);
    add(-0.3, 0.7, 0.2, -0.5, 0.0, ParticleKind::fluid, 0);
    add(0.4, 1.1, 1e-4, 3.0, -4.0, ParticleKind::fluid, 1);
    add(5.0, -2.0, 10.0, 7.0, 7.0, ParticleKind::wall, 0);
    auto l = build("energy { type energy; }", d, tmp.path);
    l.execute(d, true);
    const auto& v = dynamic_cast<const Energy&>(l[0]).lastValues();
    ASSERT_EQ(v.size(), 9u);
    const double kw = 0.5 * 0.1 * 5.0 + 0.5 * 0.2 * 0.25, ka = 0.5 * 1e-4 * 25.0;
    const double pw = -0.1 * (1.5 * 0.1 - 9.0 * 0.2) - 0.2 * (1.5 * -0.3 - 9.0 * 0.7);
    const double pa = -1e-4 * (1.5 * 0.4 - 9.0 * 1.1);
    const std::vector<double> expected = {kw + ka, pw + pa, kw + ka + pw + pa, kw, pw, kw + pw, ka, pa, ka + pa};
    for (std::size_t k = 0; k < 9; ++k) EXPECT_NEAR(v[k], expected[k], 1e-12 * std::abs(expected[k])) << k;

    l.write();
    const auto file = readPostProcessingFile(tmp.path / "postProcessing" / "energy" / "0" / "energy.dat");
    EXPECT_EQ(file.columnNames,
              (std::vector<std::string>{"Time", "kinetic", "potential", "total", "kinetic_water", "potential_water",
                                        "total_water", "kinetic_air", "potential_air", "total_air"}));
    ASSERT_EQ(file.rows.size(), 1u);
    EXPECT_NEAR(file.rows[0][3], expected[2], 1e-9 * std::abs(expected[2]));   // "%.10g"
}

TEST(Energy, SinglePhaseHasTotalsOnly)
{
    TmpDir tmp("sphFunctionObjectTest");
    SolverData d = data();
    d.p.push(0.0, 2.0, 3.0, 1000.0, ParticleKind::fluid, 0);
    auto l = build("energy { type energy; }", d, tmp.path);
    l.execute(d, true);
    const auto& v = dynamic_cast<const Energy&>(l[0]).lastValues();
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0], 0.0);
    EXPECT_NEAR(v[1], 3.0 * 9.81 * 2.0, 1e-12);
}

// Extremes exact (they are particle coordinates); per phase; NaN when the
// phase has no particle; wall particles never count.
TEST(Extremes, ExactPerPhase)
{
    TmpDir tmp("sphFunctionObjectTest");
    SolverData d = data("phases (water air); water { rho0 1000; c0 20; } air { rho0 1; c0 200; gamma 1.4; }");
    d.p.push(0.1, 0.2, 1, 1000, ParticleKind::fluid, 0);
    d.p.push(0.7, -0.3, 1, 1000, ParticleKind::fluid, 0);
    d.p.push(-0.2, 0.9, 1, 1, ParticleKind::fluid, 1);
    d.p.push(9.0, 9.0, 1, 1000, ParticleKind::wall, 0);
    auto l = build("all { type extremes; } water { type extremes; phase water; }", d, tmp.path);
    l.execute(d, true);
    EXPECT_EQ(dynamic_cast<const Extremes&>(l[0]).lastValues(), (std::vector<double>{-0.2, 0.7, -0.3, 0.9}));
    EXPECT_EQ(dynamic_cast<const Extremes&>(l[1]).lastValues(), (std::vector<double>{0.1, 0.7, -0.3, 0.2}));

    d.p.phase[0] = d.p.phase[1] = 1;
    l.execute(d, true);
    for (double v : dynamic_cast<const Extremes&>(l[1]).lastValues()) EXPECT_TRUE(std::isnan(v));
    l.write();
    const auto f = readPostProcessingFile(tmp.path / "postProcessing" / "water" / "0" / "extremes.dat");
    EXPECT_EQ(f.columnNames, (std::vector<std::string>{"Time", "xMin", "xMax", "yMin", "yMax"}));
    ASSERT_EQ(f.rows.size(), 2u);
    EXPECT_TRUE(std::isnan(f.rows[1][1]));
    EXPECT_TRUE(contains(errorOf("x { type extremes; phase oil; }", d, tmp.path), "oil"));
}

// -stdout mode: no files; print() writes each table in the file format
// (readable by readPostProcessingFile), rows of every execution.
TEST(FunctionObjectList, StdoutMode)
{
    TmpDir tmp("sphFunctionObjectTest");
    SolverData d = data();
    d.p.push(0.1, 0.2, 1, 1000, ParticleKind::fluid, 0);
    FunctionObjectOptions o;
    o.toStdout = true;
    auto l = build("front { type extremes; }", d, tmp.path, o);
    l.execute(d, true);
    d.info.time = 0.5;
    d.p.x[0] = 0.3;
    l.execute(d, true);
    l.write();
    EXPECT_FALSE(fs::exists(tmp.path / "postProcessing"));
    std::ostringstream os;
    l.print(os);
    const std::string text = os.str();
    EXPECT_TRUE(contains(text, "# front extremes.dat\n")) << text;
    const fs::path copy = tmp.path / "copy";
    std::ofstream(copy) << text;
    const auto f = readPostProcessingFile(copy);
    EXPECT_EQ(f.columnNames, (std::vector<std::string>{"Time", "xMin", "xMax", "yMin", "yMax"}));
    ASSERT_EQ(f.rows.size(), 2u);
    EXPECT_EQ(f.rows[1], (std::vector<double>{0.5, 0.3, 0.3, 0.2, 0.2}));
}

// The annotated dictionary etc/caseDicts/annotated/functions is valid: every
// entry builds (so the documentation cannot drift from the code).
TEST(FunctionObjectList, AnnotatedDictionaryBuilds)
{
    TmpDir tmp("sphFunctionObjectTest");
    // two phases (cavity) and a rigid body named wedge (forces)
    SolverData d = data("phases (water air); water { rho0 1000; c0 20; } air { rho0 1; c0 20; }");
    d.bodies.push_back(BodyState{});
    d.bodies.back().name = "wedge";
    const auto dict = Dictionary::read(fs::path(SPH_SOURCE_DIR) / "etc" / "caseDicts" / "annotated" / "functions");
    auto l = FunctionObjectList::fromDictionary(dict, tmp.path, d, 0.0);
    EXPECT_EQ(l.size(), FunctionObjectList::typeNames().size());
    std::vector<std::string> types;
    for (const auto& k : dict.keys()) types.push_back(dict.subDict(k).get<std::string>("type"));
    EXPECT_EQ(types, FunctionObjectList::typeNames()) << "the annotated file shows every type, in table order";
}

// forces: a body that is not in constant/motionProperties is an error naming
// the key and the bodies; the three files carry the body's load and motion.
TEST(Forces, WritesLoadAndStateOfTheBody)
{
    TmpDir tmp("sphFunctionObjectTest");
    SolverData d = data();
    EXPECT_NE(errorOf("f { type forces; body hull; }", d, tmp.path).find("no rigid body 'hull'"), std::string::npos);
    d.bodies.push_back(BodyState{});
    BodyState& b = d.bodies.back();
    b.name = "wedge"; b.free = true; b.X = {1, 2}; b.V = {0, -6}; b.A = {0, -9.81};
    b.forcePressure = {3, 4}; b.forceViscous = {0.5, 0.25}; b.momentPressure = 7; b.momentViscous = 1;
    EXPECT_NE(errorOf("f { type forces; body hull; }", d, tmp.path).find("bodies: wedge"), std::string::npos);
    d.info.time = 0.25;
    auto l = build("f { type forces; body wedge; }", d, tmp.path);
    l.execute(d, true);           // the start: no load evaluated yet, only the state
    b.haveLoad = true;
    d.info.time = 0.5;
    l.execute(d, true);
    l.write();
    const auto f = readPostProcessingFile(tmp.path / "postProcessing" / "f" / "0" / "forces.dat");
    ASSERT_EQ(f.rows.size(), 1u);
    EXPECT_EQ(f.rows[0], (std::vector<double>{0.5, 3.5, 4.25, 0, 3, 4, 0, 0.5, 0.25, 0}));
    const auto m = readPostProcessingFile(tmp.path / "postProcessing" / "f" / "0" / "moment.dat");
    EXPECT_EQ(m.rows[0], (std::vector<double>{0.5, 0, 0, 8, 0, 0, 7, 0, 0, 1}));
    const auto s = readPostProcessingFile(tmp.path / "postProcessing" / "f" / "0" / "bodyState.dat");
    EXPECT_EQ(s.columnNames[1], "x");
    ASSERT_EQ(s.rows.size(), 2u);
    EXPECT_EQ(s.rows[0][0], 0.25);
    EXPECT_EQ(s.rows[1], (std::vector<double>{0.5, 1, 2, 0, 0, -6, 0, 0, -9.81, 0}));
}

// forces on patches: the sum of the named patches' loads, moments moved from
// the origin to CofR (M_C = M_O - C x F); body and patches exclude each
// other; an unknown patch or a body's patch is an error naming the key; the
// list tells the solver which patches to load; no row before a step ran.
TEST(Forces, SumsPatchLoadsAboutCofR)
{
    TmpDir tmp("sphFunctionObjectTest");
    SolverData d = data();
    d.info.groupNames = {"left", "right", "hull"};
    d.bodyOfGroup = {-1, -1, 0};
    d.bodies.push_back(BodyState{});
    d.bodies.back().name = "wedge";
    EXPECT_NE(errorOf("f { type forces; patches (floor); }", d, tmp.path).find("no wall patch 'floor'"),
              std::string::npos);
    EXPECT_NE(errorOf("f { type forces; patches (hull); }", d, tmp.path).find("belongs to rigid body 'wedge'"),
              std::string::npos);
    EXPECT_NE(errorOf("f { type forces; patches (left); body wedge; }", d, tmp.path).find("not both"),
              std::string::npos);
    EXPECT_NE(errorOf("f { type forces; }", d, tmp.path).find("'patches (NAME ...);'"), std::string::npos);
    EXPECT_NE(errorOf("f { type forces; patches (left left); }", d, tmp.path).find("listed twice"), std::string::npos);
    EXPECT_NE(errorOf("f { type forces; patches (left); CofR (1 2 3 4); }", d, tmp.path).find("CofR"),
              std::string::npos);
    auto l = build("f { type forces; patches (left right); CofR (1 2 0); } g { type forces; patches (right); }", d,
                   tmp.path);
    EXPECT_EQ(l.loadedPatches(), (std::vector<std::string>{"left", "right"}));
    d.patchLoads = {PatchLoad{"left", {1, 2}, {0.5, 0}, 3, 1}, PatchLoad{"right", {-4, 1}, {0, 0.25}, -1, 0}};
    l.execute(d, true);           // the start: no load yet, no row
    d.havePatchLoads = true;
    d.info.time = 0.5;
    l.execute(d, true);
    l.write();
    const auto f = readPostProcessingFile(tmp.path / "postProcessing" / "f" / "0" / "forces.dat");
    ASSERT_EQ(f.rows.size(), 1u);
    EXPECT_EQ(f.rows[0], (std::vector<double>{0.5, -2.5, 3.25, 0, -3, 3, 0, 0.5, 0.25, 0}));
    // pressure: M_O 3 - 1 = 2, F (-3, 3): 2 - (1 * 3 - 2 * -3) = -7; viscous: 1 - (1 * 0.25 - 2 * 0.5) = 1.75
    const auto m = readPostProcessingFile(tmp.path / "postProcessing" / "f" / "0" / "moment.dat");
    EXPECT_EQ(m.rows[0], (std::vector<double>{0.5, 0, 0, -5.25, 0, 0, -7, 0, 0, 1.75}));
    EXPECT_FALSE(fs::exists(tmp.path / "postProcessing" / "f" / "0" / "bodyState.dat"));
    const auto g = readPostProcessingFile(tmp.path / "postProcessing" / "g" / "0" / "moment.dat");
    EXPECT_EQ(g.rows[0], (std::vector<double>{0.5, 0, 0, -1, 0, 0, -1, 0, 0, 0}));
}
