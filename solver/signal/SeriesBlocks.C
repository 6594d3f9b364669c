#include "SeriesBlocks.H"

#include "NumberFormat.H"

#include "PostProcessingFile.H"

#include "Error.H"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace sph
{
namespace
{

constexpr std::size_t minWidth = 18;   // as PostProcessingFile / SampleTable


std::size_t firstNonBlank(const std::string& s)
{
    std::size_t i = 0;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    return i;
}

//- Words of a '#' line after the '#'
std::vector<std::string> commentWords(const std::string& line)
{
    const std::size_t i = firstNonBlank(line);
    return splitWords(line.substr(i + 1));
}

void finish(SeriesBlock& b)
{
    const std::size_t nCols = b.values.size() + 1;
    b.namedColumns = false;
    if (!b.headerLines.empty() && b.nRows() > 0)
    {
        auto w = commentWords(b.headerLines.back());
        if (w.size() == nCols)
        {
            b.columnNames = std::move(w);
            b.namedColumns = true;
            return;
        }
    }
    b.columnNames.assign(1, "Time");
    for (std::size_t k = 1; k < nCols; ++k) b.columnNames.push_back("column " + std::to_string(k + 1));
}

void appendPadded(std::string& line, const std::string& text, std::size_t width, bool last)
{
    line += text;
    if (!last) line.append(text.size() < width ? width - text.size() : 1, ' ');
}

} // namespace


std::string SeriesBlock::title() const
{
    if (headerLines.empty()) return "";
    const auto& l = headerLines.front();
    const std::size_t i = firstNonBlank(l);
    std::string t = l.substr(std::min(l.size(), i + 1));
    t.erase(0, firstNonBlank(t));
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
    return t;
}


std::vector<SeriesBlock> readSeriesBlocks(std::istream& is, const std::string& source)
{
    std::vector<SeriesBlock> blocks;
    SeriesBlock cur;
    bool started = false;   // cur holds anything
    std::string line;
    std::size_t lineNo = 0;
    std::size_t firstRowLine = 0;

    auto push = [&] {
        if (!started) return;
        finish(cur);
        blocks.push_back(std::move(cur));
        cur = SeriesBlock{};
        started = false;
    };

    while (std::getline(is, line))
    {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::size_t i = firstNonBlank(line);
        if (i == line.size())
        {
            if (cur.nRows() > 0) cur.blankAfter = true;
            continue;
        }
        if (line[i] == '#')
        {
            if (cur.nRows() > 0) push();
            cur.headerLines.push_back(line);
            started = true;
            continue;
        }

        // a data row
        const auto w = splitWords(line);
        std::vector<double> row;
        row.reserve(w.size());
        for (std::size_t k = 0; k < w.size(); ++k)
        {
            const char* s = w[k].c_str();
            char* end = nullptr;
            errno = 0;
            const double v = std::strtod(s, &end);
            if (end == s || *end != '\0')
                throw FatalError(source + ":" + std::to_string(lineNo) + ": entry " + std::to_string(k + 1) + " '"
                                 + w[k] + "' is not a number (data rows are: time value ...; comment lines start"
                                 " with '#')");
            row.push_back(v);   // ERANGE: denormal or +-huge, kept as parsed
        }
        if (row.size() < 2)
            throw FatalError(source + ":" + std::to_string(lineNo)
                             + ": a data row needs a time and at least one value, found " + std::to_string(row.size())
                             + " entry");
        if (cur.nRows() == 0)
        {
            cur.values.assign(row.size() - 1, {});
            firstRowLine = lineNo;
        }
        else if (row.size() != cur.values.size() + 1)
            throw FatalError(source + ":" + std::to_string(lineNo) + ": " + std::to_string(row.size())
                             + " entries, expected " + std::to_string(cur.values.size() + 1) + " as on line "
                             + std::to_string(firstRowLine) + " (the block's first row)");
        cur.blankAfter = false;
        cur.time.push_back(row[0]);
        for (std::size_t k = 1; k < row.size(); ++k) cur.values[k - 1].push_back(row[k]);
        cur.lines.push_back(lineNo);
        started = true;
    }
    push();
    return blocks;
}


void writeSeriesBlock(std::ostream& os, const SeriesBlock& b, const std::vector<std::string>& extraComments)
{
    const bool hasHeader = !b.headerLines.empty();
    for (std::size_t i = 0; i + 1 < b.headerLines.size(); ++i) os << b.headerLines[i] << '\n';
    for (const auto& c : extraComments) os << "# " << c << '\n';
    if (hasHeader) os << b.headerLines.back() << '\n';
    else if (b.nRows() > 0)
    {
        std::string l = "# ";
        appendPadded(l, "Time", minWidth - 2, b.values.empty());
        for (std::size_t k = 0; k < b.values.size(); ++k)
        {
            std::string name(1, 'y');   // (not "y" + to_string: a GCC 12 -Wrestrict false positive)
            name += std::to_string(k + 1);
            appendPadded(l, name, minWidth, k + 1 == b.values.size());
        }
        os << l << '\n';
    }

    std::vector<std::size_t> widths;
    for (std::size_t k = 0; k < b.values.size(); ++k)
        widths.push_back(b.namedColumns ? std::max(minWidth, b.columnNames[k + 1].size() + 1) : minWidth);
    std::string row;
    for (std::size_t i = 0; i < b.nRows(); ++i)
    {
        row.clear();
        appendPadded(row, columnNumber(b.time[i]), minWidth, b.values.empty());
        for (std::size_t k = 0; k < b.values.size(); ++k)
            appendPadded(row, columnNumber(b.values[k][i]), widths[k], k + 1 == b.values.size());
        row += '\n';
        os << row;
    }
    if (b.blankAfter) os << '\n';
}

} // namespace sph
