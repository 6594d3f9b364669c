/*---------------------------------------------------------------------------*\
  twoPhaseSph: ControlDict

  system/controlDict with OpenFOAM's meanings (see
  etc/caseDicts/annotated/controlDict for every key):

      application     twoPhaseSph;
      startFrom       latestTime;     // startTime | latestTime
      startTime       0;
      endTime         1.5;
      deltaT          1e-4;           // first / fixed step [s]
      adjustTimeStep  yes;            // CFL eq. (14) + body-force limit
      maxCo           0.3;            // the CFL coefficient of eq. (14)
      maxDeltaT       1;              // optional upper bound [s]
      writeControl    adjustableRunTime;   // timeStep | runTime | adjustableRunTime
      writeInterval   0.05;
      writeTimes      (0.235 0.267);  // optional: extra write times [s]
                                      // (runTime / adjustableRunTime)
      purgeWrite      0;              // keep only the newest N written times (0: all)
      writeVTK        yes;            // VTK/fluid.vtu.series and VTK/walls.vtu.series
      writeFormat     binary;         // state files are HDF5 (binary) always
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

enum class WriteControl { timeStep, runTime, adjustableRunTime };
//- OpenFOAM's stopAt: at endTime; at once, writing the state; at once, without
//  writing; at the next write
enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };

struct ControlDict
{
    std::string application = "twoPhaseSph";
    bool startFromLatest = false;
    double startTime = 0.0;
    double endTime = 0.0;
    double deltaT = 1e-4;
    bool adjustTimeStep = true;
    double maxCo = 0.3;
    double maxDeltaT = 1e300;
    WriteControl writeControl = WriteControl::adjustableRunTime;
    double writeInterval = 0.1;
    std::vector<double> writeTimes;     //!< extra write times, ascending
    int purgeWrite = 0;
    bool writeVTK = true;
    StopAt stopAt = StopAt::endTime;
    bool runTimeModifiable = true;      //!< re-read while running when the file changes

    static ControlDict read(const std::filesystem::path& caseDir);
    //- The initial time of a case for the pre-processing utilities (seedParticles,
    //  makeBoundaryParticles write <startTime>/particles.h5, as OpenFOAM's setFields
    //  writes the startTime directory): startTime of system/controlDict, 0 without
    //  the file or the key; only that key is read (the utilities need no endTime)
    static double readStartTime(const std::filesystem::path& caseDir);

    //- The first write time after t: the next startTime + k writeInterval
    //  (also after a restart from a time off that grid) or the next of
    //  writeTimes, whichever comes first (runTime / adjustableRunTime)
    double nextWriteTime(double t) const;
    static ControlDict fromDictionary(const Dictionary& d);
};

} // namespace sph
