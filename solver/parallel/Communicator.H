/*---------------------------------------------------------------------------*\
  twoPhaseSph: Communicator

  The processes of a parallel run (MPI ranks) and the few collective
  operations the solver needs, so that no other file includes <mpi.h>:
  reductions (min, max, sum, any), an all-to-all exchange of byte buffers
  (halos and migrating particles), a gather to rank 0 (output, function
  objects) and a broadcast from it.

  Communicator::serial() is one process (every operation an identity): the
  solver and the utilities without -parallel, and a build without MPI.
  Communicator::world() is MPI_COMM_WORLD inside an MpiSession (the solver's
  -parallel): the build finds MPI at configure time (SPH_MPI, on where it is
  found); without it -parallel is a fatal error saying so.

  An error on one rank while the others wait in a collective would hang the
  run: abort() ends every rank (MPI_Abort), and the solver's -parallel path
  calls it for any fatal error after printing the message.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace sph
{

using ByteBuffer = std::vector<char>;

class Communicator
{
public:
    //- One process
    static const Communicator& serial();
    //- MPI_COMM_WORLD (an MpiSession must exist); FatalError in a build without MPI
    static const Communicator& world();
    //- Whether this build has MPI
    static bool haveMpi();

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool parallel() const { return size_ > 1 || mpi_; }
    bool master() const { return rank_ == 0; }
    //- The processes on this machine (node): MPI_COMM_TYPE_SHARED's size; 1 when serial
    int localSize() const;

    double minAll(double v) const;
    double maxAll(double v) const;
    double sumAll(double v) const;
    std::int64_t sumAll(std::int64_t v) const;
    bool anyAll(bool v) const;
    //- Element-wise sum over the ranks, in place (every rank the same length)
    void sumAll(std::vector<double>& v) const;
    //- send[r] goes to rank r; returns what each rank sent to this one
    std::vector<ByteBuffer> exchange(const std::vector<ByteBuffer>& send) const;
    //- Every rank's buffer on rank 0 (in rank order); empty on the others
    std::vector<ByteBuffer> gather(const ByteBuffer& mine) const;
    //- Every rank's buffer on every rank (in rank order)
    std::vector<ByteBuffer> allGather(const ByteBuffer& mine) const;
    //- Rank 0's buffer on every rank
    void broadcast(ByteBuffer& b) const;
    //- End every rank with this exit status (MPI_Abort; std::exit when serial)
    [[noreturn]] void abort(int status) const;

private:
    Communicator(int rank, int size, bool mpi) : rank_(rank), size_(size), mpi_(mpi) {}
    int rank_, size_;
    bool mpi_;
};

//- MPI_Init / MPI_Finalize around a parallel run (the solver's -parallel)
class MpiSession
{
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
};

//- Append / read plain values and vectors of them to / from a byte buffer
template<class T> void pack(ByteBuffer& b, const T& v)
{
    const std::size_t at = b.size();
    b.resize(at + sizeof(T));
    std::memcpy(b.data() + at, &v, sizeof(T));
}
template<class T> T unpack(const ByteBuffer& b, std::size_t& at)
{
    T v;
    std::memcpy(&v, b.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
}
void packString(ByteBuffer& b, const std::string& s);
std::string unpackString(const ByteBuffer& b, std::size_t& at);

} // namespace sph
