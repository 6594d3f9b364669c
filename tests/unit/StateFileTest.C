/*---------------------------------------------------------------------------*\
  Unit tests of StateFile (HDF5 particle state): bitwise round trip of every
  field, atomic write, clear FatalErrors on bad files, files from other
  writers (h5py types), and h5py reading our files.
\*---------------------------------------------------------------------------*/
#include "StateFile.H"

#include "Error.H"
#include "TmpDir.H"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

namespace
{

namespace fs = std::filesystem;

using sphtest::TmpDir;

//- A set with awkward values in every field (NaN, -0, denormals, extremes)
sph::ParticleSet awkwardSet(std::size_t n)
{
    sph::ParticleSet p;
    p.resize(n);
    std::mt19937_64 gen(12345);
    std::uniform_real_distribution<double> U(-1e3, 1e3);
    int k = 0;
    p.forEachReal([&](const char*, std::vector<double>& a) {
        for (auto& v : a) v = U(gen) * std::pow(10.0, k % 7 - 3);
        ++k;
    });
    p.x[0] = std::numeric_limits<double>::quiet_NaN();
    p.y[0] = -0.0;
    p.u[0] = std::numeric_limits<double>::denorm_min();
    p.v[0] = std::numeric_limits<double>::max();
    p.rho[0] = -std::numeric_limits<double>::infinity();
    p.p[0] = std::nextafter(1.0, 2.0);
    for (std::size_t i = 0; i < n; ++i)
    {
        p.phase[i] = static_cast<std::int32_t>(i % 3) - 1;
        p.layer[i] = static_cast<std::int32_t>(i % 5) - 1;
        p.group[i] = std::numeric_limits<std::int32_t>::min() + static_cast<std::int32_t>(i);
        p.kind[i] = static_cast<std::uint8_t>(i % 3);
        p.id[i] = std::numeric_limits<std::int64_t>::max() - static_cast<std::int64_t>(7 * i);
    }
    return p;
}

sph::StateInfo someInfo()
{
    sph::StateInfo info;
    info.time = 0.1 + 0.2;   // not exactly representable in decimal
    info.step = 1234567890123LL;
    info.dt = 1.0 / 3.0e4;
    info.dx = 0.005;
    info.h = 1.3 * 0.005;
    info.phaseNames = {"water", "air"};
    info.groupNames = {"tank", "wedge", "a name with spaces; and a semicolon"};
    info.liquidDepth = 0.6 + 1e-13;
    info.wallImpulse[0] = 1.0 / 7.0; info.wallImpulse[1] = -2.0 / 3.0;
    info.guardImpulse[0] = 1e-3 / 3.0; info.guardImpulse[1] = -0.1 / 7.0;
    info.guardCorrections = 9876543210LL;
    return info;
}

template<class T> bool bitwiseEqual(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool bitwiseEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string fatalMessage(const fs::path& file)
{
    sph::ParticleSet p;
    sph::StateInfo info;
    try
    {
        sph::readState(file, p, info);
    }
    catch (const sph::FatalError& e)
    {
        return e.what();
    }
    return "";
}

//- Modify an existing state file with the HDF5 C API
template<class F> void editFile(const fs::path& file, F&& f)
{
    hid_t fid = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(fid, 0);
    f(fid);
    H5Fclose(fid);
}

} // namespace


TEST(StateFile, roundTripIsBitwiseForEveryField)
{
    TmpDir tmp("sphStateTest");
    const auto file = tmp.path / "particles.h5";
    const auto p = awkwardSet(1001);
    const auto info = someInfo();
    sph::writeState(file, p, info);

    sph::ParticleSet q;
    sph::StateInfo qi;
    q.push(9, 9, 9, 9, sph::ParticleKind::wall, 9);   // must be replaced, not appended to
    sph::readState(file, q, qi);

    ASSERT_EQ(q.size(), p.size());
    int nFields = 0;
    p.forEachReal([&](const char* name, const auto& a) {
        q.forEachReal([&](const char* qn, const auto& b) {
            if (std::string(name) == qn) { EXPECT_TRUE(bitwiseEqual(a, b)) << name; ++nFields; }
        });
    });
    p.forEachInt([&](const char* name, const auto& a) {
        q.forEachInt([&](const char* qn, const auto& b) {
            if constexpr (std::is_same_v<decltype(a), decltype(b)>)
                if (std::string(name) == qn) { EXPECT_TRUE(bitwiseEqual(a, b)) << name; ++nFields; }
        });
    });
    EXPECT_EQ(nFields, 20);

    EXPECT_TRUE(bitwiseEqual(qi.time, info.time));
    EXPECT_EQ(qi.step, info.step);
    EXPECT_TRUE(bitwiseEqual(qi.dt, info.dt));
    EXPECT_TRUE(bitwiseEqual(qi.dx, info.dx));
    EXPECT_TRUE(bitwiseEqual(qi.h, info.h));
    EXPECT_EQ(qi.phaseNames, info.phaseNames);
    EXPECT_EQ(qi.groupNames, info.groupNames);
    EXPECT_TRUE(bitwiseEqual(qi.liquidDepth, info.liquidDepth));   // soundSpeed fromDepth: the same c0 on restart
    for (int k = 0; k < 2; ++k)   // the walls' and the guard's running totals continue over a restart
    {
        EXPECT_TRUE(bitwiseEqual(qi.wallImpulse[k], info.wallImpulse[k]));
        EXPECT_TRUE(bitwiseEqual(qi.guardImpulse[k], info.guardImpulse[k]));
    }
    EXPECT_EQ(qi.guardCorrections, info.guardCorrections);
}


TEST(StateFile, emptySetAndEmptyNameLists)
{
    TmpDir tmp("sphStateTest");
    const auto file = tmp.path / "empty.h5";
    sph::ParticleSet p;
    sph::StateInfo info;
    info.time = 2.5;
    sph::writeState(file, p, info);

    sph::ParticleSet q = awkwardSet(3);
    sph::StateInfo qi = someInfo();
    sph::readState(file, q, qi);
    EXPECT_EQ(q.size(), 0u);
    EXPECT_TRUE(q.id.empty());
    EXPECT_EQ(qi.time, 2.5);
    EXPECT_TRUE(qi.phaseNames.empty());
    EXPECT_TRUE(qi.groupNames.empty());
}


TEST(StateFile, writeIsAtomicAndOverwrites)
{
    TmpDir tmp("sphStateTest");
    const auto file = tmp.path / "particles.h5";
    sph::writeState(file, awkwardSet(10), someInfo());
    sph::writeState(file, awkwardSet(20), someInfo());   // replace an existing file
    EXPECT_FALSE(fs::exists(tmp.path / "particles.h5.tmp"));
    for (const auto& e : fs::directory_iterator(tmp.path)) EXPECT_EQ(e.path().filename(), "particles.h5");

    sph::ParticleSet q;
    sph::StateInfo qi;
    sph::readState(file, q, qi);
    EXPECT_EQ(q.size(), 20u);
}


TEST(StateFile, failedWriteLeavesNoFileAndNamesIt)
{
    TmpDir tmp("sphStateTest");
    const auto file = tmp.path / "noSuchDir" / "particles.h5";
    try
    {
        sph::writeState(file, awkwardSet(4), someInfo());
        FAIL() << "no FatalError";
    }
    catch (const sph::FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(tmp.path / "noSuchDir"));

    // inconsistent field lengths are refused before anything is written
    auto p = awkwardSet(4);
    p.rho.pop_back();
    const auto file2 = tmp.path / "bad.h5";
    EXPECT_THROW(sph::writeState(file2, p, someInfo()), sph::FatalError);
    EXPECT_FALSE(fs::exists(file2));
    EXPECT_FALSE(fs::exists(tmp.path / "bad.h5.tmp"));
}


TEST(StateFile, missingOrNonHdf5FileIsFatalNamingIt)
{
    TmpDir tmp("sphStateTest");
    const auto missing = tmp.path / "missing.h5";
    std::string msg = fatalMessage(missing);
    EXPECT_NE(msg.find(missing.string()), std::string::npos) << msg;

    const auto text = tmp.path / "text.h5";
    std::ofstream(text) << "FoamFile { }\n";
    msg = fatalMessage(text);
    EXPECT_NE(msg.find(text.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("not an HDF5 file"), std::string::npos) << msg;
}


TEST(StateFile, missingDatasetIsFatalNamingFileAndDataset)
{
    TmpDir tmp("sphStateTest");
    const auto file = tmp.path / "particles.h5";
    sph::writeState(file, awkwardSet(8), someInfo());
    editFile(file, [](hid_t f) { ASSERT_GE(H5Ldelete(f, "/particles/drho", H5P_DEFAULT), 0); });

    const std::string msg = fatalMessage(file);
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("/particles/drho"), std::string::npos) << msg;
    EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
}


TEST(StateFile, wrongLengthIsFatalNamingFileAndDataset)
{
    TmpDir tmp("sphStateTest");
    const auto file = tmp.path / "particles.h5";
    sph::writeState(file, awkwardSet(8), someInfo());
    editFile(file, [](hid_t f) {
        ASSERT_GE(H5Ldelete(f, "/particles/layer", H5P_DEFAULT), 0);
        const hsize_t n = 7;
        std::vector<std::int32_t> a(n, 0);
        hid_t s = H5Screate_simple(1, &n, nullptr);
        hid_t d = H5Dcreate2(f, "/particles/layer", H5T_STD_I32LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        H5Dwrite(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data());
        H5Dclose(d);
        H5Sclose(s);
    });
    const std::string msg = fatalMessage(file);
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("/particles/layer"), std::string::npos) << msg;
    EXPECT_NE(msg.find("7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("8"), std::string::npos) << msg;
}


TEST(StateFile, wrongTypeMissingAttributeAndBadFormatAreFatal)
{
    TmpDir tmp("sphStateTest");
    const auto file = tmp.path / "particles.h5";

    // integer data where floating point is expected
    sph::writeState(file, awkwardSet(3), someInfo());
    editFile(file, [](hid_t f) {
        H5Ldelete(f, "/particles/m", H5P_DEFAULT);
        const hsize_t n = 3;
        std::vector<std::int64_t> a(n, 1);
        hid_t s = H5Screate_simple(1, &n, nullptr);
        hid_t d = H5Dcreate2(f, "/particles/m", H5T_STD_I64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        H5Dwrite(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data());
        H5Dclose(d);
        H5Sclose(s);
    });
    std::string msg = fatalMessage(file);
    EXPECT_NE(msg.find("/particles/m"), std::string::npos) << msg;
    EXPECT_NE(msg.find("floating point"), std::string::npos) << msg;

    // missing root attribute
    sph::writeState(file, awkwardSet(3), someInfo());
    editFile(file, [](hid_t f) { H5Adelete(f, "dt"); });
    msg = fatalMessage(file);
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("'dt'"), std::string::npos) << msg;

    // another format version
    sph::writeState(file, awkwardSet(3), someInfo());
    editFile(file, [](hid_t f) {
        H5Adelete(f, "format");
        hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, H5T_VARIABLE);
        hid_t s = H5Screate(H5S_SCALAR);
        hid_t a = H5Acreate2(f, "format", t, s, H5P_DEFAULT, H5P_DEFAULT);
        const char* v = "twoPhaseSph particles 2";
        H5Awrite(a, t, &v);
        H5Aclose(a);
        H5Sclose(s);
        H5Tclose(t);
    });
    msg = fatalMessage(file);
    EXPECT_NE(msg.find("twoPhaseSph particles 2"), std::string::npos) << msg;

    // invalid particle kind
    sph::writeState(file, awkwardSet(3), someInfo());
    editFile(file, [](hid_t f) {
        hid_t d = H5Dopen2(f, "/particles/kind", H5P_DEFAULT);
        const std::uint8_t k[3] = {0, 7, 1};
        H5Dwrite(d, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, k);
        H5Dclose(d);
    });
    msg = fatalMessage(file);
    EXPECT_NE(msg.find("/particles/kind"), std::string::npos) << msg;
}


TEST(StateFile, acceptsOtherIntegerWidthsAndFixedLengthStrings)
{
    // what a user's h5py script might write: int64 everywhere, fixed-length names
    TmpDir tmp("sphStateTest");
    const auto file = tmp.path / "particles.h5";
    sph::writeState(file, awkwardSet(5), someInfo());
    editFile(file, [](hid_t f) {
        for (const char* name : {"phase", "kind"})
        {
            H5Ldelete(f, (std::string("/particles/") + name).c_str(), H5P_DEFAULT);
            const hsize_t n = 5;
            std::vector<std::int64_t> a = {0, 1, 2, 1, 0};
            hid_t s = H5Screate_simple(1, &n, nullptr);
            hid_t d = H5Dcreate2(f, (std::string("/particles/") + name).c_str(), H5T_STD_I64LE, s,
                                 H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
            H5Dwrite(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data());
            H5Dclose(d);
            H5Sclose(s);
        }
        H5Adelete(f, "phaseNames");
        hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, 8);
        const hsize_t n = 2;
        hid_t s = H5Screate_simple(1, &n, nullptr);
        hid_t a = H5Acreate2(f, "phaseNames", t, s, H5P_DEFAULT, H5P_DEFAULT);
        const char names[16] = {'w', 'a', 't', 'e', 'r', 0, 0, 0, 'a', 'i', 'r', 0, 0, 0, 0, 0};
        H5Awrite(a, t, names);
        H5Aclose(a);
        H5Sclose(s);
        H5Tclose(t);
    });
    sph::ParticleSet q;
    sph::StateInfo qi;
    sph::readState(file, q, qi);
    EXPECT_EQ(q.phase, (std::vector<std::int32_t>{0, 1, 2, 1, 0}));
    EXPECT_EQ(q.kind, (std::vector<std::uint8_t>{0, 1, 2, 1, 0}));
    EXPECT_EQ(qi.phaseNames, (std::vector<std::string>{"water", "air"}));
}


TEST(StateFile, h5pyReadsTheDocumentedLayout)
{
    const char* python = "/usr/bin/python3";
    if (std::system("/usr/bin/python3 -c 'import h5py' > /dev/null 2>&1") != 0)
        GTEST_SKIP() << python << " with h5py not available";

    TmpDir tmp("sphStateTest");
    const auto file = tmp.path / "particles.h5";
    auto p = awkwardSet(6);
    p.x[0] = 0.25;
    p.p[5] = 101325.0;
    sph::writeState(file, p, someInfo());
    sph::StateInfo emptyNames;
    sph::writeState(tmp.path / "empty.h5", sph::ParticleSet{}, emptyNames);

    const auto script = tmp.path / "check.py";
    std::ofstream(script) << "import sys, h5py\n"
                             "f = h5py.File(sys.argv[1], 'r')\n"
                             "a = f.attrs\n"
                             "def s(x): return x.decode() if isinstance(x, bytes) else str(x)\n"
                             "assert s(a['format']) == 'twoPhaseSph particles 1', a['format']\n"
                             "assert int(a['nParticles']) == 6\n"
                             "assert int(a['step']) == 1234567890123\n"
                             "assert abs(float(a['time']) - 0.3) < 1e-15\n"
                             "assert [s(x) for x in a['phaseNames']] == ['water', 'air'], a['phaseNames']\n"
                             "assert len(a['groupNames']) == 3\n"
                             "P = f['particles']\n"
                             "assert P['x'][0] == 0.25 and P['p'][5] == 101325.0\n"
                             "assert P['kind'].dtype.name == 'uint8' and P['id'].dtype.name == 'int64'\n"
                             "assert P['phase'].dtype.name == 'int32' and P['rho'].dtype.name == 'float64'\n"
                             "assert sorted(P.keys()) == sorted('x y u v rho p ax ay drho k m nx ny wx wy "
                             "phase layer group kind id'.split())\n"
                             "e = h5py.File(sys.argv[2], 'r')\n"
                             "assert len(e.attrs['phaseNames']) == 0 and e['particles/x'].shape == (0,)\n"
                             "print('ok')\n";
    const std::string cmd = std::string(python) + " " + script.string() + " " + file.string() + " "
                          + (tmp.path / "empty.h5").string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}
