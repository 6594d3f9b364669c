/*---------------------------------------------------------------------------*\
  twoPhaseSph: StateFile

  The particle state file <case>/<time>/particles.h5: what the solver writes
  every write interval and restarts from, what seedParticles and
  makeBoundaryParticles produce in 0/, and what the post-processing
  utilities (sphToVTK, probeParticles) read.

  HDF5 layout ("twoPhaseSph particles 1"); any HDF5 tool (h5dump, h5py) can
  read or write it:

    /                          root group, attributes:
        format       string    "twoPhaseSph particles 1"
        nParticles   int64     number of particles N
        time         float64   simulated time [s]
        step         int64     time step index
        dt           float64   last time step [s]
        dx           float64   particle spacing [m]
        h            float64   smoothing length [m]
        phaseNames   string[]  phase index -> name (variable-length UTF-8
                               strings; may be empty)
        groupNames   string[]  wall/body group index -> name (may be empty)
        wallWork     float64   work of the walls on the fluid since t = 0 [J/m]
        wallImpulseX, wallImpulseY
                     float64   their impulse on the fluid since t = 0 [N s/m]
                               (these three optional: missing = 0)
        guardImpulseX, guardImpulseY
                     float64   the wall-penetration guard's impulse on the fluid since
                               t = 0 [N s/m] (optional: missing = 0)
        guardCorrections
                     int64     the guard's particle corrections since t = 0 (optional)
        bodyNames    string[]  the rigid bodies (optional: none)
        bodyStates   float64[] 9 per body, in bodyNames' order: x y [m] theta [rad]
                               u v [m/s] omega [rad/s] ax ay [m/s^2] alpha [rad/s^2]
        processor    int64     a decomposed case's processor file only
                               (processorN/<time>/particles.h5): N
        nProcessors  int64     and the number of processors
        subdomains   float64[] 4 per processor, in processor order: xmin ymin
                               xmax ymax [m] of the box it owns (the outer
                               boxes reach +-inf); a particle at (x, y) belongs
                               to the box with xmin <= x < xmax, ymin <= y < ymax.
                               In a processor file wallWork, the impulses and
                               guardCorrections are that processor's share
                               (reconstructParticles sums them).
    /particles                 group, one 1-D dataset of length N per field
                               (see ParticleSet.H for their meaning):
        x y u v rho p ax ay drho k m nx ny wx wy float64 (k optional: missing = 1)
        phase layer group                        int32
        kind                                     uint8 (0 fluid, 1 wall, 2 body)
        id                                       int64

  Velocities (u, v of the particles, of free bodies) are the leapfrog's
  half-step values: at t - dt/2 for the saved time t (about u + dt/2 ax at t).

  Example (h5py):
      f = h5py.File("0/particles.h5"); x = f["particles/x"][:]
      names = list(f.attrs["phaseNames"])

  Datasets are stored contiguous and uncompressed (fast, bitwise exact),
  without modification times: the same state gives the same bytes (cmp
  compares two runs' files).
  Writing is atomic: HDF5 builds the file in memory, the bytes go to
  "<file>.tmp", are fsync'ed and renamed over <file> (AtomicFile.H), so a
  killed run or a power cut never leaves a torn state file, and a full disk
  is a FatalError naming the file and the reason (the old file stays).

  Reading converts stored numeric types to the native ones (files written by
  h5py with other integer widths are accepted); strings may be variable- or
  fixed-length. Every problem (missing file, not HDF5, wrong format,
  missing dataset or attribute, wrong length) is a FatalError that names the
  file and the offending dataset or attribute.

  On file systems without POSIX locks (some NFS/Lustre mounts) HDF5 may
  refuse to open files; set HDF5_USE_FILE_LOCKING=FALSE in the environment.
\*---------------------------------------------------------------------------*/
#pragma once

#include "ParticleSet.H"

#include <filesystem>

namespace sph
{

//- Format tag written to the "format" root attribute
inline constexpr const char* stateFileFormat = "twoPhaseSph particles 1";

//- Write particles and state atomically to file (parent directory must exist)
void writeState(const std::filesystem::path& file, const ParticleSet& p, const StateInfo& info);

//- Read a state file; p and info are replaced. FatalError naming the file
//  (and the dataset or attribute) on any problem.
void readState(const std::filesystem::path& file, ParticleSet& p, StateInfo& info);

//- What a run or a post-processing of a state relies on, each problem a
//  FatalError naming the file and the attribute or dataset: at least one
//  particle; finite time, step >= 0, finite dt >= 0, dx and h finite and >= 0
//  (0: not recorded); finite positions and velocities, positive m and rho,
//  unique ids, phase indices within 'phaseNames'. readState itself reads any
//  well-formed file faithfully (NaN included); the solver and probeParticles
//  call this after it (sphToVTK does not: a broken state can still be looked at).
void validateState(const std::filesystem::path& file, const ParticleSet& p, const StateInfo& info);

} // namespace sph
