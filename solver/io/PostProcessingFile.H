/*---------------------------------------------------------------------------*\
  twoPhaseSph: PostProcessingFile

  Output of function objects (probes, forces, energy, ...) in OpenFOAM's
  layout, so that existing gnuplot/Python habits work:

      <case>/postProcessing/<functionName>/<startTime>/<fileName>

      # <header line 1>
      # <header line 2>
      # Time              p0                p1
      0.001               1234.5            -0.25
      0.002               1236.125          -0.25

  <startTime> is the time the run started from (timeName()), so a restarted
  run writes a new directory next to the earlier one, as OpenFOAM does; a
  file of the same name is overwritten. Values use "%.10g" in fixed-width,
  space-separated columns (at least 18 characters wide, wider for long
  column names). Rows are buffered; the caller calls flush() at least every
  write interval, and the destructor flushes.

  readPostProcessingFile() reads such a file (and OpenFOAM's own scalar
  files): '#' lines are header lines, the last '#' line before the first
  data row names the columns.

  writeValidationLine() writes <case>/postProcessing/validation.dat, the
  one-line summary that regression tests and tutorials compare:
      # key1 key2 ...
      value1 value2 ...
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace sph
{

//- The white-space separated words of a line (columns of a postProcessing row)
std::vector<std::string> splitWords(const std::string& line);

//- A name that becomes one path component under postProcessing/ (a function
//  object's name, a file name): letters, digits and _ - + . only, not starting
//  with '.', at most 200 characters, so that a case cannot write outside itself
bool isPathWord(const std::string& s);

class PostProcessingFile
{
public:
    //- Creates the directory and the file and writes the header.
    //  Column names must be non-empty words (no white space).
    //  writer non-empty (a post-processing utility: "probeParticles"): the
    //  file's first line says so ("# written by <writer>"), and an existing
    //  file without that line (the solver's run-time output of the same
    //  function object and start time) is not overwritten, unless overwrite:
    //  FatalError naming it. writer empty (the solver): truncated as before.
    PostProcessingFile(const std::filesystem::path& caseDir, const std::string& functionName,
                       double startTime, const std::string& fileName,
                       std::vector<std::string> headerLines, std::vector<std::string> columnNames,
                       const std::string& writer = "", bool overwrite = false);

    PostProcessingFile(const PostProcessingFile&) = delete;
    PostProcessingFile& operator=(const PostProcessingFile&) = delete;
    PostProcessingFile(PostProcessingFile&&) = default;
    PostProcessingFile& operator=(PostProcessingFile&&) = default;
    ~PostProcessingFile();

    //- Append one row: time then one value per column (FatalError if the
    //  count differs from the number of columns)
    void writeRow(double time, const std::vector<double>& values);

    //- Push buffered rows to the file
    void flush();

    const std::filesystem::path& path() const { return path_; }
    std::size_t nColumns() const { return widths_.size(); }

private:
    std::filesystem::path path_;
    std::ofstream os_;
    std::vector<std::size_t> widths_;   //!< width of each value column
    std::string line_;                  //!< reused row buffer
};


//- Contents of a postProcessing file
struct PostProcessingData
{
    std::vector<std::string> headerLines;   //!< '#' lines without "# ", column line excluded
    std::vector<std::string> columnNames;   //!< all columns, "Time" first for our files
    std::vector<std::vector<double>> rows;  //!< one vector per row, columnNames.size() values

    //- Index of a column (FatalError listing the columns if unknown)
    std::size_t columnIndex(const std::string& name) const;
    //- All values of one column
    std::vector<double> column(const std::string& name) const;
};

//- Read a postProcessing file. FatalError "<file>:<line>: ..." on a row
//  that is not numeric or has the wrong number of values.
PostProcessingData readPostProcessingFile(const std::filesystem::path& file);

//- Write <case>/postProcessing/validation.dat ("# keys" line, values line)
//  atomically. Keys and values must be non-empty words.
void writeValidationLine(const std::filesystem::path& caseDir,
                         const std::vector<std::pair<std::string, std::string>>& fields);

} // namespace sph
