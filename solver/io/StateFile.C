#include "StateFile.H"

#include "AtomicFile.H"
#include "Error.H"

#include <hdf5.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

#include <unistd.h>

namespace sph
{
namespace
{

//- Owns one HDF5 identifier and closes it with the matching H5?close
class H5Id
{
public:
    using Closer = herr_t (*)(hid_t);
    H5Id() = default;
    H5Id(hid_t id, Closer c) : id_(id), close_(c) {}
    H5Id(const H5Id&) = delete;
    H5Id& operator=(const H5Id&) = delete;
    H5Id(H5Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
    H5Id& operator=(H5Id&& o) noexcept
    {
        if (this != &o) { reset(); id_ = o.id_; close_ = o.close_; o.id_ = -1; }
        return *this;
    }
    ~H5Id() { reset(); }
    void reset()
    {
        if (id_ >= 0 && close_) close_(id_);
        id_ = -1;
    }
    //- Close now and report failure (used for the file, where close flushes)
    bool close()
    {
        const bool ok = id_ < 0 || !close_ || close_(id_) >= 0;
        id_ = -1;
        return ok;
    }
    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    operator hid_t() const { return id_; }

private:
    hid_t id_ = -1;
    Closer close_ = nullptr;
};

//- Silences HDF5's automatic error printing while in scope; our own
//  FatalErrors carry the message instead.
class H5Quiet
{
public:
    H5Quiet()
    {
        H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~H5Quiet() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
    H5Quiet(const H5Quiet&) = delete;
    H5Quiet& operator=(const H5Quiet&) = delete;

private:
    H5E_auto2_t func_ = nullptr;
    void* data_ = nullptr;
};

//- The innermost message of the current HDF5 error stack ("" if none)
std::string h5Message()
{
    std::string msg;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD,
             [](unsigned n, const H5E_error2_t* e, void* d) -> herr_t {
                 if (n == 0 && e->desc) *static_cast<std::string*>(d) = e->desc;
                 return 0;
             },
             &msg);
    H5Eclear2(H5E_DEFAULT);
    return msg;
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what)
{
    const std::string h5 = h5Message();
    throw FatalError(file.string() + ": " + what + (h5.empty() ? "" : " (HDF5: " + h5 + ")"));
}

template<class T> struct H5Types;
template<> struct H5Types<double>
{
    static hid_t file() { return H5T_IEEE_F64LE; }
    static hid_t mem() { return H5T_NATIVE_DOUBLE; }
    static constexpr H5T_class_t cls = H5T_FLOAT;
};
template<> struct H5Types<std::int32_t>
{
    static hid_t file() { return H5T_STD_I32LE; }
    static hid_t mem() { return H5T_NATIVE_INT32; }
    static constexpr H5T_class_t cls = H5T_INTEGER;
};
template<> struct H5Types<std::uint8_t>
{
    static hid_t file() { return H5T_STD_U8LE; }
    static hid_t mem() { return H5T_NATIVE_UINT8; }
    static constexpr H5T_class_t cls = H5T_INTEGER;
};
template<> struct H5Types<std::int64_t>
{
    static hid_t file() { return H5T_STD_I64LE; }
    static hid_t mem() { return H5T_NATIVE_INT64; }
    static constexpr H5T_class_t cls = H5T_INTEGER;
};

H5Id vlenStringType()
{
    H5Id t(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    return t;
}

// ---------------------------------------------------------------- writing

template<class T>
void writeScalarAttr(const std::filesystem::path& file, hid_t loc, const char* name, const T& value)
{
    H5Id space(H5Screate(H5S_SCALAR), H5Sclose);
    H5Id attr(H5Acreate2(loc, name, H5Types<T>::file(), space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.valid() || H5Awrite(attr, H5Types<T>::mem(), &value) < 0)
        fail(file, std::string("cannot write attribute '") + name + "'");
}

void writeStringAttr(const std::filesystem::path& file, hid_t loc, const char* name, const std::string& value)
{
    H5Id type = vlenStringType();
    H5Id space(H5Screate(H5S_SCALAR), H5Sclose);
    H5Id attr(H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    const char* s = value.c_str();
    if (!attr.valid() || H5Awrite(attr, type, &s) < 0)
        fail(file, std::string("cannot write attribute '") + name + "'");
}

void writeStringArrayAttr(const std::filesystem::path& file, hid_t loc, const char* name,
                          const std::vector<std::string>& values)
{
    H5Id type = vlenStringType();
    const hsize_t n = values.size();
    H5Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    H5Id attr(H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    std::vector<const char*> ptrs;
    ptrs.reserve(values.size());
    for (const auto& v : values) ptrs.push_back(v.c_str());
    if (!attr.valid() || (n > 0 && H5Awrite(attr, type, ptrs.data()) < 0))
        fail(file, std::string("cannot write attribute '") + name + "'");
}

void writeDoubleArrayAttr(const std::filesystem::path& file, hid_t loc, const char* name,
                          const std::vector<double>& values)
{
    const hsize_t n = values.size();
    H5Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    H5Id attr(H5Acreate2(loc, name, H5Types<double>::file(), space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.valid() || (n > 0 && H5Awrite(attr, H5Types<double>::mem(), values.data()) < 0))
        fail(file, std::string("cannot write attribute '") + name + "'");
}

template<class T>
void writeDataset(const std::filesystem::path& file, hid_t group, const char* name, const std::vector<T>& a)
{
    const hsize_t n = a.size();
    H5Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    // no modification times in the object headers: the same state gives the same bytes
    H5Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    if (!dcpl.valid() || H5Pset_obj_track_times(dcpl, false) < 0) fail(file, "cannot set up a dataset");
    H5Id ds(H5Dcreate2(group, name, H5Types<T>::file(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
    if (!ds.valid() || (n > 0 && H5Dwrite(ds, H5Types<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data()) < 0))
        fail(file, std::string("cannot write dataset /particles/") + name);
}

//- The state as the bytes of an HDF5 file. HDF5 builds it in memory (the
//  core driver without a backing store) and never touches the disk: the
//  bytes are written by writeFileAtomically, so a full disk is one clear
//  error. (Written through HDF5's own file driver, a failed flush left the
//  file open in the library, whose exit handler then crashed with SIGSEGV
//  after our error message: issue 15.)
std::vector<unsigned char> fileImage(const std::filesystem::path& file, const ParticleSet& p, const StateInfo& info)
{
    const std::size_t n = p.size();
    p.forEachReal([&](const char* name, const auto& a) {
        if (a.size() != n)
            throw FatalError(file.string() + ": cannot write: field '" + name + "' has " + std::to_string(a.size())
                             + " values, x has " + std::to_string(n));
    });
    p.forEachInt([&](const char* name, const auto& a) {
        if (a.size() != n)
            throw FatalError(file.string() + ": cannot write: field '" + name + "' has " + std::to_string(a.size())
                             + " values, x has " + std::to_string(n));
    });

    H5Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    const std::size_t increment = std::max<std::size_t>(std::size_t(1) << 20, 64 * n);
    if (!fapl.valid() || H5Pset_fapl_core(fapl, increment, 0) < 0)
        fail(file, "cannot set up HDF5's in-memory file driver");
    // a name no file has: HDF5 looks for an existing file of the name first
    static std::atomic<unsigned> serial{0};
    const std::string memName = "/nonexistent/twoPhaseSph-in-memory-" + std::to_string(::getpid()) + "-"
                              + std::to_string(serial++) + ".h5";
    H5Id f(H5Fcreate(memName.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose);
    if (!f.valid()) fail(file, "cannot create an HDF5 file in memory");

    writeStringAttr(file, f, "format", stateFileFormat);
    writeScalarAttr(file, f, "nParticles", static_cast<std::int64_t>(n));
    writeScalarAttr(file, f, "time", info.time);
    writeScalarAttr(file, f, "step", info.step);
    writeScalarAttr(file, f, "dt", info.dt);
    writeScalarAttr(file, f, "dx", info.dx);
    writeScalarAttr(file, f, "h", info.h);
    writeStringArrayAttr(file, f, "phaseNames", info.phaseNames);
    writeStringArrayAttr(file, f, "groupNames", info.groupNames);
    writeScalarAttr(file, f, "wallWork", info.wallWork);
    writeScalarAttr(file, f, "wallImpulseX", info.wallImpulse[0]);
    writeScalarAttr(file, f, "wallImpulseY", info.wallImpulse[1]);
    writeScalarAttr(file, f, "guardImpulseX", info.guardImpulse[0]);
    writeScalarAttr(file, f, "guardImpulseY", info.guardImpulse[1]);
    writeScalarAttr(file, f, "guardCorrections", info.guardCorrections);
    writeScalarAttr(file, f, "liquidDepth", info.liquidDepth);
    if (info.processor >= 0)
    {
        writeScalarAttr(file, f, "processor", static_cast<std::int64_t>(info.processor));
        writeScalarAttr(file, f, "nProcessors", static_cast<std::int64_t>(info.subdomains.size() / 4));
        writeDoubleArrayAttr(file, f, "subdomains", info.subdomains);
    }
    if (!info.bodies.empty())
    {
        // bodyNames + bodyStates: 9 numbers per body (x y theta u v omega ax ay alpha)
        std::vector<std::string> names;
        std::vector<double> states;
        for (const auto& b : info.bodies)
        {
            names.push_back(b.name);
            for (double v : {b.x, b.y, b.theta, b.u, b.v, b.omega, b.ax, b.ay, b.alpha}) states.push_back(v);
        }
        writeStringArrayAttr(file, f, "bodyNames", names);
        writeDoubleArrayAttr(file, f, "bodyStates", states);
    }

    {
        H5Id gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
        if (!gcpl.valid() || H5Pset_obj_track_times(gcpl, false) < 0) fail(file, "cannot set up group /particles");
        H5Id g(H5Gcreate2(f, "particles", H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose);
        if (!g.valid()) fail(file, "cannot create group /particles");
        p.forEachReal([&](const char* name, const auto& a) { writeDataset(file, g, name, a); });
        p.forEachInt([&](const char* name, const auto& a) { writeDataset(file, g, name, a); });
    }
    if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) fail(file, "cannot flush the HDF5 file in memory");
    const ssize_t size = H5Fget_file_image(f, nullptr, 0);
    if (size <= 0) fail(file, "cannot get the HDF5 file image");
    std::vector<unsigned char> image(static_cast<std::size_t>(size));
    if (H5Fget_file_image(f, image.data(), image.size()) != size) fail(file, "cannot copy the HDF5 file image");
    if (!f.close()) fail(file, "cannot close the HDF5 file in memory");
    return image;
}

// ---------------------------------------------------------------- reading

H5Id openAttr(const std::filesystem::path& file, hid_t loc, const char* name)
{
    const htri_t e = H5Aexists(loc, name);
    if (e <= 0) fail(file, std::string("attribute '") + name + "' missing (not a twoPhaseSph state file?)");
    H5Id a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    if (!a.valid()) fail(file, std::string("cannot open attribute '") + name + "'");
    return a;
}

hssize_t attrSize(const H5Id& a)
{
    H5Id space(H5Aget_space(a), H5Sclose);
    return H5Sget_simple_extent_npoints(space);
}

template<class T>
T readScalarAttr(const std::filesystem::path& file, hid_t loc, const char* name)
{
    H5Id a = openAttr(file, loc, name);
    H5Id type(H5Aget_type(a), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type);
    if (cls != H5T_INTEGER && cls != H5T_FLOAT)
        fail(file, std::string("attribute '") + name + "' is not a number");
    if (std::is_integral_v<T> && cls != H5T_INTEGER)
        fail(file, std::string("attribute '") + name + "' must be an integer");
    if (attrSize(a) != 1) fail(file, std::string("attribute '") + name + "' must be a single value");
    T v{};
    if (H5Aread(a, H5Types<T>::mem(), &v) < 0) fail(file, std::string("cannot read attribute '") + name + "'");
    return v;
}

std::vector<double> readDoubleArrayAttr(const std::filesystem::path& file, hid_t loc, const char* name)
{
    H5Id a = openAttr(file, loc, name);
    H5Id type(H5Aget_type(a), H5Tclose);
    if (H5Tget_class(type) != H5T_FLOAT) fail(file, std::string("attribute '") + name + "' is not an array of numbers");
    const hssize_t n = attrSize(a);
    std::vector<double> v(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
    if (!v.empty() && H5Aread(a, H5Types<double>::mem(), v.data()) < 0)
        fail(file, std::string("cannot read attribute '") + name + "'");
    return v;
}

std::vector<std::string> readStringsAttr(const std::filesystem::path& file, hid_t loc, const char* name)
{
    H5Id a = openAttr(file, loc, name);
    H5Id type(H5Aget_type(a), H5Tclose);
    if (H5Tget_class(type) != H5T_STRING) fail(file, std::string("attribute '") + name + "' is not a string");
    const hssize_t n = attrSize(a);
    std::vector<std::string> out;
    if (n <= 0) return out;

    if (H5Tis_variable_str(type) > 0)
    {
        H5Id mem = vlenStringType();
        std::vector<char*> buf(static_cast<std::size_t>(n), nullptr);
        if (H5Aread(a, mem, buf.data()) < 0) fail(file, std::string("cannot read attribute '") + name + "'");
        for (char* s : buf) out.emplace_back(s ? s : "");
        H5Id space(H5Aget_space(a), H5Sclose);
        H5Dvlen_reclaim(mem, space, H5P_DEFAULT, buf.data());
    }
    else
    {
        const std::size_t len = H5Tget_size(type);
        H5Id mem(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mem, len);
        H5Tset_strpad(mem, H5T_STR_NULLPAD);
        std::vector<char> buf(len * static_cast<std::size_t>(n), '\0');
        if (H5Aread(a, mem, buf.data()) < 0) fail(file, std::string("cannot read attribute '") + name + "'");
        for (hssize_t i = 0; i < n; ++i)
        {
            const char* s = buf.data() + static_cast<std::size_t>(i) * len;
            out.emplace_back(s, strnlen(s, len));
        }
    }
    return out;
}

template<class T>
void readDataset(const std::filesystem::path& file, hid_t group, const char* name, std::size_t n, std::vector<T>& a)
{
    const std::string where = std::string("dataset /particles/") + name;
    if (H5Lexists(group, name, H5P_DEFAULT) <= 0) fail(file, where + " missing");
    H5Id ds(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) fail(file, "cannot open " + where);

    H5Id space(H5Dget_space(ds), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space);
    hsize_t dim = 0;
    if (rank != 1 || H5Sget_simple_extent_dims(space, &dim, nullptr) != 1)
        fail(file, where + " must be one-dimensional");
    if (dim != n)
        fail(file, where + " has " + std::to_string(dim) + " values, expected nParticles = " + std::to_string(n));

    H5Id type(H5Dget_type(ds), H5Tclose);
    if (H5Tget_class(type) != H5Types<T>::cls)
        fail(file, where + (H5Types<T>::cls == H5T_FLOAT ? " must hold floating point values"
                                                          : " must hold integer values"));
    a.assign(n, T{});
    if (n > 0 && H5Dread(ds, H5Types<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data()) < 0)
        fail(file, "cannot read " + where);
}

} // namespace


void writeState(const std::filesystem::path& file, const ParticleSet& p, const StateInfo& info)
{
    std::vector<unsigned char> image;
    {
        H5Quiet quiet;
        image = fileImage(file, p, info);
    }
    writeFileAtomically(file, image.data(), image.size());
}


//- The root group's attributes (StateFile.H's layout) of an open state file
static StateInfo readInfo(const std::filesystem::path& file, hid_t f)
{
    StateInfo in;
    in.time = readScalarAttr<double>(file, f, "time");
    in.step = readScalarAttr<std::int64_t>(file, f, "step");
    in.dt = readScalarAttr<double>(file, f, "dt");
    in.dx = readScalarAttr<double>(file, f, "dx");
    in.h = readScalarAttr<double>(file, f, "h");
    in.phaseNames = readStringsAttr(file, f, "phaseNames");
    in.groupNames = readStringsAttr(file, f, "groupNames");
    // optional (files written before they existed): 0
    const auto optional = [&](const char* name) {
        return H5Aexists(f, name) > 0 ? readScalarAttr<double>(file, f, name) : 0.0;
    };
    in.wallWork = optional("wallWork");
    in.wallImpulse[0] = optional("wallImpulseX");
    in.wallImpulse[1] = optional("wallImpulseY");
    in.guardImpulse[0] = optional("guardImpulseX");
    in.guardImpulse[1] = optional("guardImpulseY");
    if (H5Aexists(f, "guardCorrections") > 0)
    {
        in.guardCorrections = readScalarAttr<std::int64_t>(file, f, "guardCorrections");
        if (in.guardCorrections < 0) fail(file, "attribute 'guardCorrections' is negative");
    }
    in.liquidDepth = optional("liquidDepth");
    if (H5Aexists(f, "processor") > 0)
    {
        const auto proc = readScalarAttr<std::int64_t>(file, f, "processor");
        const auto nProc = readScalarAttr<std::int64_t>(file, f, "nProcessors");
        in.subdomains = readDoubleArrayAttr(file, f, "subdomains");
        if (nProc < 1 || proc < 0 || proc >= nProc)
            fail(file, "attribute 'processor' is " + std::to_string(proc) + " of 'nProcessors' "
                       + std::to_string(nProc) + " (0 <= processor < nProcessors)");
        if (in.subdomains.size() != 4 * static_cast<std::size_t>(nProc))
            fail(file, "attribute 'subdomains' has " + std::to_string(in.subdomains.size()) + " values for "
                       + std::to_string(nProc) + " processors (4 per processor: xmin ymin xmax ymax)");
        in.processor = static_cast<int>(proc);
    }
    if (H5Aexists(f, "bodyNames") > 0)
    {
        const auto names = readStringsAttr(file, f, "bodyNames");
        const auto states = readDoubleArrayAttr(file, f, "bodyStates");
        if (states.size() != 9 * names.size())
            fail(file, "attribute 'bodyStates' has " + std::to_string(states.size()) + " values for "
                       + std::to_string(names.size()) + " bodies (9 per body: x y theta u v omega ax ay alpha)");
        for (std::size_t b = 0; b < names.size(); ++b)
        {
            const double* s9 = states.data() + 9 * b;
            in.bodies.push_back({names[b], s9[0], s9[1], s9[2], s9[3], s9[4], s9[5], s9[6], s9[7], s9[8]});
        }
    }
    return in;
}

void readState(const std::filesystem::path& file, ParticleSet& p, StateInfo& info)
{
    namespace fs = std::filesystem;
    H5Quiet quiet;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw FatalError(file.string() + ": no such state file");
    if (H5Fis_hdf5(file.c_str()) <= 0)
    {
        H5Eclear2(H5E_DEFAULT);
        throw FatalError(file.string() + ": not an HDF5 file");
    }
    H5Id f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!f.valid()) fail(file, "cannot open");

    const auto format = readStringsAttr(file, f, "format");
    const std::string tag = "twoPhaseSph particles ";
    if (format.size() != 1 || format[0].rfind(tag, 0) != 0)
        fail(file, "attribute 'format' is not '" + std::string(stateFileFormat) + "'");
    if (format[0] != stateFileFormat)
        fail(file, "format '" + format[0] + "' is not supported (this version reads '" + stateFileFormat + "')");

    const std::int64_t nParticles = readScalarAttr<std::int64_t>(file, f, "nParticles");
    if (nParticles < 0) fail(file, "attribute 'nParticles' is negative");
    const auto n = static_cast<std::size_t>(nParticles);

    StateInfo in = readInfo(file, f);

    if (H5Lexists(f, "particles", H5P_DEFAULT) <= 0) fail(file, "group /particles missing");
    H5Id g(H5Gopen2(f, "particles", H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(file, "cannot open group /particles");

    ParticleSet q;
    q.forEachReal([&](const char* name, auto& a) {
        // optional fields (ParticleSet.H): the viscosity switch k defaults to 1
        if (std::string(name) == "k" && H5Lexists(g, name, H5P_DEFAULT) <= 0) { a.assign(n, 1.0); return; }
        readDataset(file, g, name, n, a);
    });
    q.forEachInt([&](const char* name, auto& a) { readDataset(file, g, name, n, a); });

    for (std::size_t i = 0; i < n; ++i)
        if (q.kind[i] > static_cast<std::uint8_t>(ParticleKind::body))
            fail(file, "dataset /particles/kind: particle " + std::to_string(i) + " has kind "
                           + std::to_string(q.kind[i]) + " (valid: 0 fluid, 1 wall, 2 body)");

    p = std::move(q);
    info = std::move(in);
}


void validateState(const std::filesystem::path& file, const ParticleSet& p, const StateInfo& info)
{
    const std::size_t n = p.size();
    const auto number = [](double v) { std::ostringstream os; os << v; return os.str(); };
    if (n == 0) fail(file, "attribute 'nParticles' is 0: the state holds no particles (re-run seedParticles)");
    if (!std::isfinite(info.time)) fail(file, "attribute 'time' is " + number(info.time) + ", not a finite number");
    if (info.step < 0) fail(file, "attribute 'step' is " + std::to_string(info.step) + " (a step count, at least 0)");
    if (!std::isfinite(info.dt) || info.dt < 0.0)
        fail(file, "attribute 'dt' is " + number(info.dt) + " (the last step size: finite, at least 0)");
    for (const char* a : {"dx", "h"})
    {
        const double v = std::string(a) == "dx" ? info.dx : info.h;
        if (!std::isfinite(v) || v < 0.0)
            fail(file, std::string("attribute '") + a + "' is " + number(v)
                       + " (a length: finite and positive; 0 for a state that does not record it)");
    }
    if (!std::isfinite(info.liquidDepth) || info.liquidDepth < 0.0)
        fail(file, "attribute 'liquidDepth' is " + number(info.liquidDepth)
                   + " (the seeded liquid's depth: finite and positive; 0 for a state that does not record it)");
    const std::size_t nPhases = info.phaseNames.size();
    std::vector<std::int64_t> ids(p.id.begin(), p.id.end());
    std::sort(ids.begin(), ids.end());
    const auto dup = std::adjacent_find(ids.begin(), ids.end());
    if (dup != ids.end())
        fail(file, "dataset /particles/id: id " + std::to_string(*dup) + " appears more than once (ids are unique)");
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::string at = "particle " + std::to_string(i) + " (id " + std::to_string(p.id[i]) + ")";
        if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]))
            fail(file, "datasets /particles/x, y: " + at + " is at (" + number(p.x[i]) + ", " + number(p.y[i])
                       + "), not a finite position");
        if (!std::isfinite(p.u[i]) || !std::isfinite(p.v[i]))
            fail(file, "datasets /particles/u, v: " + at + " has the velocity (" + number(p.u[i]) + ", "
                       + number(p.v[i]) + ")");
        if (!(std::isfinite(p.m[i]) && p.m[i] > 0.0) || !(std::isfinite(p.rho[i]) && p.rho[i] > 0.0))
            fail(file, "datasets /particles/m, rho: " + at + " has m " + number(p.m[i]) + ", rho " + number(p.rho[i])
                       + " (both must be positive)");
        if (p.phase[i] < 0 || static_cast<std::size_t>(p.phase[i]) >= std::max<std::size_t>(nPhases, 1))
            fail(file, "dataset /particles/phase: " + at + " has phase " + std::to_string(p.phase[i])
                       + ", but the attribute 'phaseNames' lists " + std::to_string(nPhases) + " phase(s)");
        if (p.layer[i] < -1)
            fail(file, "dataset /particles/layer: " + at + " has layer " + std::to_string(p.layer[i])
                       + " (-1 for fluid, 0, 1, ... for wall layers; below -1 a parallel run's halo copy, never saved)");
    }
}

} // namespace sph
