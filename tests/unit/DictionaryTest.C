/*---------------------------------------------------------------------------*\
  Unit tests of sph::Dictionary (solver/core/Dictionary.H): every syntax
  element on a good file (tests/data/dict/allSyntax), every error path (the
  message must name file, line and key), did-you-mean, #include, $macros and
  setEntryInFile (which must keep comments and formatting).
\*---------------------------------------------------------------------------*/
#include "Dictionary.H"
#include "TmpDir.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>

using namespace sph;
namespace fs = std::filesystem;

namespace
{

const fs::path dataDir = fs::path(SPH_TEST_DATA_DIR) / "dict";

//- Message of the FatalError thrown by f (a test failure if none is thrown)
template<class F> std::string fatalMessage(F&& f)
{
    try { f(); }
    catch (const FatalError& e) { return e.what(); }
    catch (const std::exception& e) { ADD_FAILURE() << "expected FatalError, got: " << e.what(); return ""; }
    ADD_FAILURE() << "expected a FatalError, nothing was thrown";
    return "";
}

void expectContains(const std::string& msg, std::initializer_list<std::string> parts)
{
    for (const auto& p : parts)
        EXPECT_NE(msg.find(p), std::string::npos) << "message: " << msg << "\n   lacks: " << p;
}

#define EXPECT_FATAL_WITH(stmt, ...)                                              \
    do {                                                                          \
        SCOPED_TRACE(#stmt);                                                      \
        expectContains(fatalMessage([&] { (void)(stmt); }), {__VA_ARGS__});       \
    } while (0)

//- 1-based line of the first line of a file that starts with prefix
int lineStarting(const fs::path& file, const std::string& prefix)
{
    std::ifstream in(file);
    std::string l;
    for (int n = 1; std::getline(in, l); ++n)
        if (l.rfind(prefix, 0) == 0) return n;
    return -1;
}

std::string slurp(const fs::path& f)
{
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void spit(const fs::path& f, const std::string& text)
{
    std::ofstream o(f, std::ios::binary);
    o << text;
}

using sphtest::TmpDir;

class DictionaryAllSyntax : public ::testing::Test
{
protected:
    static void SetUpTestSuite() { dict_ = new Dictionary(Dictionary::read(dataDir / "allSyntax")); }
    static void TearDownTestSuite() { delete dict_; }
    static const Dictionary& d() { return *dict_; }
    static Dictionary* dict_;
};
Dictionary* DictionaryAllSyntax::dict_ = nullptr;

} // namespace

// * * * * * * * * * * * * * * * Good input * * * * * * * * * * * * * * * * //

TEST_F(DictionaryAllSyntax, Numbers)
{
    EXPECT_EQ(d().get<int>("intValue"), 42);
    EXPECT_EQ(d().get<int>("negInt"), -3);
    EXPECT_EQ(d().get<std::int64_t>("bigInt"), 9000000000LL);
    EXPECT_DOUBLE_EQ(d().get<double>("intValue"), 42.0);
    EXPECT_DOUBLE_EQ(d().get<double>("floatValue"), 2.5);
    EXPECT_DOUBLE_EQ(d().get<double>("plusFloat"), 2.5);
    EXPECT_DOUBLE_EQ(d().get<double>("expValue"), 1e-5);
    EXPECT_DOUBLE_EQ(d().get<double>("expValue2"), -1500.0);
    EXPECT_DOUBLE_EQ(d().get<double>("dotFloat"), 0.5);
    EXPECT_DOUBLE_EQ(d().get<double>("dimensioned"), 1e-6);
    EXPECT_DOUBLE_EQ(d().get<double>("namedDim"), 2e-6);
}

TEST_F(DictionaryAllSyntax, WordsStringsSwitches)
{
    EXPECT_EQ(d().get<std::string>("word"), "cubicSpline");
    EXPECT_EQ(d().get<std::string>("quoted"), "hello world");
    EXPECT_EQ(d().get<std::string>("escaped"), "say \"hi\"");
    EXPECT_EQ(d().get<std::string>("key.with-chars"), "value_with.dots");
    EXPECT_EQ(d().get<int>("quoted key"), 1);
    for (const char* k : {"switchTrue", "switchOn", "switchYes"}) EXPECT_TRUE(d().get<bool>(k)) << k;
    for (const char* k : {"switchFalse", "switchOff", "switchNo"}) EXPECT_FALSE(d().get<bool>(k)) << k;
}

TEST_F(DictionaryAllSyntax, ListsAndVectors)
{
    EXPECT_EQ(d().get<Vector2>("vector"), (Vector2{0.0, -9.81}));
    EXPECT_EQ(d().get<std::vector<double>>("numbers"), (std::vector<double>{1, 2, 3.5, -400}));
    EXPECT_EQ(d().get<std::vector<double>>("counted"), (std::vector<double>{1, 2, 3}));
    EXPECT_TRUE(d().get<std::vector<double>>("emptyList").empty());
    EXPECT_EQ(d().get<std::vector<std::string>>("words"),
              (std::vector<std::string>{"water", "air", "quoted word"}));
    EXPECT_EQ(d().get<std::vector<Vector2>>("points"),
              (std::vector<Vector2>{{0, 0}, {1, 2.5}, {-1, 1e-3}}));
    EXPECT_EQ(d().get<std::vector<Vector2>>("multiLine"),
              (std::vector<Vector2>{{0, 0}, {1, 0}, {1, 1}}));
    EXPECT_EQ(d().rawValue("nested"), "((1 (2 3)) 4)");
    EXPECT_EQ(d().rawValue("mixed"), "table 1 (a b) \"s\"");
    EXPECT_EQ(d().rawValue("vector"), "(0 -9.81)");
}

TEST_F(DictionaryAllSyntax, EmptyEntry)
{
    EXPECT_TRUE(d().found("emptyEntry"));
    EXPECT_EQ(d().rawValue("emptyEntry"), "");
    EXPECT_FATAL_WITH(d().get<double>("emptyEntry"), "emptyEntry", "expected a number, found nothing");
}

TEST_F(DictionaryAllSyntax, KeysInFileOrderWithoutHeader)
{
    const auto k = d().keys();
    ASSERT_FALSE(k.empty());
    EXPECT_EQ(k.front(), "intValue");
    EXPECT_EQ(k.back(), "last");
    EXPECT_EQ(std::count(k.begin(), k.end(), "FoamFile"), 0);
    EXPECT_FALSE(d().found("FoamFile"));
    auto pos = [&](const std::string& s) { return std::find(k.begin(), k.end(), s) - k.begin(); };
    EXPECT_LT(pos("intValue"), pos("sub"));
    EXPECT_LT(pos("sub"), pos("dx"));
    // included entries are merged where the #include is
    EXPECT_LT(pos("merged"), pos("fromInclude"));
    EXPECT_LT(pos("fromInclude"), pos("fromNested"));
    EXPECT_LT(pos("fromNested"), pos("last"));
    // a duplicate key keeps its first position
    EXPECT_LT(pos("duplicate"), pos("merged"));
    EXPECT_EQ(std::count(k.begin(), k.end(), "duplicate"), 1);
}

TEST_F(DictionaryAllSyntax, FileLineAndPath)
{
    EXPECT_EQ(d().file(), (dataDir / "allSyntax").lexically_normal().generic_string());
    EXPECT_EQ(d().path(), "allSyntax");   // FoamFile object
    EXPECT_EQ(d().lineOf("intValue"), lineStarting(dataDir / "allSyntax", "intValue"));
    EXPECT_EQ(d().lineOf("noSuchKey"), -1);
    const Dictionary& sub = d().subDict("sub");
    EXPECT_EQ(sub.line(), lineStarting(dataDir / "allSyntax", "sub"));
    EXPECT_EQ(sub.path(), "allSyntax/sub");
    EXPECT_EQ(sub.subDict("coeffs").path(), "allSyntax/sub/coeffs");
    EXPECT_EQ(sub.subDict("coeffs").scope(), "sub/coeffs");
    EXPECT_DOUBLE_EQ(sub.subDict("coeffs").get<double>("alpha"), 0.1);
    const Dictionary& one = d().subDict("oneLine");
    EXPECT_EQ(one.keys(), (std::vector<std::string>{"a", "b"}));
}

TEST_F(DictionaryAllSyntax, Macros)
{
    EXPECT_DOUBLE_EQ(d().get<double>("h"), 0.01);
    EXPECT_EQ(d().rawValue("h"), "0.01");
    EXPECT_EQ(d().get<std::vector<double>>("hList"), (std::vector<double>{0.01, 0.01, 3}));
    EXPECT_EQ(d().rawValue("hList"), "(0.01 0.01 3)");
    EXPECT_DOUBLE_EQ(d().get<double>("scoped"), 0.1);
    EXPECT_DOUBLE_EQ(d().get<double>("scopedBraces"), 0.0);
    EXPECT_EQ(d().get<std::string>("fromTop"), "dynamic");

    // a dictionary macro copies the dictionary, re-scoped
    ASSERT_TRUE(d().isDict("copied"));
    const Dictionary& c = d().subDict("copied");
    EXPECT_EQ(c.path(), "allSyntax/copied");
    EXPECT_EQ(c.get<std::string>("type"), "dynamic");
    EXPECT_EQ(c.subDict("coeffs").path(), "allSyntax/copied/coeffs");

    // $dict as an entry merges it; later keys override
    const Dictionary& der = d().subDict("derived");
    EXPECT_EQ(der.get<std::string>("type"), "pressureInterpolation");
    EXPECT_DOUBLE_EQ(der.subDict("coeffs").get<double>("alpha"), 0.1);
    EXPECT_DOUBLE_EQ(der.subDict("inner").get<double>("up"), 0.01);
    EXPECT_EQ(der.subDict("inner").get<std::string>("parent"), "pressureInterpolation");
}

TEST_F(DictionaryAllSyntax, DuplicatesIncludeRemove)
{
    EXPECT_EQ(d().get<int>("duplicate"), 3);   // last one (in sub/common) wins
    const Dictionary& m = d().subDict("merged");
    EXPECT_EQ(m.keys(), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(m.get<int>("b"), 3);
    EXPECT_EQ(d().get<int>("fromInclude"), 7);
    EXPECT_EQ(d().get<Vector2>("fromNested"), (Vector2{1, 1}));
    EXPECT_EQ(d().fileOf("fromInclude"), (dataDir / "sub/common").lexically_normal().generic_string());
    EXPECT_EQ(d().fileOf("fromNested"), (dataDir / "sub/nested").lexically_normal().generic_string());
    EXPECT_EQ(d().lineOf("fromInclude"), lineStarting(dataDir / "sub/common", "fromInclude"));
    EXPECT_FALSE(d().found("toRemove"));
    EXPECT_FALSE(d().found("alsoRemove"));
    EXPECT_FALSE(d().found("object"));   // included FoamFile header is not merged
}

TEST_F(DictionaryAllSyntax, DefaultsChoicesRanges)
{
    EXPECT_EQ(d().getOrDefault<int>("absent", 5), 5);
    EXPECT_EQ(d().getOrDefault<int>("intValue", 5), 42);
    EXPECT_EQ(d().getOrDefault("absent", "text"), "text");
    EXPECT_EQ(d().getInRange<int>("intValue", 0, 42), 42);
    EXPECT_DOUBLE_EQ(d().getOrDefaultInRange<double>("absent", 0.5, 0.0, 1.0), 0.5);
    EXPECT_EQ(d().getChoice("word", {"wendlandC2", "cubicSpline"}), "cubicSpline");
    EXPECT_EQ(d().getChoiceOrDefault("absent", {"a", "b"}, "b"), "b");
    EXPECT_EQ(d().findDict("absent"), nullptr);
    EXPECT_NE(d().findDict("sub"), nullptr);
    EXPECT_TRUE(d().isDict("sub"));
    EXPECT_FALSE(d().isDict("word"));
    EXPECT_FALSE(d().isDict("absent"));
}

TEST_F(DictionaryAllSyntax, ToStringReadsBack)
{
    const Dictionary r = Dictionary::parse(d().toString(), "roundTrip");
    EXPECT_EQ(r.keys(), d().keys());
    for (const auto& k : d().keys())
    {
        if (!d().isDict(k))
        {
            EXPECT_EQ(r.rawValue(k), d().rawValue(k)) << k;
        }
    }
    EXPECT_EQ(r.subDict("derived").subDict("inner").get<double>("up"), 0.01);
}

// a variant replacing one entry of a sub-dictionary: "#remove water/B" then a
// water { ... } that is merged with the rest (rho0 stays)
TEST(Dictionary, ScopedRemove)
{
    const Dictionary d = Dictionary::parse(
        "water { rho0 1000; B 2.8e6; inner { a 1; b 2; } } other 1;\n"
        "#remove (water/B water/inner/a nothing/here water/none)\n"
        "water { c0 48; }", "phaseProperties");
    const Dictionary& w = d.subDict("water");
    EXPECT_EQ(w.keys(), (std::vector<std::string>{"rho0", "inner", "c0"}));
    EXPECT_EQ(w.subDict("inner").keys(), (std::vector<std::string>{"b"}));
    EXPECT_EQ(w.get<double>("rho0"), 1000.0);
    EXPECT_TRUE(d.found("other"));
    // without the removal both would be there (merge)
    const Dictionary m = Dictionary::parse("water { B 1; } water { c0 2; }", "phaseProperties");
    EXPECT_EQ(m.subDict("water").keys(), (std::vector<std::string>{"B", "c0"}));
}

TEST(Dictionary, FileNameAsGivenWithoutDotSlash)
{
    const fs::path rel = fs::relative(dataDir / "allSyntax", fs::current_path());
    const Dictionary d = Dictionary::read(fs::path(".") / rel);
    EXPECT_EQ(d.file(), rel.lexically_normal().generic_string());
    EXPECT_EQ(d.file().rfind("./", 0), std::string::npos);
}

TEST(Dictionary, PathFromFileNameWithoutHeader)
{
    const Dictionary d = Dictionary::parse("a { b 1; }", "system/sphSchemes");
    EXPECT_EQ(d.path(), "sphSchemes");
    EXPECT_EQ(d.subDict("a").path(), "sphSchemes/a");
    EXPECT_EQ(d.file(), "system/sphSchemes");
    EXPECT_TRUE(Dictionary().empty());
}

TEST(Dictionary, ByteOrderMarkAndCrLf)
{
    const Dictionary d = Dictionary::parse("\xEF\xBB\xBF" "a 1;\r\nb (1 2);\r\n", "f");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(d.get<Vector2>("b"), (Vector2{1, 2}));
    EXPECT_EQ(d.lineOf("b"), 2);
}

TEST(Dictionary, FormatNumber)
{
    EXPECT_EQ(formatNumber(0.0), "0");
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(1e-5), "1e-05");
    EXPECT_EQ(formatNumber(3.0), "3");
    EXPECT_EQ(std::stod(formatNumber(1.0 / 3.0)), 1.0 / 3.0);
}

// * * * * * * * * * * * * * * * Error paths * * * * * * * * * * * * * * * //

TEST(DictionaryErrors, ConversionErrorsNameFileLineKey)
{
    const Dictionary d = Dictionary::parse(
        "a 1;\n"                       // 1
        "endTime abc;\n"               // 2
        "n 2.5;\n"                     // 3
        "s maybe;\n"                   // 4
        "l (1 2);\n"                   // 5
        "v (1 2 3);\n"                 // 6
        "w (1 x);\n"                   // 7
        "e (1 2 x);\n"                 // 8
        "p ((0 0) (1));\n"             // 9
        "c 2(1 2 3);\n"                // 10
        "big 3000000000;\n"            // 11
        "m (a (b));\n"                 // 12
        "ml\n(\n 1\n 2\n oops\n);\n"   // 13-18, 'oops' on 17
        "dict { x 1; }\n"              // 19
        "two 1 2;\n",                  // 20
        "system/controlDict");
    EXPECT_FATAL_WITH(d.get<double>("endTime"), "system/controlDict:2: endTime: expected a number, found 'abc'");
    EXPECT_FATAL_WITH(d.get<int>("n"), "system/controlDict:3: n: expected an integer, found '2.5'");
    EXPECT_FATAL_WITH(d.get<bool>("s"), "system/controlDict:4: s: expected a switch", "found 'maybe'");
    EXPECT_FATAL_WITH(d.get<std::string>("l"), "system/controlDict:5: l: expected a word", "'(1 2)'");
    EXPECT_FATAL_WITH(d.get<Vector2>("v"), "system/controlDict:6: v: expected a vector (x y) of 2 components, found 3");
    EXPECT_FATAL_WITH(d.get<Vector2>("w"), "system/controlDict:7: w: component 2: expected a number, found 'x'");
    EXPECT_FATAL_WITH(d.get<std::vector<double>>("e"), "system/controlDict:8: e: element 3: expected a number, found 'x'");
    EXPECT_FATAL_WITH(d.get<std::vector<Vector2>>("p"), "system/controlDict:9: p: element 2: expected a vector (x y) of 2 components, found 1");
    EXPECT_FATAL_WITH(d.get<std::vector<double>>("c"), "system/controlDict:10: c: list size prefix 2 does not match its 3 elements");
    EXPECT_FATAL_WITH(d.get<int>("big"), "system/controlDict:11: big: integer 3000000000 out of range");
    EXPECT_FATAL_WITH(d.get<std::vector<std::string>>("m"), "system/controlDict:12: m: element 2: expected a word");
    EXPECT_FATAL_WITH(d.get<std::vector<double>>("ml"), "system/controlDict:17: ml: element 3: expected a number, found 'oops'");
    EXPECT_FATAL_WITH(d.get<double>("dict"), "system/controlDict:19: dict: expected a value, found a dictionary");
    EXPECT_FATAL_WITH(d.subDict("a"), "system/controlDict:1: a: expected a dictionary { ... }, found '1'");
    EXPECT_FATAL_WITH(d.get<double>("two"), "system/controlDict:20: two: expected a number, found '1 2'");
    EXPECT_FATAL_WITH(d.get<double>("l"), "system/controlDict:5: l: expected a number, found '(1 2)'");
    EXPECT_FATAL_WITH(d.get<std::vector<double>>("a"), "system/controlDict:1: a: expected a list of numbers");
}

TEST(DictionaryErrors, SubDictionaryErrorsNameScopedKey)
{
    const Dictionary d = Dictionary::parse("\n\nboundary\n{\n    type dynamic;\n    d x;\n}\n", "system/sphSchemes");
    const Dictionary& b = d.subDict("boundary");
    EXPECT_FATAL_WITH(b.get<double>("d"), "system/sphSchemes:6: boundary/d: expected a number, found 'x'");
    EXPECT_FATAL_WITH(b.get<double>("dd"), "system/sphSchemes:3: missing key 'dd' in 'sphSchemes/boundary'",
                      "did you mean 'd' (line 6)?");
    EXPECT_FATAL_WITH(b.fatal("type", "not allowed here"), "system/sphSchemes:5: boundary/type: not allowed here");
    EXPECT_FATAL_WITH(b.fatal("absent", "needed"), "system/sphSchemes:3: boundary/absent: needed");
    EXPECT_FATAL_WITH(b.getChoice("type", {"dynamicBoundary", "pressureInterpolation"}),
                      "system/sphSchemes:5: boundary/type: 'dynamic' is not a valid choice",
                      "did you mean 'dynamicBoundary'?", "Valid choices: dynamicBoundary, pressureInterpolation");
}

TEST(DictionaryErrors, MissingKeyTopLevel)
{
    const Dictionary g = Dictionary::parse(
        "FoamFile { version 2.0; format ascii; class dictionary; object g; }\nvalu (0 -9.81);\n", "constant/g");
    const std::string msg = fatalMessage([&] { g.get<Vector2>("value"); });
    EXPECT_EQ(msg.rfind("constant/g: missing key 'value' in 'g'", 0), 0u) << msg;
    expectContains(msg, {"did you mean 'valu' (line 2)?"});
    const std::string far = fatalMessage([&] { g.get<Vector2>("zzzzzzzz"); });
    EXPECT_EQ(far, "constant/g: missing key 'zzzzzzzz' in 'g'");
}

TEST(DictionaryErrors, RangeChecks)
{
    const Dictionary d = Dictionary::parse("\nmaxCo 5;\nn -1;\n", "system/controlDict");
    EXPECT_FATAL_WITH(d.getInRange<double>("maxCo", 0.0, 1.0), "system/controlDict:2: maxCo: value 5 out of range",
                      "[0, 1]");
    EXPECT_FATAL_WITH(d.getOrDefaultInRange<int>("n", 1, 0, 10), "system/controlDict:3: n: value -1 out of range",
                      "[0, 10]");
}

TEST(DictionaryErrors, CheckKeysDidYouMean)
{
    const Dictionary d = Dictionary::parse(
        "FoamFile { object sphSchemes; }\nkernel cubicSpline;\n\nkernal x;\n", "system/sphSchemes");
    EXPECT_FATAL_WITH(d.checkKeys({"kernel", "hByDx"}), "system/sphSchemes:4: kernal: unknown key",
                      "did you mean 'kernel'?", "Valid keys: kernel, hByDx");
    const Dictionary e = Dictionary::parse("a 1;\nzzzzzzzz 2;\n", "f");
    const std::string msg = fatalMessage([&] { e.checkKeys({"a", "hByDx"}); });
    expectContains(msg, {"f:2: zzzzzzzz: unknown key", "Valid keys: a, hByDx"});
    EXPECT_EQ(msg.find("did you mean"), std::string::npos) << msg;
    // prefix match
    const Dictionary p = Dictionary::parse("write 1;\n", "f");
    EXPECT_FATAL_WITH(p.checkKeys({"writeInterval", "a"}), "f:1: write: unknown key; did you mean 'writeInterval'?");
    // accepted keys pass, FoamFile is never flagged
    EXPECT_NO_THROW(d.checkKeys({"kernel", "kernal"}));
}

TEST(DictionaryErrors, SyntaxErrors)
{
    auto parseMsg = [](const std::string& text) { return fatalMessage([&] { Dictionary::parse(text, "system/controlDict"); }); };
    expectContains(parseMsg("a 1;\n\nb\n{\n  c 1;\n"), {"system/controlDict:4: unterminated '{' opened here"});
    expectContains(parseMsg("a 1;\nb (1\n 2;\n"), {"system/controlDict:2: b: unterminated '(' opened here"});
    expectContains(parseMsg("a 1;\nb 2"), {"system/controlDict:2: b: missing ';' at the end of the value"});
    expectContains(parseMsg("a { b 1 }\n"), {"system/controlDict:1: b: missing ';'"});
    expectContains(parseMsg("a 1;\n}\n"), {"system/controlDict:2: unexpected '}'"});
    expectContains(parseMsg("a 1;\nb (1 2));\n"), {"system/controlDict:2: b: unmatched ')'"});
    expectContains(parseMsg("a 1;\nb \"abc;\n"), {"system/controlDict:2: unterminated string"});
    expectContains(parseMsg("a 1;\n/* comment\n\n"), {"system/controlDict:2: unterminated comment"});
    expectContains(parseMsg("a 1;\n(1 2);\n"), {"system/controlDict:2: expected a keyword, found '('"});
    expectContains(parseMsg("a 1;\nb 1 { c 1; }\n"), {"system/controlDict:2: b: unexpected '{'"});
    expectContains(parseMsg("\n#includeEtc \"caseDicts/x\"\n"), {"system/controlDict:2: unknown directive '#includeEtc'"});
    expectContains(parseMsg("\nb $nope;\n"), {"system/controlDict:2: $nope: undefined macro", "'nope'"});
    expectContains(parseMsg("d { x 1; }\nb (1 $d);\n"), {"system/controlDict:2: b: $d is a dictionary"});
    expectContains(parseMsg("x 1;\nd { $x; }\n"), {"system/controlDict:2: $x: a macro in place of a keyword must name a dictionary"});
    expectContains(parseMsg("x 1;\nb $x/y;\n"), {"system/controlDict:2: $x/y: 'x' is not a dictionary"});
    expectContains(parseMsg("d { x 1; }\nb $d/y;\n"), {"system/controlDict:2: $d/y: no entry 'y'"});
    expectContains(parseMsg("\n\n#include \"missingFile\"\n"),
                   {"system/controlDict:3: #include: system/missingFile: cannot open file"});
    expectContains(parseMsg("b ${unterminated;\n"), {"system/controlDict:1: unterminated macro"});
}

TEST(DictionaryErrors, FileErrors)
{
    EXPECT_FATAL_WITH(Dictionary::read(dataDir / "noSuchFile"),
                      (dataDir / "noSuchFile").lexically_normal().generic_string() + ": cannot open file");
    EXPECT_FATAL_WITH(Dictionary::read(dataDir), "cannot open file (it is a directory)");
    EXPECT_FATAL_WITH(Dictionary::read(dataDir / "unterminated"),
                      (dataDir / "unterminated").lexically_normal().generic_string()
                      + ":" + std::to_string(lineStarting(dataDir / "unterminated", "    inner") + 1)
                      + ": unterminated '{' opened here");
    EXPECT_FATAL_WITH(Dictionary::read(dataDir / "selfInclude"), "selfInclude:2: #include nested more than 32 deep");
}

TEST(DictionaryErrors, MissingSemicolonHint)
{
    const Dictionary d = Dictionary::parse("endTime 1\ndeltaT 0.1;\n", "system/controlDict");
    EXPECT_FATAL_WITH(d.get<double>("endTime"), "system/controlDict:1: endTime: expected a number",
                      "missing ';' at the end of line 1?");
    EXPECT_FALSE(d.found("deltaT"));
}

// * * * * * * * * * * * * * * setEntryInFile * * * * * * * * * * * * * * * //

namespace
{

const std::string controlDictText =
    "/*--------------------------------*- C++ -*----------------------------------*\\\n"
    "  header comment\n"
    "\\*---------------------------------------------------------------------------*/\n"
    "FoamFile\n"
    "{\n"
    "    version     2.0;\n"
    "    object      controlDict;\n"
    "}\n"
    "\n"
    "endTime         1.5;    // end of the run\n"
    "deltaT   /* fixed */ 1e-5;\n"
    "empty;\n"
    "boundary\n"
    "{\n"
    "    type        dynamic;   // paper\n"
    "    inner { a 1; }\n"
    "}\n"
    "dup 1;\n"
    "dup 2;\n"
    "\n"
    "// ************************************************************************* //\n";

} // namespace

TEST(DictionarySetEntry, ReplacesValueKeepsEverythingElse)
{
    TmpDir tmp("sphDictTest");
    const fs::path f = tmp.path / "controlDict";
    spit(f, controlDictText);

    setEntryInFile(f, "endTime", "2.5");
    std::string expect = controlDictText;
    expect.replace(expect.find("1.5;"), 3, "2.5");
    EXPECT_EQ(slurp(f), expect);

    setEntryInFile(f, "deltaT", "(1 2)");
    expect.replace(expect.find("1e-5;"), 4, "(1 2)");
    EXPECT_EQ(slurp(f), expect);

    setEntryInFile(f, "boundary/type", "pressureInterpolation");
    expect.replace(expect.find("dynamic;"), 7, "pressureInterpolation");
    EXPECT_EQ(slurp(f), expect);

    setEntryInFile(f, "boundary/inner/a", "7");
    expect.replace(expect.find("a 1;"), 4, "a 7;");
    EXPECT_EQ(slurp(f), expect);

    setEntryInFile(f, "dup", "9");    // the effective (last) one
    expect.replace(expect.find("dup 2;"), 6, "dup 9;");
    EXPECT_EQ(slurp(f), expect);

    setEntryInFile(f, "empty", "x");
    expect.replace(expect.find("empty;"), 6, "empty x;");
    EXPECT_EQ(slurp(f), expect);

    const Dictionary d = Dictionary::read(f);
    EXPECT_DOUBLE_EQ(d.get<double>("endTime"), 2.5);
    EXPECT_EQ(d.subDict("boundary").get<std::string>("type"), "pressureInterpolation");
    EXPECT_EQ(d.get<int>("dup"), 9);
    EXPECT_FALSE(fs::exists(tmp.path / "controlDict.tmp"));
}

TEST(DictionarySetEntry, InsertsMissingKeys)
{
    TmpDir tmp("sphDictTest");
    const fs::path f = tmp.path / "controlDict";
    spit(f, controlDictText);

    setEntryInFile(f, "writeInterval", "0.1");
    std::string t = slurp(f);
    // before the closing "// ***" line, after everything else
    EXPECT_NE(t.find("dup 2;\n\nwriteInterval   0.1;\n\n// *****"), std::string::npos) << t;

    setEntryInFile(f, "boundary/d", "3");
    t = slurp(f);
    EXPECT_NE(t.find("    inner { a 1; }\n    d               3;\n}\n"), std::string::npos) << t;

    setEntryInFile(f, "boundary/inner/b", "2");
    t = slurp(f);
    EXPECT_NE(t.find("inner { a 1; b 2; }"), std::string::npos) << t;

    setEntryInFile(f, "functions/probes/type", "probes");
    const Dictionary d = Dictionary::read(f);
    EXPECT_DOUBLE_EQ(d.get<double>("writeInterval"), 0.1);
    EXPECT_EQ(d.subDict("boundary").get<int>("d"), 3);
    EXPECT_EQ(d.subDict("boundary").subDict("inner").get<int>("b"), 2);
    EXPECT_EQ(d.subDict("functions").subDict("probes").get<std::string>("type"), "probes");
    // the comments are still there
    t = slurp(f);
    EXPECT_NE(t.find("// end of the run"), std::string::npos);
    EXPECT_NE(t.find("/* fixed */"), std::string::npos);
    EXPECT_NE(t.find("header comment"), std::string::npos);
}

TEST(DictionarySetEntry, DictionaryValues)
{
    TmpDir tmp("sphDictTest");
    const fs::path f = tmp.path / "d";
    spit(f, "a 1; // c\nb { x 1; }\n");
    setEntryInFile(f, "b", "0.5");
    EXPECT_EQ(slurp(f), "a 1; // c\nb 0.5;\n");
    setEntryInFile(f, "a", "{ y 2; }");
    const Dictionary d = Dictionary::read(f);
    EXPECT_EQ(d.subDict("a").get<int>("y"), 2);
    EXPECT_DOUBLE_EQ(d.get<double>("b"), 0.5);
}

TEST(DictionarySetEntry, ErrorsLeaveFileUnchanged)
{
    TmpDir tmp("sphDictTest");
    const fs::path f = tmp.path / "controlDict";
    spit(f, controlDictText);
    EXPECT_FATAL_WITH(setEntryInFile(f, "endTime", "1; evil 2"), "endTime", "invalid value");
    EXPECT_FATAL_WITH(setEntryInFile(f, "endTime", "(1 2"), "endTime", "invalid value", "unterminated '('");
    EXPECT_FATAL_WITH(setEntryInFile(f, "endTime", "1 }"), "endTime", "invalid value");
    EXPECT_FATAL_WITH(setEntryInFile(f, "endTime", "  "), "endTime", "empty value");
    EXPECT_FATAL_WITH(setEntryInFile(f, "endTime/x", "1"), "controlDict:10: endTime: not a dictionary");
    EXPECT_FATAL_WITH(setEntryInFile(f, "endTime", "$undefined"), "would make an invalid dictionary", "undefined");
    EXPECT_EQ(slurp(f), controlDictText);
    EXPECT_FALSE(fs::exists(tmp.path / "controlDict.tmp"));

    EXPECT_FATAL_WITH(setEntryInFile(tmp.path / "missing", "a", "1"), "missing: cannot open file");
    spit(tmp.path / "broken", "a { b 1;\n");
    EXPECT_FATAL_WITH(setEntryInFile(tmp.path / "broken", "a/b", "2"), "broken:1: unterminated '{'");
}

TEST(DictionarySetEntry, IncludedEntryOverriddenInFile)
{
    TmpDir tmp("sphDictTest");
    spit(tmp.path / "common", "x 1;\n");
    spit(tmp.path / "d", "#include \"common\"\ny $x;\n");
    setEntryInFile(tmp.path / "d", "x", "5");
    EXPECT_EQ(slurp(tmp.path / "common"), "x 1;\n");
    const Dictionary d = Dictionary::read(tmp.path / "d");
    EXPECT_EQ(d.get<int>("x"), 5);
    EXPECT_EQ(d.get<int>("y"), 1);   // $x was expanded where y is, before the new x
}
