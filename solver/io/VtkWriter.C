#include "VtkWriter.H"

#include "AtomicFile.H"
#include "NumberFormat.H"

#include "Error.H"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace sph
{
namespace
{

namespace fs = std::filesystem;

//- Write a VTK data object with an XML writer W (binary appended, zlib, 64-bit
//  headers) atomically; with a time, as field data "TimeValue"
template<class W, class Data>
void writeXml(const fs::path& file, Data& data, std::optional<double> time)
{
    if (time)
    {
        vtkNew<vtkDoubleArray> tv;
        tv->SetName("TimeValue");
        tv->SetNumberOfTuples(1);
        tv->SetValue(0, *time);
        data->GetFieldData()->AddArray(tv);
    }
    const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    std::error_code dirEc;
    if (!fs::is_directory(dir, dirEc))
        throw FatalError(file.string() + ": cannot write VTK file: directory '" + dir.string() + "' does not exist");

    const fs::path tmp = temporaryName(file);
    std::error_code rmEc;
    fs::remove(tmp, rmEc);   // a leftover or a planted link: never written through
    vtkNew<W> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(data);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetHeaderTypeToUInt64();
    writer->SetCompressorTypeToZLib();
    writer->SetCompressionLevel(1);
    // VTK's own report of a failed write is a 30-line pipeline dump on stderr;
    // the FatalError below says it in one line
    struct QuietVtk
    {
        int warnings = vtkObject::GetGlobalWarningDisplay();
        QuietVtk() { vtkObject::GlobalWarningDisplayOff(); }
        ~QuietVtk() { vtkObject::SetGlobalWarningDisplay(warnings); }
    };
    int written = 0;
    {
        QuietVtk quiet;
        written = writer->Write();
    }
    if (written != 1 || writer->GetErrorCode() != 0)
    {
        const unsigned long code = writer->GetErrorCode();
        std::string why = vtkErrorCode::GetStringFromErrorCode(code);
        if (code == vtkErrorCode::OutOfDiskSpaceError) why += ": disk full?";
        std::error_code ec;
        fs::remove(tmp, ec);
        throw FatalError(file.string() + ": cannot write VTK file" + (why.empty() ? "" : " (" + why + ")"));
    }
    try
    {
        syncFile(tmp, file);
    }
    catch (...)
    {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
    renameOver(tmp, file);
}

std::string jsonString(const std::string& s)
{
    std::string out = "\"";
    for (char c : s)
    {
        if (c == '"' || c == '\\') { out += '\\'; out += c; }
        else if (static_cast<unsigned char>(c) < 0x20)
        {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned>(c));
            out += b;
        }
        else out += c;
    }
    return out + "\"";
}

//- Minimal JSON reader: enough for ParaView's .series files (objects,
//  arrays, strings, numbers, true/false/null); unknown members are skipped.
class SeriesParser
{
public:
    SeriesParser(const std::string& text, const fs::path& file) : s_(text), file_(file) {}

    std::vector<VtkSeriesEntry> parse()
    {
        std::vector<VtkSeriesEntry> entries;
        bool haveFiles = false;
        ws();
        expect('{');
        if (!consume('}'))
        {
            do
            {
                ws();
                const std::string key = string();
                ws();
                expect(':');
                ws();
                if (key == "files")
                {
                    haveFiles = true;
                    entries = files();
                }
                else skipValue();
                ws();
            } while (consume(','));
            expect('}');
        }
        ws();
        if (pos_ != s_.size()) error("unexpected text after the closing '}'");
        if (!haveFiles) error("no \"files\" list");
        return entries;
    }

private:
    const std::string& s_;
    const fs::path& file_;
    std::size_t pos_ = 0;

    [[noreturn]] void error(const std::string& what) const
    {
        const auto line = 1 + std::count(s_.begin(), s_.begin() + static_cast<std::ptrdiff_t>(std::min(pos_, s_.size())), '\n');
        throw FatalError(file_.string() + ":" + std::to_string(line) + ": cannot read ParaView series file: " + what
                         + " (delete the file to start a new series)");
    }
    void ws()
    {
        while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    }
    bool consume(char c)
    {
        ws();
        if (pos_ < s_.size() && s_[pos_] == c) { ++pos_; return true; }
        return false;
    }
    void expect(char c)
    {
        if (!consume(c)) error(std::string("expected '") + c + "'");
    }
    std::string string()
    {
        ws();
        if (pos_ >= s_.size() || s_[pos_] != '"') error("expected a string");
        ++pos_;
        std::string out;
        while (pos_ < s_.size() && s_[pos_] != '"')
        {
            char c = s_[pos_++];
            if (c == '\\')
            {
                if (pos_ >= s_.size()) break;
                const char e = s_[pos_++];
                switch (e)
                {
                    case 'n': out += '\n'; break;
                    case 't': out += '\t'; break;
                    case 'r': out += '\r'; break;
                    case 'b': out += '\b'; break;
                    case 'f': out += '\f'; break;
                    case 'u':
                    {
                        if (pos_ + 4 > s_.size()) error("bad \\u escape");
                        const unsigned cp = static_cast<unsigned>(std::stoul(s_.substr(pos_, 4), nullptr, 16));
                        pos_ += 4;
                        if (cp < 0x80) out += static_cast<char>(cp);
                        else if (cp < 0x800)
                        {
                            out += static_cast<char>(0xC0 | (cp >> 6));
                            out += static_cast<char>(0x80 | (cp & 0x3F));
                        }
                        else
                        {
                            out += static_cast<char>(0xE0 | (cp >> 12));
                            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
                            out += static_cast<char>(0x80 | (cp & 0x3F));
                        }
                        break;
                    }
                    default: out += e;
                }
            }
            else out += c;
        }
        if (pos_ >= s_.size()) error("unterminated string");
        ++pos_;
        return out;
    }
    double number()
    {
        ws();
        const std::size_t start = pos_;
        while (pos_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '-'
                                    || s_[pos_] == '+' || s_[pos_] == '.' || s_[pos_] == 'e' || s_[pos_] == 'E'))
            ++pos_;
        double v = 0.0;
        const auto r = std::from_chars(s_.data() + start, s_.data() + pos_, v);
        if (start == pos_ || r.ec != std::errc() || r.ptr != s_.data() + pos_) error("expected a number");
        return v;
    }
    void skipValue()
    {
        ws();
        if (pos_ >= s_.size()) error("unexpected end of file");
        const char c = s_[pos_];
        if (c == '"') { string(); return; }
        if (c == '{' || c == '[')
        {
            const char close = c == '{' ? '}' : ']';
            ++pos_;
            if (consume(close)) return;
            do
            {
                if (c == '{')
                {
                    string();
                    expect(':');
                }
                skipValue();
            } while (consume(','));
            expect(close);
            return;
        }
        for (const char* word : {"true", "false", "null"})
        {
            if (s_.compare(pos_, std::strlen(word), word) == 0) { pos_ += std::strlen(word); return; }
        }
        number();
    }
    std::vector<VtkSeriesEntry> files()
    {
        std::vector<VtkSeriesEntry> out;
        expect('[');
        if (consume(']')) return out;
        do
        {
            expect('{');
            VtkSeriesEntry e;
            bool haveName = false, haveTime = false;
            if (!consume('}'))
            {
                do
                {
                    const std::string key = string();
                    expect(':');
                    if (key == "name") { e.name = string(); haveName = true; }
                    else if (key == "time") { e.time = number(); haveTime = true; }
                    else skipValue();
                } while (consume(','));
                expect('}');
            }
            if (!haveName || !haveTime) error("an entry of \"files\" lacks \"name\" or \"time\"");
            out.push_back(std::move(e));
        } while (consume(','));
        expect(']');
        return out;
    }
};

void addScalar(vtkPointData* pd, const char* name, const std::vector<double>& a, const std::vector<std::size_t>& idx)
{
    vtkNew<vtkDoubleArray> arr;
    arr->SetName(name);
    arr->SetNumberOfComponents(1);
    arr->SetNumberOfTuples(static_cast<vtkIdType>(idx.size()));
    double* d = arr->GetPointer(0);
    for (std::size_t k = 0; k < idx.size(); ++k) d[k] = a[idx[k]];
    pd->AddArray(arr);
}

void addVector(vtkPointData* pd, const char* name, const std::vector<double>& ax, const std::vector<double>& ay,
               const std::vector<std::size_t>& idx)
{
    vtkNew<vtkDoubleArray> arr;
    arr->SetName(name);
    arr->SetNumberOfComponents(3);
    arr->SetNumberOfTuples(static_cast<vtkIdType>(idx.size()));
    double* d = arr->GetPointer(0);
    for (std::size_t k = 0; k < idx.size(); ++k)
    {
        d[3 * k] = ax[idx[k]];
        d[3 * k + 1] = ay[idx[k]];
        d[3 * k + 2] = 0.0;
    }
    pd->AddArray(arr);
}

template<class T>
void addInt(vtkPointData* pd, const char* name, const std::vector<T>& a, const std::vector<std::size_t>& idx)
{
    vtkNew<vtkIntArray> arr;
    arr->SetName(name);
    arr->SetNumberOfComponents(1);
    arr->SetNumberOfTuples(static_cast<vtkIdType>(idx.size()));
    int* d = arr->GetPointer(0);
    for (std::size_t k = 0; k < idx.size(); ++k) d[k] = static_cast<int>(a[idx[k]]);
    pd->AddArray(arr);
}

} // namespace


void writeVtkFile(const fs::path& file, const ParticleSet& p, const std::vector<std::size_t>& indices,
                  std::optional<double> time)
{
    const std::size_t n = indices.size();
    const std::size_t np = p.size();
    for (std::size_t i : indices)
        if (i >= np)
            throw FatalError(file.string() + ": particle index " + std::to_string(i) + " out of range (have "
                             + std::to_string(np) + " particles)");

    vtkNew<vtkDoubleArray> coords;
    coords->SetNumberOfComponents(3);
    coords->SetNumberOfTuples(static_cast<vtkIdType>(n));
    {
        double* c = coords->GetPointer(0);
        for (std::size_t k = 0; k < n; ++k)
        {
            c[3 * k] = p.x[indices[k]];
            c[3 * k + 1] = p.y[indices[k]];
            c[3 * k + 2] = 0.0;
        }
    }
    vtkNew<vtkPoints> points;
    points->SetData(coords);

    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfTuples(static_cast<vtkIdType>(n + 1));
    connectivity->SetNumberOfTuples(static_cast<vtkIdType>(n));
    for (std::size_t k = 0; k <= n; ++k) offsets->SetValue(static_cast<vtkIdType>(k), static_cast<vtkIdType>(k));
    for (std::size_t k = 0; k < n; ++k) connectivity->SetValue(static_cast<vtkIdType>(k), static_cast<vtkIdType>(k));
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);

    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    grid->SetCells(VTK_VERTEX, cells);

    vtkPointData* pd = grid->GetPointData();
    addVector(pd, "velocity", p.u, p.v, indices);
    addScalar(pd, "pressure", p.p, indices);
    addScalar(pd, "density", p.rho, indices);
    addScalar(pd, "mass", p.m, indices);
    addInt(pd, "phase", p.phase, indices);
    addInt(pd, "kind", p.kind, indices);
    {
        vtkNew<vtkTypeInt64Array> arr;
        arr->SetName("id");
        arr->SetNumberOfTuples(static_cast<vtkIdType>(n));
        for (std::size_t k = 0; k < n; ++k) arr->SetValue(static_cast<vtkIdType>(k), p.id[indices[k]]);
        pd->AddArray(arr);
    }
    const bool anySolid = std::any_of(indices.begin(), indices.end(), [&](std::size_t i) { return !p.isFluid(i); });
    if (anySolid)
    {
        addVector(pd, "normal", p.nx, p.ny, indices);
        addInt(pd, "layer", p.layer, indices);
        addInt(pd, "group", p.group, indices);
    }
    writeXml<vtkXMLUnstructuredGridWriter>(file, grid, time);
}


void writeVtkLines(const fs::path& file, const std::vector<std::array<double, 4>>& segments, std::optional<double> time)
{
    const std::size_t n = segments.size();
    vtkNew<vtkDoubleArray> coords;
    coords->SetNumberOfComponents(3);
    coords->SetNumberOfTuples(static_cast<vtkIdType>(2 * n));
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfTuples(static_cast<vtkIdType>(n + 1));
    connectivity->SetNumberOfTuples(static_cast<vtkIdType>(2 * n));
    for (std::size_t k = 0; k < n; ++k)
    {
        const auto& s = segments[k];
        const double a[3] = {s[0], s[1], 0.0}, b[3] = {s[2], s[3], 0.0};
        coords->SetTuple(static_cast<vtkIdType>(2 * k), a);
        coords->SetTuple(static_cast<vtkIdType>(2 * k + 1), b);
        offsets->SetValue(static_cast<vtkIdType>(k), static_cast<vtkIdType>(2 * k));
        connectivity->SetValue(static_cast<vtkIdType>(2 * k), static_cast<vtkIdType>(2 * k));
        connectivity->SetValue(static_cast<vtkIdType>(2 * k + 1), static_cast<vtkIdType>(2 * k + 1));
    }
    offsets->SetValue(static_cast<vtkIdType>(n), static_cast<vtkIdType>(2 * n));
    vtkNew<vtkPoints> points;
    points->SetData(coords);
    vtkNew<vtkCellArray> lines;
    lines->SetData(offsets, connectivity);
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetLines(lines);
    writeXml<vtkXMLPolyDataWriter>(file, poly, time);
}


std::vector<VtkSeriesEntry> readVtkSeries(const fs::path& seriesFile)
{
    std::error_code ec;
    if (!fs::exists(seriesFile, ec)) return {};
    std::ifstream in(seriesFile, std::ios::binary);
    if (!in) throw FatalError(seriesFile.string() + ": cannot open ParaView series file");
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    return SeriesParser(text, seriesFile).parse();
}


void writeVtkSeries(const fs::path& seriesFile, const std::vector<VtkSeriesEntry>& entries)
{
    std::string out = "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    for (std::size_t k = 0; k < entries.size(); ++k)
    {
        out += "    { \"name\" : " + jsonString(entries[k].name) + ", \"time\" : " + formatNumber(entries[k].time) + " }";
        out += k + 1 < entries.size() ? ",\n" : "\n";
    }
    out += "  ]\n}\n";

    writeFileAtomically(seriesFile, out.data(), out.size());
}


VtkSeriesWriter::VtkSeriesWriter(fs::path vtkDir, std::string baseName, Update update)
:
    vtkDir_(std::move(vtkDir)),
    baseName_(std::move(baseName)),
    seriesFile_(vtkDir_ / (baseName_ + ".vtu.series")),
    update_(update)
{
    std::error_code ec;
    fs::create_directories(vtkDir_, ec);
    if (ec) throw FatalError(vtkDir_.string() + ": cannot create VTK directory: " + ec.message());

    for (auto& e : readVtkSeries(seriesFile_))
        if (fs::exists(vtkDir_ / e.name, ec)) entries_.push_back(std::move(e));
    std::stable_sort(entries_.begin(), entries_.end(),
                     [](const VtkSeriesEntry& a, const VtkSeriesEntry& b) { return a.time < b.time; });
}


void VtkSeriesWriter::write(double time, std::int64_t step, const ParticleSet& p,
                            const std::vector<std::size_t>& indices)
{
    const std::string name = baseName_ + "_" + std::to_string(step) + ".vtu";
    writeVtkFile(vtkDir_ / name, p, indices, time);

    if (update_ == Update::restart)
    {
        std::erase_if(entries_, [&](const VtkSeriesEntry& e) { return e.time >= time || e.name == name; });
        entries_.push_back({name, time});
    }
    else
    {
        std::erase_if(entries_, [&](const VtkSeriesEntry& e) { return e.time == time || e.name == name; });
        const auto pos = std::upper_bound(entries_.begin(), entries_.end(), time,
                                          [](double t, const VtkSeriesEntry& e) { return t < e.time; });
        entries_.insert(pos, {name, time});
    }
    writeVtkSeries(seriesFile_, entries_);
}

} // namespace sph
