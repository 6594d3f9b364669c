/*---------------------------------------------------------------------------*\
  twoPhaseSph: SampleTable

  One output table of a function object (a probes field, the wave gauges'
  heights, energy.dat, ...): either a postProcessing file

      <case>/postProcessing/<functionName>/<startTime>/<fileName>

  written through PostProcessingFile, or (toStdout mode, probeParticles
  -stdout) rows kept in memory and printed by print() in the same format:

      # <functionName> <fileName>
      # <header lines>
      # Time    <column names>
      <rows>

  followed by a blank line. Numbers use "%.10g" (NaN prints as "nan", as
  OpenFOAM writes it) in columns at least 18 characters wide.
\*---------------------------------------------------------------------------*/
#pragma once

#include "PostProcessingFile.H"

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace sph
{

//- Where a function object's tables go
struct SampleOutput
{
    std::filesystem::path caseDir;
    double startTime = 0.0;
    bool toStdout = false;
    std::string writer;       //!< a post-processing utility's name ("": the solver); PostProcessingFile
    bool overwrite = false;   //!< with writer: replace a file it did not write
};

class SampleTable
{
public:
    SampleTable(const SampleOutput& out, const std::string& functionName, const std::string& fileName,
                std::vector<std::string> headerLines, std::vector<std::string> columnNames);

    //- Append one row (FatalError if the number of values differs from the
    //  number of columns)
    void writeRow(double time, const std::vector<double>& values);

    //- Push buffered rows to the file (no-op in toStdout mode)
    void flush();

    //- Print the kept rows (toStdout mode; nothing in file mode)
    void print(std::ostream& os) const;

    const std::string& fileName() const { return fileName_; }
    std::size_t nColumns() const { return columns_.size(); }
    std::size_t nRows() const { return nRows_; }

    //- The file written (empty in toStdout mode)
    std::filesystem::path path() const { return file_ ? file_->path() : std::filesystem::path(); }

private:
    std::string functionName_, fileName_;
    std::vector<std::string> header_, columns_;
    std::unique_ptr<PostProcessingFile> file_;
    std::string text_;          //!< toStdout mode: formatted rows
    std::size_t nRows_ = 0;
};

} // namespace sph
