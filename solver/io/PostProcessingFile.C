#include "PostProcessingFile.H"

#include "AtomicFile.H"

#include "NumberFormat.H"

#include "Error.H"
#include "TimeDirs.H"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <sstream>
#include <system_error>

namespace sph
{
namespace
{

namespace fs = std::filesystem;

constexpr std::size_t minWidth = 18;   // "%.10g" needs at most 17 characters

bool isWord(const std::string& s)
{
    return !s.empty()
        && std::none_of(s.begin(), s.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

void appendPadded(std::string& line, const char* text, std::size_t width, bool last)
{
    const std::size_t before = line.size();
    line += text;
    if (!last)
    {
        const std::size_t len = line.size() - before;
        line.append(len < width ? width - len : 1, ' ');
    }
}

void appendNumber(std::string& line, double v, std::size_t width, bool last)
{
    appendPadded(line, columnNumber(v).c_str(), width, last);
}

std::vector<std::string> splitLines(const std::string& s)
{
    std::vector<std::string> out;
    std::istringstream is(s);
    std::string l;
    while (std::getline(is, l)) out.push_back(l);
    if (out.empty()) out.emplace_back();
    return out;
}

} // namespace

//- A name that becomes one path component under postProcessing/: letters, digits and
//  _ - + . only, not starting with '.' (no '/', no "..", no absolute path: a case must
//  not write outside itself; before 2026-12-17 "../../x" and "/tmp/x" did)
bool isPathWord(const std::string& s)
{
    return !s.empty() && s.size() <= 200 && s[0] != '.'
        && std::all_of(s.begin(), s.end(), [](char c) {
               return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+' || c == '.';
           });
}

std::vector<std::string> splitWords(const std::string& s)
{
    std::vector<std::string> out;
    std::istringstream is(s);
    std::string w;
    while (is >> w) out.push_back(w);
    return out;
}


PostProcessingFile::PostProcessingFile(const fs::path& caseDir, const std::string& functionName,
                                       double startTime, const std::string& fileName,
                                       std::vector<std::string> headerLines, std::vector<std::string> columnNames,
                                       const std::string& writer, bool overwrite)
{
    if (!isPathWord(functionName))
        throw FatalError("postProcessing: invalid function name '" + functionName.substr(0, 80)
                         + "' (letters, digits, _ - + . only, not starting with '.')");
    if (!isPathWord(fileName))
        throw FatalError("postProcessing/" + functionName + ": invalid file name '" + fileName.substr(0, 80) + "'");
    const fs::path dir = caseDir / "postProcessing" / functionName / timeName(startTime);
    path_ = dir / fileName;
    for (const auto& c : columnNames)
        if (!isWord(c))
            throw FatalError(path_.string() + ": column name '" + c + "' must be a non-empty word without spaces");

    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw FatalError(dir.string() + ": cannot create directory: " + ec.message());
    const std::string mark = "# written by " + writer;
    if (!writer.empty() && !overwrite && fs::exists(path_))
    {
        std::ifstream in(path_);
        std::string first;
        std::getline(in, first);
        if (first != mark)
            throw FatalError(path_.string() + ": exists and was not written by " + writer
                             + " (the solver's run-time output of function object '" + functionName
                             + "' from t = " + timeName(startTime) + "?): not overwritten. Use -stdout for the "
                             "samples on stdout, -overwrite to replace the file, or -time to start at another "
                             "saved time (another directory)");
    }
    os_.open(path_, std::ios::out | std::ios::trunc);
    if (!os_) throw FatalError(path_.string() + ": cannot open for writing");
    if (!writer.empty()) os_ << mark << '\n';

    for (const auto& h : headerLines)
        for (const auto& l : splitLines(h)) os_ << (l.empty() ? "#" : "# " + l) << '\n';

    widths_.reserve(columnNames.size());
    for (const auto& c : columnNames) widths_.push_back(std::max(minWidth, c.size() + 1));

    std::string line = "# ";
    appendPadded(line, "Time", minWidth - 2, columnNames.empty());
    for (std::size_t k = 0; k < columnNames.size(); ++k)
        appendPadded(line, columnNames[k].c_str(), widths_[k], k + 1 == columnNames.size());
    os_ << line << '\n';
    os_.flush();
    if (!os_) throw FatalError(path_.string() + ": write failed");
}


PostProcessingFile::~PostProcessingFile()
{
    if (os_.is_open()) os_.flush();
}


void PostProcessingFile::writeRow(double time, const std::vector<double>& values)
{
    if (values.size() != widths_.size())
        throw FatalError(path_.string() + ": row has " + std::to_string(values.size()) + " values, the file has "
                         + std::to_string(widths_.size()) + " columns");
    line_.clear();
    appendNumber(line_, time, minWidth, values.empty());
    for (std::size_t k = 0; k < values.size(); ++k) appendNumber(line_, values[k], widths_[k], k + 1 == values.size());
    line_ += '\n';
    os_ << line_;
}


void PostProcessingFile::flush()
{
    os_.flush();
    if (!os_) throw FatalError(path_.string() + ": write failed (disk full?)");
}


std::size_t PostProcessingData::columnIndex(const std::string& name) const
{
    const auto it = std::find(columnNames.begin(), columnNames.end(), name);
    if (it == columnNames.end())
    {
        std::string valid;
        for (const auto& c : columnNames) valid += " " + c;
        throw FatalError("postProcessing data: no column '" + name + "'; columns are:" + valid);
    }
    return static_cast<std::size_t>(it - columnNames.begin());
}


std::vector<double> PostProcessingData::column(const std::string& name) const
{
    const std::size_t k = columnIndex(name);
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& r : rows) out.push_back(r[k]);
    return out;
}


PostProcessingData readPostProcessingFile(const fs::path& file)
{
    std::ifstream in(file);
    if (!in) throw FatalError(file.string() + ": cannot open postProcessing file");

    PostProcessingData d;
    std::vector<std::string> comments;   // '#' lines before the first row
    bool haveColumns = false;
    std::size_t nValues = 0;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string::npos) continue;
        if (line[first] == '#')
        {
            std::string text = line.substr(first + 1);
            if (!text.empty() && text[0] == ' ') text.erase(0, 1);
            if (d.rows.empty()) comments.push_back(text);
            else d.headerLines.push_back(text);
            continue;
        }
        if (d.rows.empty())
        {
            if (!comments.empty())
            {
                d.columnNames = splitWords(comments.back());
                comments.pop_back();
                haveColumns = !d.columnNames.empty();
            }
            d.headerLines.insert(d.headerLines.begin(), comments.begin(), comments.end());
            comments.clear();
        }
        std::vector<double> row;
        for (const auto& w : splitWords(line))
        {
            double v = 0.0;
            const char* b = w.data() + (w.size() > 1 && w[0] == '+' ? 1 : 0);
            const auto r = std::from_chars(b, w.data() + w.size(), v);
            if (r.ec != std::errc() || r.ptr != w.data() + w.size())
                throw FatalError(file.string() + ":" + std::to_string(lineNo) + ": '" + w + "' is not a number");
            row.push_back(v);
        }
        const std::size_t expected = haveColumns ? d.columnNames.size() : (d.rows.empty() ? row.size() : nValues);
        if (row.size() != expected)
            throw FatalError(file.string() + ":" + std::to_string(lineNo) + ": expected " + std::to_string(expected)
                             + " values, found " + std::to_string(row.size()));
        nValues = row.size();
        d.rows.push_back(std::move(row));
    }
    if (d.rows.empty() && !comments.empty())
    {
        d.columnNames = splitWords(comments.back());
        comments.pop_back();
        d.headerLines = comments;
    }
    return d;
}


void writeValidationLine(const fs::path& caseDir, const std::vector<std::pair<std::string, std::string>>& fields)
{
    const fs::path dir = caseDir / "postProcessing";
    const fs::path file = dir / "validation.dat";
    std::string keys = "#", values;
    for (const auto& [k, v] : fields)
    {
        if (!isWord(k) || !isWord(v))
            throw FatalError(file.string() + ": key '" + k + "' / value '" + v
                             + "' must be non-empty words without spaces");
        keys += " " + k;
        values += (values.empty() ? "" : " ") + v;
    }
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw FatalError(dir.string() + ": cannot create directory: " + ec.message());

    const std::string text = keys + '\n' + values + '\n';
    writeFileAtomically(file, text.data(), text.size());
}

} // namespace sph
