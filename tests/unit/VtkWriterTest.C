/*---------------------------------------------------------------------------*\
  Unit tests of VtkWriter: .vtu files read back with VTK's own reader (count,
  coordinates, every point array), the ParaView .series index, and how a
  restarted run (or sphToVTK) continues an existing series.
\*---------------------------------------------------------------------------*/
#include "VtkWriter.H"

#include "Error.H"
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace
{

namespace fs = std::filesystem;

using sphtest::TmpDir;

//- 6 fluid particles (2 phases) then 4 wall and 2 body particles
sph::ParticleSet mixedSet()
{
    sph::ParticleSet p;
    for (int i = 0; i < 12; ++i)
    {
        const auto kind = i < 6 ? sph::ParticleKind::fluid : (i < 10 ? sph::ParticleKind::wall : sph::ParticleKind::body);
        p.push(0.1 * i + 1e-12, -0.05 * i, 0.001 * (i + 1), 1000.0 + i, kind, i % 2);
        p.u[i] = 0.5 * i;
        p.v[i] = -0.25 * i;
        p.p[i] = 1234.5 * i - 0.125;
        p.id[i] = 1000000000000LL + 3 * i;
        if (kind != sph::ParticleKind::fluid)
        {
            p.nx[i] = 0.6;
            p.ny[i] = -0.8;
            p.layer[i] = i % 3;
            p.group[i] = i < 10 ? 0 : 1;
        }
    }
    return p;
}

vtkSmartPointer<vtkUnstructuredGrid> readVtu(const fs::path& file)
{
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkSmartPointer<vtkUnstructuredGrid> g = reader->GetOutput();
    return g;
}

std::string slurp(const fs::path& file)
{
    std::ifstream in(file);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<std::string> names(const std::vector<sph::VtkSeriesEntry>& e)
{
    std::vector<std::string> out;
    for (const auto& x : e) out.push_back(x.name);
    return out;
}

} // namespace


TEST(VtkWriter, fluidFileReadsBackWithVtk)
{
    TmpDir tmp("sphVtkTest");
    const auto p = mixedSet();
    const std::vector<std::size_t> idx = {5, 0, 3};   // any subset, any order
    const auto file = tmp.path / "fluid.vtu";
    sph::writeVtkFile(file, p, idx, 0.75);
    EXPECT_FALSE(fs::exists(tmp.path / "fluid.vtu.tmp"));

    auto g = readVtu(file);
    ASSERT_EQ(g->GetNumberOfPoints(), 3);
    ASSERT_EQ(g->GetNumberOfCells(), 3);
    EXPECT_EQ(g->GetCellType(1), VTK_VERTEX);
    EXPECT_EQ(g->GetPoints()->GetDataType(), VTK_DOUBLE);

    vtkPointData* pd = g->GetPointData();
    for (const char* n : {"velocity", "pressure", "density", "mass", "phase", "kind", "id"})
        EXPECT_NE(pd->GetArray(n), nullptr) << n;
    EXPECT_EQ(pd->GetArray("normal"), nullptr);   // fluid only: no wall fields
    EXPECT_EQ(pd->GetArray("layer"), nullptr);
    ASSERT_EQ(pd->GetArray("velocity")->GetNumberOfComponents(), 3);

    for (vtkIdType k = 0; k < 3; ++k)
    {
        const std::size_t i = idx[static_cast<std::size_t>(k)];
        double x[3];
        g->GetPoint(k, x);
        EXPECT_EQ(x[0], p.x[i]);   // double precision, exact
        EXPECT_EQ(x[1], p.y[i]);
        EXPECT_EQ(x[2], 0.0);
        EXPECT_EQ(pd->GetArray("velocity")->GetComponent(k, 0), p.u[i]);
        EXPECT_EQ(pd->GetArray("velocity")->GetComponent(k, 1), p.v[i]);
        EXPECT_EQ(pd->GetArray("velocity")->GetComponent(k, 2), 0.0);
        EXPECT_EQ(pd->GetArray("pressure")->GetTuple1(k), p.p[i]);
        EXPECT_EQ(pd->GetArray("density")->GetTuple1(k), p.rho[i]);
        EXPECT_EQ(pd->GetArray("mass")->GetTuple1(k), p.m[i]);
        EXPECT_EQ(pd->GetArray("phase")->GetTuple1(k), p.phase[i]);
        EXPECT_EQ(pd->GetArray("kind")->GetTuple1(k), 0.0);
        EXPECT_EQ(pd->GetArray("id")->GetVariantValue(k).ToTypeInt64(), p.id[i]);
    }
    vtkDataArray* tv = vtkDataArray::SafeDownCast(g->GetFieldData()->GetAbstractArray("TimeValue"));
    ASSERT_NE(tv, nullptr);
    EXPECT_EQ(tv->GetTuple1(0), 0.75);
}


TEST(VtkWriter, wallFileHasNormalsAndLayers)
{
    TmpDir tmp("sphVtkTest");
    const auto p = mixedSet();
    std::vector<std::size_t> idx;
    for (std::size_t i = 6; i < 12; ++i) idx.push_back(i);
    const auto file = tmp.path / "walls.vtu";
    sph::writeVtkFile(file, p, idx);

    auto g = readVtu(file);
    ASSERT_EQ(g->GetNumberOfPoints(), 6);
    vtkPointData* pd = g->GetPointData();
    ASSERT_NE(pd->GetArray("normal"), nullptr);
    ASSERT_NE(pd->GetArray("layer"), nullptr);
    ASSERT_NE(pd->GetArray("group"), nullptr);
    for (vtkIdType k = 0; k < 6; ++k)
    {
        const std::size_t i = idx[static_cast<std::size_t>(k)];
        EXPECT_EQ(pd->GetArray("normal")->GetComponent(k, 0), 0.6);
        EXPECT_EQ(pd->GetArray("normal")->GetComponent(k, 1), -0.8);
        EXPECT_EQ(pd->GetArray("normal")->GetComponent(k, 2), 0.0);
        EXPECT_EQ(pd->GetArray("layer")->GetTuple1(k), p.layer[i]);
        EXPECT_EQ(pd->GetArray("group")->GetTuple1(k), p.group[i]);
        EXPECT_EQ(pd->GetArray("kind")->GetTuple1(k), static_cast<double>(p.kind[i]));
    }
    EXPECT_EQ(g->GetFieldData()->GetAbstractArray("TimeValue"), nullptr);
}


TEST(VtkWriter, emptySelectionAndBadIndex)
{
    TmpDir tmp("sphVtkTest");
    const auto p = mixedSet();
    sph::writeVtkFile(tmp.path / "none.vtu", p, {});
    EXPECT_EQ(readVtu(tmp.path / "none.vtu")->GetNumberOfPoints(), 0);

    EXPECT_THROW(sph::writeVtkFile(tmp.path / "bad.vtu", p, {0, 12}), sph::FatalError);
    EXPECT_FALSE(fs::exists(tmp.path / "bad.vtu"));
    EXPECT_THROW(sph::writeVtkFile(tmp.path / "noDir" / "x.vtu", p, {0}), sph::FatalError);
}


TEST(VtkWriter, seriesFileListsEveryWrite)
{
    TmpDir tmp("sphVtkTest");
    const auto vtk = tmp.path / "VTK";   // created by the writer
    const auto p = mixedSet();
    const std::vector<std::size_t> fluid = {0, 1, 2, 3, 4, 5};
    {
        sph::VtkSeriesWriter w(vtk, "fluid");
        w.write(0.0, 0, p, fluid);
        w.write(0.1 + 0.2, 300, p, fluid);
        w.write(0.6, 600, p, fluid);
    }
    for (const char* f : {"fluid_0.vtu", "fluid_300.vtu", "fluid_600.vtu", "fluid.vtu.series"})
        EXPECT_TRUE(fs::exists(vtk / f)) << f;
    for (const auto& e : fs::directory_iterator(vtk)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();

    const std::string text = slurp(vtk / "fluid.vtu.series");
    EXPECT_NE(text.find("\"file-series-version\" : \"1.0\""), std::string::npos) << text;
    EXPECT_NE(text.find("{ \"name\" : \"fluid_0.vtu\", \"time\" : 0 }"), std::string::npos) << text;
    // shortest text that reads back exactly
    EXPECT_NE(text.find("\"time\" : 0.30000000000000004"), std::string::npos) << text;

    const auto e = sph::readVtkSeries(vtk / "fluid.vtu.series");
    ASSERT_EQ(e.size(), 3u);
    EXPECT_EQ(names(e), (std::vector<std::string>{"fluid_0.vtu", "fluid_300.vtu", "fluid_600.vtu"}));
    EXPECT_EQ(e[1].time, 0.1 + 0.2);
    EXPECT_EQ(e[2].time, 0.6);
    EXPECT_EQ(readVtu(vtk / "fluid_300.vtu")->GetNumberOfPoints(), 6);
}


TEST(VtkWriter, restartDropsEntriesFromTheFirstNewTimeOn)
{
    TmpDir tmp("sphVtkTest");
    const auto vtk = tmp.path / "VTK";
    const auto p = mixedSet();
    const std::vector<std::size_t> fluid = {0, 1};
    {
        sph::VtkSeriesWriter w(vtk, "fluid");
        for (int k = 0; k <= 4; ++k) w.write(0.1 * k, 100 * k, p, fluid);
    }
    {
        // restart from t = 0.2 (step 200), new step numbering after it
        sph::VtkSeriesWriter w(vtk, "fluid");
        EXPECT_EQ(w.entries().size(), 5u);
        w.write(0.2, 200, p, fluid);
        EXPECT_EQ(names(w.entries()), (std::vector<std::string>{"fluid_0.vtu", "fluid_100.vtu", "fluid_200.vtu"}));
        w.write(0.25, 250, p, fluid);
    }
    const auto e = sph::readVtkSeries(vtk / "fluid.vtu.series");
    EXPECT_EQ(names(e), (std::vector<std::string>{"fluid_0.vtu", "fluid_100.vtu", "fluid_200.vtu", "fluid_250.vtu"}));
    EXPECT_EQ(e.back().time, 0.25);

    // an entry whose file has gone is dropped when the series is reopened
    fs::remove(vtk / "fluid_100.vtu");
    sph::VtkSeriesWriter w(vtk, "fluid");
    EXPECT_EQ(names(w.entries()), (std::vector<std::string>{"fluid_0.vtu", "fluid_200.vtu", "fluid_250.vtu"}));

    // a second series in the same directory is independent
    sph::VtkSeriesWriter walls(vtk, "walls");
    EXPECT_TRUE(walls.entries().empty());
}


TEST(VtkWriter, mergeReplacesOnlyTheWrittenTimes)
{
    TmpDir tmp("sphVtkTest");
    const auto vtk = tmp.path / "VTK";
    const auto p = mixedSet();
    {
        sph::VtkSeriesWriter w(vtk, "fluid");
        for (int k = 0; k <= 3; ++k) w.write(0.1 * k, 100 * k, p, {0});
    }
    sph::VtkSeriesWriter w(vtk, "fluid", sph::VtkSeriesWriter::Update::merge);
    w.write(0.1, 100, p, {0, 1, 2});   // e.g. sphToVTK -time 0.1
    w.write(0.15, 150, p, {0});        // a time not there before goes in its place
    EXPECT_EQ(names(w.entries()),
              (std::vector<std::string>{"fluid_0.vtu", "fluid_100.vtu", "fluid_150.vtu", "fluid_200.vtu", "fluid_300.vtu"}));
    EXPECT_EQ(readVtu(vtk / "fluid_100.vtu")->GetNumberOfPoints(), 3);
    EXPECT_EQ(sph::readVtkSeries(vtk / "fluid.vtu.series").size(), 5u);
}


TEST(VtkWriter, seriesReaderAcceptsParaViewStyleAndRejectsGarbage)
{
    TmpDir tmp("sphVtkTest");
    const auto f = tmp.path / "x.vtu.series";
    std::ofstream(f) << "{\n\"file-series-version\":\"1.0\",\"comment\":[1,{\"a\":null},true],\n"
                        "\"files\":[{\"name\":\"a \\\"q\\\".vtu\",\"time\":1.5e-3},{\"time\":-2,\"name\":\"b.vtu\"}]}";
    auto e = sph::readVtkSeries(f);
    ASSERT_EQ(e.size(), 2u);
    EXPECT_EQ(e[0].name, "a \"q\".vtu");
    EXPECT_EQ(e[0].time, 1.5e-3);
    EXPECT_EQ(e[1].time, -2.0);

    // our own writer round-trips awkward names
    sph::writeVtkSeries(f, e);
    EXPECT_EQ(names(sph::readVtkSeries(f)), names(e));

    EXPECT_TRUE(sph::readVtkSeries(tmp.path / "missing.vtu.series").empty());

    std::ofstream(f) << "{\n  \"files\" : [ { \"name\" : \"a.vtu\" \n";
    try
    {
        sph::readVtkSeries(f);
        FAIL() << "no FatalError";
    }
    catch (const sph::FatalError& err)
    {
        EXPECT_NE(std::string(err.what()).find(f.string()), std::string::npos) << err.what();
    }
    EXPECT_THROW(sph::VtkSeriesWriter(tmp.path, "x"), sph::FatalError);
}
