// Size limits of the sources under solver/ (README, "Layout"): no file over
// 600 lines and no function over 80, so that a model stays readable as one
// page and a newcomer can find its steps by name.
//
// A function here is what the project's style writes with its braces at the
// start of a line: a '{' alone in column 0 that follows a signature (not a
// namespace, class, struct, enum or an initializer), up to the next '}' in
// column 0; its length counts from the first line of the signature (after
// the previous blank line, comment or closing brace) to that '}'; a class
// template's body is not a function. Member
// functions defined inside a class are indented and not counted: they are
// the one-line kind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

constexpr int maxFileLines = 600;
constexpr int maxFunctionLines = 80;

std::vector<std::string> readLines(const fs::path& file)
{
    std::ifstream in(file);
    std::vector<std::string> lines;
    std::string l;
    while (std::getline(in, l)) lines.push_back(l);
    return lines;
}

bool startsWith(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

std::string trimmed(const std::string& s)
{
    const auto a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return "";
    const auto b = s.find_last_not_of(" \t");
    return s.substr(a, b - a + 1);
}

//- The functions over the limit in these lines, "name:line: n lines" each
std::string longFunctions(const std::vector<std::string>& lines, const std::string& name)
{
    std::ostringstream out;
    for (std::size_t i = 1; i < lines.size(); ++i)
    {
        if (lines[i] != "{") continue;
        // the signature: back to the previous blank, comment, brace or directive line
        std::size_t s = i;
        while (s > 0)
        {
            const std::string p = trimmed(lines[s - 1]);
            if (p.empty() || startsWith(p, "//") || startsWith(p, "*") || startsWith(p, "/*") || p == "}"
                || p == "{" || startsWith(p, "#") || p.back() == ';' || startsWith(p, "} //"))
                break;
            --s;
        }
        if (s == i) continue;
        const std::string head = trimmed(lines[s]);
        bool scope = trimmed(lines[i - 1]).back() == '=';   // an initializer
        for (std::size_t k = s; k < i && !scope; ++k)       // a (template) class, namespace, ...
            for (const char* w : {"namespace", "class", "struct", "enum", "union", "extern"})
                scope = scope || startsWith(trimmed(lines[k]), w);
        if (scope) continue;
        std::size_t e = i + 1;
        while (e < lines.size() && !startsWith(lines[e], "}")) ++e;
        const int n = static_cast<int>(e - s + 1);
        if (n > maxFunctionLines) out << name << ":" << s + 1 << ": " << n << " lines: " << head << "\n";
        i = e;
    }
    return out.str();
}

} // namespace

TEST(SourceLimits, NoFileOver600LinesNoFunctionOver80)
{
    std::string over;
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(SPH_SOURCE_DIR) / "solver"))
    {
        const auto ext = e.path().extension();
        if (!e.is_regular_file() || (ext != ".C" && ext != ".H")) continue;
        ++files;
        const auto lines = readLines(e.path());
        const std::string name = fs::relative(e.path(), SPH_SOURCE_DIR).generic_string();
        if (static_cast<int>(lines.size()) > maxFileLines)
            over += name + ": " + std::to_string(lines.size()) + " lines\n";
        over += longFunctions(lines, name);
    }
    EXPECT_GT(files, 100);
    EXPECT_EQ(over, "");
}

TEST(SourceLimits, TheCheckFindsALongFunction)
{
    // the control: an 81-line function is found, an 80-line one, a namespace
    // and a long initializer are not
    auto function = [](int bodyLines) {
        std::vector<std::string> l = {"", "//- doc", "double f(int a,", "         int b)", "{"};
        for (int k = 0; k < bodyLines; ++k) l.push_back("    a += b;");
        l.push_back("}");
        return l;
    };
    EXPECT_NE(longFunctions(function(77), "x.C").find("x.C:3: 81 lines: double f(int a,"), std::string::npos);
    EXPECT_EQ(longFunctions(function(76), "x.C"), "");
    std::vector<std::string> tc = {"template<class T>", "class Table", "{"};
    for (int k = 0; k < 100; ++k) tc.push_back("    T t;");
    tc.push_back("};");
    EXPECT_EQ(longFunctions(tc, "t.H"), "");
    std::vector<std::string> ns = {"namespace sph", "{"};
    for (int k = 0; k < 100; ++k) ns.push_back("void g();");
    ns.push_back("}");
    EXPECT_EQ(longFunctions(ns, "y.H"), "");
    std::vector<std::string> init = {"const int table[] =", "{"};
    for (int k = 0; k < 100; ++k) init.push_back("    1,");
    init.push_back("};");
    EXPECT_EQ(longFunctions(init, "z.C"), "");
}
