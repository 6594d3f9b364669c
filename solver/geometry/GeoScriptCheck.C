#include "GeoScriptCheck.H"

#include "Error.H"

#include <cctype>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

namespace sph
{

namespace
{

//- The commands of a .geo that run programs or write files
bool isUnsafeCommand(const std::string& w)
{
    static const std::set<std::string> unsafe{"SystemCall", "NonBlockingSystemCall", "OnelabRun", "CreateDir",
                                              "DeleteFile", "RenameFile", "Save", "Print"};
    return unsafe.count(w) > 0;
}

} // namespace

//- Scan a .geo script and the files it Includes (relative to the including
//  file's directory) for unsafe commands; FatalError at the first
void checkGeoScript(const std::filesystem::path& file, int depth)
{
    if (depth > 20) throw FatalError(file.string() + ": Include nested more than 20 deep");
    std::ifstream in(file);
    if (!in) throw FatalError(file.string() + ": cannot read (included geometry script)");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    int line = 1;
    std::string prev;          // the previous identifier
    int parens = 0;
    int printfParens = -1;     // the parenthesis depth at a Printf until its ')' closes
    bool printfClosed = false; // after Printf(...) of this statement: a '>' redirects it
    const auto refuse = [&](const std::string& what) {
        throw FatalError(file.string() + ":" + std::to_string(line) + ": " + what
                         + ": a geometry script must not run programs or write files when a case is read "
                           "(rerun with -allowGeoCommands if you trust this file)");
    };
    for (std::size_t i = 0; i < text.size();)
    {
        const char c = text[i];
        if (c == '\n') { ++line; ++i; continue; }
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') { while (i < text.size() && text[i] != '\n') ++i; continue; }
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '*')
        {
            for (i += 2; i + 1 < text.size() && !(text[i] == '*' && text[i + 1] == '/'); ++i)
                if (text[i] == '\n') ++line;
            i += 2;
            continue;
        }
        if (c == '"')
        {
            std::string s;
            for (++i; i < text.size() && text[i] != '"'; ++i)
            {
                if (text[i] == '\\' && i + 1 < text.size()) ++i;
                if (text[i] == '\n') ++line;
                s += text[i];
            }
            ++i;
            if (prev == "Include")
            {
                const std::filesystem::path inc = std::filesystem::path(s).is_absolute() ? std::filesystem::path(s)
                                                                                         : file.parent_path() / s;
                checkGeoScript(inc, depth + 1);
            }
            prev.clear();
            continue;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_')
        {
            std::string w;
            while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) w += text[i++];
            if (isUnsafeCommand(w)) refuse(w);
            if (w == "Printf") printfParens = parens;
            prev = w;
            continue;
        }
        if (c == '(') ++parens;
        if (c == ')' && --parens == printfParens && printfParens >= 0) { printfClosed = true; printfParens = -1; }
        if (c == '>' && printfClosed) refuse("Printf redirected to a file (> or >>)");
        if (c == ';') { printfClosed = false; printfParens = -1; }
        if (!std::isspace(static_cast<unsigned char>(c))) { if (c != '(' && c != ')') prev.clear(); }
        ++i;
    }
}

} // namespace sph
