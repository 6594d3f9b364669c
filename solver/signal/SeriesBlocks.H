/*---------------------------------------------------------------------------*\
  twoPhaseSph: SeriesBlocks

  Time-series tables as written by the function objects and by
  probeParticles -stdout, and plain whitespace columns:

      # wallPressure p               <- first block: its '#' header lines
      # Probe 0 (3.22 0.16)
      # Time              p0          <- the last '#' line names the columns
      0.001               1234.5      <- rows: time, then the values
      0.002               1236.1
                                      <- blank line
      # gauges h                      <- a '#' line after rows: a new block
      ...

  A '#' line (leading blanks allowed) that follows data rows starts a new
  block; blank lines are ignored (a blank line after a block's rows is kept
  on output). Every row of a block has the same number of values (at least
  two: time and one value), parsed as C numbers; "nan" is accepted (the
  probes write it where they are dry) and left to the caller, "inf" too.
  Errors: FatalError "<source>:<line>: ..." for a non-numeric entry or a row
  with a different number of values than the block's first row.

  Column names come from the block's last '#' line if it has one word per
  column ("# Time p0 p1"), else they are "Time", "column 2", ...
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace sph
{

struct SeriesBlock
{
    std::vector<std::string> headerLines;   //!< the '#' lines, verbatim, in order
    std::vector<std::string> columnNames;   //!< time first; one per column
    bool namedColumns = false;              //!< the last '#' line names the columns
    std::vector<double> time;               //!< one per row
    std::vector<std::vector<double>> values;   //!< [column][row], the columns after time
    std::vector<std::size_t> lines;         //!< input line of each row (1-based)
    bool blankAfter = false;                //!< a blank line followed the rows

    std::size_t nRows() const { return time.size(); }
    //- Input line of row i (i + 1 when lines is empty: a block made in code)
    std::size_t line(std::size_t i) const { return i < lines.size() ? lines[i] : i + 1; }
    //- "p0" for value column k (0-based, after time)
    const std::string& valueName(std::size_t k) const { return columnNames.at(k + 1); }
    //- "wallPressure p" (the first header line without '#'), or "" if none
    std::string title() const;
};

//- Read every block of the stream; source names it in messages
std::vector<SeriesBlock> readSeriesBlocks(std::istream& is, const std::string& source);

//- Write a block: its header lines with extraComments inserted before the
//  last '#' line (or, for a block without header, the comments and a
//  generated "# Time y1 y2 ..." column line), then the rows in the layout of
//  the postProcessing files ("%.10g", columns at least 18 wide, NaN as
//  "nan"), then a blank line if the input had one.
void writeSeriesBlock(std::ostream& os, const SeriesBlock& block, const std::vector<std::string>& extraComments);

} // namespace sph
