#include "Communicator.H"

#include "Error.H"

#include <cstdlib>
#include <limits>
#include <numeric>

#ifdef SPH_HAVE_MPI
#include <mpi.h>
#endif

namespace sph
{

const Communicator& Communicator::serial()
{
    static const Communicator c(0, 1, false);
    return c;
}

bool Communicator::haveMpi()
{
#ifdef SPH_HAVE_MPI
    return true;
#else
    return false;
#endif
}

void packString(ByteBuffer& b, const std::string& s)
{
    pack<std::uint64_t>(b, s.size());
    const std::size_t at = b.size();
    b.resize(at + s.size());
    if (!s.empty()) std::memcpy(b.data() + at, s.data(), s.size());
}

std::string unpackString(const ByteBuffer& b, std::size_t& at)
{
    const auto n = static_cast<std::size_t>(unpack<std::uint64_t>(b, at));
    std::string s(b.data() + at, b.data() + at + n);
    at += n;
    return s;
}

#ifdef SPH_HAVE_MPI

namespace
{
void check(int rc, const char* what)
{
    if (rc != MPI_SUCCESS) throw FatalError(std::string("MPI: ") + what + " failed");
}
} // namespace

MpiSession::MpiSession()
{
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
}

MpiSession::~MpiSession() { MPI_Finalize(); }

const Communicator& Communicator::world()
{
    static const Communicator c = [] {
        int init = 0;
        MPI_Initialized(&init);
        if (!init) throw FatalError("Communicator::world() outside an MpiSession");
        int r = 0, s = 1;
        MPI_Comm_rank(MPI_COMM_WORLD, &r);
        MPI_Comm_size(MPI_COMM_WORLD, &s);
        return Communicator(r, s, true);
    }();
    return c;
}

int Communicator::localSize() const
{
    if (!mpi_) return 1;
    MPI_Comm node;
    check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node), "MPI_Comm_split_type");
    int n = 1;
    MPI_Comm_size(node, &n);
    MPI_Comm_free(&node);
    return n;
}

namespace
{
template<class T> T allReduce(T v, MPI_Datatype type, MPI_Op op)
{
    T r;
    check(MPI_Allreduce(&v, &r, 1, type, op, MPI_COMM_WORLD), "MPI_Allreduce");
    return r;
}
} // namespace

double Communicator::minAll(double v) const { return mpi_ ? allReduce(v, MPI_DOUBLE, MPI_MIN) : v; }
double Communicator::maxAll(double v) const { return mpi_ ? allReduce(v, MPI_DOUBLE, MPI_MAX) : v; }
double Communicator::sumAll(double v) const { return mpi_ ? allReduce(v, MPI_DOUBLE, MPI_SUM) : v; }
std::int64_t Communicator::sumAll(std::int64_t v) const { return mpi_ ? allReduce(v, MPI_INT64_T, MPI_SUM) : v; }

bool Communicator::anyAll(bool v) const { return mpi_ ? allReduce(v ? 1 : 0, MPI_INT, MPI_MAX) != 0 : v; }

void Communicator::sumAll(std::vector<double>& v) const
{
    if (!mpi_ || v.empty()) return;
    check(MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD),
          "MPI_Allreduce");
}

namespace
{
std::vector<int> displacements(const std::vector<int>& counts)
{
    std::vector<int> d(counts.size(), 0);
    for (std::size_t i = 1; i < counts.size(); ++i) d[i] = d[i - 1] + counts[i - 1];
    return d;
}

std::vector<ByteBuffer> split(const ByteBuffer& all, const std::vector<int>& counts)
{
    std::vector<ByteBuffer> out(counts.size());
    std::size_t at = 0;
    for (std::size_t r = 0; r < counts.size(); ++r)
    {
        out[r].assign(all.begin() + static_cast<std::ptrdiff_t>(at),
                      all.begin() + static_cast<std::ptrdiff_t>(at + static_cast<std::size_t>(counts[r])));
        at += static_cast<std::size_t>(counts[r]);
    }
    return out;
}

int sizeOf(const ByteBuffer& b)
{
    if (b.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw FatalError("MPI: a message of " + std::to_string(b.size()) + " bytes (more than 2 GB)");
    return static_cast<int>(b.size());
}
} // namespace

std::vector<ByteBuffer> Communicator::exchange(const std::vector<ByteBuffer>& send) const
{
    if (!mpi_) return send;
    std::vector<int> sc(size_), rc(size_);
    ByteBuffer flat;
    for (int r = 0; r < size_; ++r)
    {
        sc[r] = sizeOf(send[r]);
        flat.insert(flat.end(), send[r].begin(), send[r].end());
    }
    check(MPI_Alltoall(sc.data(), 1, MPI_INT, rc.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Alltoall");
    const auto sd = displacements(sc), rd = displacements(rc);
    ByteBuffer in(static_cast<std::size_t>(std::accumulate(rc.begin(), rc.end(), 0L)));
    check(MPI_Alltoallv(flat.data(), sc.data(), sd.data(), MPI_BYTE, in.data(), rc.data(), rd.data(), MPI_BYTE,
                        MPI_COMM_WORLD), "MPI_Alltoallv");
    return split(in, rc);
}

std::vector<ByteBuffer> Communicator::gather(const ByteBuffer& mine) const
{
    if (!mpi_) return {mine};
    int n = sizeOf(mine);
    std::vector<int> counts(size_);
    check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
    const auto d = displacements(counts);
    ByteBuffer all(rank_ == 0 ? static_cast<std::size_t>(std::accumulate(counts.begin(), counts.end(), 0L)) : 0);
    check(MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), d.data(), MPI_BYTE, 0, MPI_COMM_WORLD),
          "MPI_Gatherv");
    return rank_ == 0 ? split(all, counts) : std::vector<ByteBuffer>{};
}

std::vector<ByteBuffer> Communicator::allGather(const ByteBuffer& mine) const
{
    if (!mpi_) return {mine};
    int n = sizeOf(mine);
    std::vector<int> counts(size_);
    check(MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
    const auto d = displacements(counts);
    ByteBuffer all(static_cast<std::size_t>(std::accumulate(counts.begin(), counts.end(), 0L)));
    check(MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), d.data(), MPI_BYTE, MPI_COMM_WORLD),
          "MPI_Allgatherv");
    return split(all, counts);
}

void Communicator::broadcast(ByteBuffer& b) const
{
    if (!mpi_) return;
    std::uint64_t n = b.size();
    check(MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
    b.resize(static_cast<std::size_t>(n));
    check(MPI_Bcast(b.data(), static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD), "MPI_Bcast");
}

void Communicator::abort(int status) const
{
    if (mpi_) MPI_Abort(MPI_COMM_WORLD, status);
    std::exit(status);
}

#else   // no MPI: one process

MpiSession::MpiSession()
{
    throw FatalError("-parallel: this build of twoPhaseSph has no MPI (install libopenmpi-dev, e.g. with "
                     "etc/bootstrap, and build again: CMake finds it, SPH_MPI)");
}
MpiSession::~MpiSession() = default;

const Communicator& Communicator::world()
{
    throw FatalError("-parallel: this build of twoPhaseSph has no MPI");
}

int Communicator::localSize() const { return 1; }
double Communicator::minAll(double v) const { return v; }
double Communicator::maxAll(double v) const { return v; }
double Communicator::sumAll(double v) const { return v; }
std::int64_t Communicator::sumAll(std::int64_t v) const { return v; }
bool Communicator::anyAll(bool v) const { return v; }
void Communicator::sumAll(std::vector<double>&) const {}
std::vector<ByteBuffer> Communicator::exchange(const std::vector<ByteBuffer>& send) const { return send; }
std::vector<ByteBuffer> Communicator::gather(const ByteBuffer& mine) const { return {mine}; }
std::vector<ByteBuffer> Communicator::allGather(const ByteBuffer& mine) const { return {mine}; }
void Communicator::broadcast(ByteBuffer&) const {}
void Communicator::abort(int status) const { std::exit(status); }

#endif

} // namespace sph
