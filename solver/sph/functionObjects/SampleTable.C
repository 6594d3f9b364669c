#include "SampleTable.H"

#include "NumberFormat.H"

#include "Error.H"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace sph
{
namespace
{

// Same layout as PostProcessingFile (so that -stdout output and the files
// read the same with readPostProcessingFile)
constexpr std::size_t minWidth = 18;

void appendPadded(std::string& line, const std::string& text, std::size_t width, bool last)
{
    line += text;
    if (!last) line.append(text.size() < width ? width - text.size() : 1, ' ');
}

std::size_t width(const std::string& column) { return std::max(minWidth, column.size() + 1); }

} // namespace


SampleTable::SampleTable(const SampleOutput& out, const std::string& functionName, const std::string& fileName,
                         std::vector<std::string> headerLines, std::vector<std::string> columnNames)
:   functionName_(functionName), fileName_(fileName), header_(std::move(headerLines)),
    columns_(std::move(columnNames))
{
    if (!out.toStdout)
        file_ = std::make_unique<PostProcessingFile>(out.caseDir, functionName, out.startTime, fileName,
                                                     header_, columns_, out.writer, out.overwrite);
}


void SampleTable::writeRow(double time, const std::vector<double>& values)
{
    ++nRows_;
    if (file_)
    {
        file_->writeRow(time, values);
        return;
    }
    if (values.size() != columns_.size())
        throw FatalError(functionName_ + "/" + fileName_ + ": row has " + std::to_string(values.size())
                         + " values, the table has " + std::to_string(columns_.size()) + " columns");
    appendPadded(text_, columnNumber(time), minWidth, values.empty());
    for (std::size_t k = 0; k < values.size(); ++k)
        appendPadded(text_, columnNumber(values[k]), width(columns_[k]), k + 1 == values.size());
    text_ += '\n';
}


void SampleTable::flush()
{
    if (file_) file_->flush();
}


void SampleTable::print(std::ostream& os) const
{
    if (file_) return;
    os << "# " << functionName_ << ' ' << fileName_ << '\n';
    for (const auto& h : header_)
    {
        std::istringstream is(h);
        std::string l;
        while (std::getline(is, l)) os << (l.empty() ? "#" : "# " + l) << '\n';
    }
    std::string line = "# ";
    appendPadded(line, "Time", minWidth - 2, columns_.empty());
    for (std::size_t k = 0; k < columns_.size(); ++k)
        appendPadded(line, columns_[k], width(columns_[k]), k + 1 == columns_.size());
    os << line << '\n' << text_ << '\n';
}

} // namespace sph
