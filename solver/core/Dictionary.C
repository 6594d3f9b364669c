/*---------------------------------------------------------------------------*\
  twoPhaseSph: Dictionary (see Dictionary.H)

  Implementation of the reader's interface: reading and parsing (the work
  is the DictionaryParser's, DictionaryParser.C, on the Lexer's tokens,
  DictionaryTokenizer.C), look-up, conversion of values to the types of
  get<T>() with their error messages, and writing a dictionary back as
  text. Editing files in place (setEntryInFile) is in DictionaryEdit.C.
\*---------------------------------------------------------------------------*/
#include "Dictionary.H"

#include "DictionaryParser.H"
#include "DidYouMean.H"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cstdlib>
#include <limits>

namespace fs = std::filesystem;

namespace sph
{

using namespace detail;

// * * * * * * * * * * * * * * * Dictionary * * * * * * * * * * * * * * * * //

Dictionary::Dictionary() = default;

Dictionary Dictionary::read(const fs::path& file)
{
    const std::string shown = displayName(file);
    const std::string text = readFileText(file, shown, "");
    return parse(text, shown);
}

Dictionary Dictionary::parse(const std::string& text, const std::string& fileName)
{
    return DictionaryParser(false).parseText(text, fileName);
}

std::string Dictionary::path() const
{
    if (scope_.empty()) return topName_;
    return topName_.empty() ? scope_ : topName_ + "/" + scope_;
}

const Dictionary::Entry* Dictionary::find(const std::string& key) const
{
    auto it = index_.find(key);
    return it == index_.end() ? nullptr : entries_[it->second].get();
}

const Dictionary::Entry& Dictionary::lookup(const std::string& key) const
{
    if (const Entry* e = find(key)) return *e;
    std::string msg = file_;
    // appended piece by piece: ":" + std::to_string() here draws a GCC 12
    // -Wrestrict false positive
    if (!scope_.empty())
    {
        msg += ':';
        msg += std::to_string(line_);
    }
    msg += ": missing key '" + key + "' in '" + path() + "'";
    const std::string near = closestWord(key, keys());
    if (!near.empty()) msg += "; did you mean '" + near + "' (line " + std::to_string(find(near)->line) + ")?";
    throw FatalError(msg);
}

bool Dictionary::found(const std::string& key) const
{
    return find(key) != nullptr;
}

bool Dictionary::isDict(const std::string& key) const
{
    const Entry* e = find(key);
    return e && e->dict;
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry& e = lookup(key);
    if (!e.dict) fatal(key, "expected a dictionary { ... }, found '" + shortText(e.raw) + "'");
    return *e.dict;
}

const Dictionary* Dictionary::findDict(const std::string& key) const
{
    const Entry* e = find(key);
    if (!e) return nullptr;
    if (!e->dict) fatal(key, "expected a dictionary { ... }, found '" + shortText(e->raw) + "'");
    return e->dict.get();
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> k;
    k.reserve(entries_.size());
    for (const auto& e : entries_) k.push_back(e->key);
    return k;
}

int Dictionary::lineOf(const std::string& key) const
{
    const Entry* e = find(key);
    return e ? e->line : -1;
}

const std::string& Dictionary::fileOf(const std::string& key) const
{
    const Entry* e = find(key);
    return e ? e->file : file_;
}

void Dictionary::fatal(const std::string& key, const std::string& message) const
{
    const Entry* e = key.empty() ? nullptr : find(key);
    std::string where = e ? e->file + ":" + std::to_string(e->line) : file_ + ":" + std::to_string(line_);
    std::string name = scope_;
    if (!key.empty()) name = scope_.empty() ? key : scope_ + "/" + key;
    throw FatalError(where + ": " + (name.empty() ? "" : name + ": ") + message);
}

void Dictionary::checkRange(const std::string& key, double v, double lo, double hi) const
{
    if (!(v >= lo && v <= hi))
        fatal(key, "value " + formatNumber(v) + " out of range: expected a value in ["
                   + formatNumber(lo) + ", " + formatNumber(hi) + "]");
}

// * * * * * * * * * * * * * * Value conversion * * * * * * * * * * * * * * //

namespace
{

using Entry = Dictionary::Entry;

class Converter
{
public:
    Converter(const Dictionary& d, const Entry& e, const std::string& key) : d_(d), e_(e), key_(key) {}

    [[noreturn]] void fail(const std::string& msg, int line = -1, bool scalar = false) const
    {
        std::string m = msg;
        const auto& t = e_.tokens;
        if (scalar && t.size() > 1 && t.back().line > e_.line)
            m += " (missing ';' at the end of line " + std::to_string(e_.line) + "?)";
        const std::string name = d_.scope().empty() ? key_ : d_.scope() + "/" + key_;
        throw FatalError(e_.file + ":" + std::to_string(line < 0 ? e_.line : line) + ": " + name + ": " + m);
    }

    std::string found() const
    {
        if (e_.dict) return "a dictionary";
        if (e_.tokens.empty()) return "nothing";
        return inQuotes(shortText(e_.raw));
    }

    const std::vector<Token>& tokens() const
    {
        if (e_.dict) fail("expected a value, found a dictionary");
        return e_.tokens;
    }

    double number(const Token& t, const std::string& where) const
    {
        if (t.kind != Token::Kind::number)
            fail(where + "expected a number, found '" + tokenSpelling(t) + "'", t.line);
        return t.number;
    }

    std::int64_t integer(const Token& t, const std::string& where, std::int64_t lo, std::int64_t hi) const
    {
        if (t.kind != Token::Kind::number || !t.isInteger)
            fail(where + "expected an integer, found '" + tokenSpelling(t) + "'", t.line);
        errno = 0;
        const long long v = std::strtoll(t.text.c_str(), nullptr, 10);
        if (errno == ERANGE || v < lo || v > hi)
            fail(where + "integer " + t.text + " out of range [" + std::to_string(lo) + ", "
                 + std::to_string(hi) + "]", t.line);
        return v;
    }

    //- Single token value (scalar types)
    const Token& single(const std::string& what) const
    {
        const auto& t = tokens();
        if (t.size() != 1)
            fail("expected " + what + ", found " + found(), -1, true);
        return t[0];
    }

    //- Ranges [b, e) of the items of the list that makes the whole value
    std::vector<std::pair<std::size_t, std::size_t>> list(const std::string& what, std::size_t b,
                                                           std::size_t e, const std::string& where = "") const
    {
        const auto& t = tokens();
        std::vector<std::pair<std::size_t, std::size_t>> items;
        auto bad = [&]() {
            std::string s;
            for (std::size_t i = b; i < e; ++i)
            {
                if (i > b) s += ' ';
                s += tokenSpelling(t[i]);
            }
            fail(where + "expected " + what + ", found " + (b == e ? std::string("nothing") : inQuotes(shortText(s))),
                 b < e ? t[b].line : -1);
        };
        std::size_t i = b;
        long count = -1;
        if (i + 1 < e && t[i].kind == Token::Kind::number && t[i].isInteger && t[i + 1].is('('))
        {
            count = std::strtol(t[i].text.c_str(), nullptr, 10);
            ++i;
        }
        if (i >= e || !t[i].is('(')) bad();
        ++i;
        while (i < e && !t[i].is(')'))
        {
            std::size_t j = i;
            if (j + 1 < e && t[j].kind == Token::Kind::number && t[j].isInteger && t[j + 1].is('(')) ++j;
            if (t[j].is('(') || t[j].is('['))
            {
                int depth = 0;
                for (; j < e; ++j)
                {
                    if (t[j].is('(') || t[j].is('[')) ++depth;
                    if (t[j].is(')') || t[j].is(']')) { if (--depth == 0) break; }
                }
                items.emplace_back(i, j + 1);
                i = j + 1;
            }
            else
            {
                items.emplace_back(i, i + 1);
                ++i;
            }
        }
        if (i >= e) bad();
        if (i + 1 != e) bad();   // something after the list
        if (count >= 0 && static_cast<std::size_t>(count) != items.size())
            fail(where + "list size prefix " + std::to_string(count) + " does not match its "
                 + std::to_string(items.size()) + " elements", t[b].line);
        return items;
    }

    Vector2 vector2(std::size_t b, std::size_t e, const std::string& where = "") const
    {
        const auto& t = tokens();
        const auto items = list("a vector (x y)", b, e, where);
        if (items.size() != 2)
            fail(where + "expected a vector (x y) of 2 components, found " + std::to_string(items.size())
                 + " components", t[b].line);
        Vector2 v{};
        for (std::size_t k = 0; k < 2; ++k)
        {
            if (items[k].second - items[k].first != 1)
                fail(where + "expected a vector (x y) of 2 numbers", t[items[k].first].line);
            v[k] = number(t[items[k].first], where + "component " + std::to_string(k + 1) + ": ");
        }
        return v;
    }

private:
    const Dictionary& d_;
    const Entry& e_;
    const std::string& key_;
};

template<class T> struct Convert;

template<> struct Convert<double>
{
    static double get(const Converter& c)
    {
        const auto& t = c.tokens();
        // OpenFOAM dimensioned scalar: [name] [0 2 -1 0 0 0 0] value
        std::size_t i = 0;
        if (t.size() >= 3 && t[0].kind == Token::Kind::word && t[1].is('[')) i = 1;
        if (i < t.size() && t[i].is('['))
        {
            while (i < t.size() && !t[i].is(']')) ++i;
            ++i;
            if (i + 1 == t.size()) return c.number(t[i], "");
        }
        return c.number(c.single("a number"), "");
    }
};

template<> struct Convert<int>
{
    static int get(const Converter& c)
    {
        return static_cast<int>(c.integer(c.single("an integer"), "", INT_MIN, INT_MAX));
    }
};

template<> struct Convert<std::int64_t>
{
    static std::int64_t get(const Converter& c)
    {
        return c.integer(c.single("an integer"), "", std::numeric_limits<std::int64_t>::min(),
                         std::numeric_limits<std::int64_t>::max());
    }
};

template<> struct Convert<bool>
{
    static bool get(const Converter& c)
    {
        const Token& t = c.single("a switch (true/false, on/off, yes/no)");
        if (t.kind == Token::Kind::word)
        {
            if (t.text == "true" || t.text == "on" || t.text == "yes") return true;
            if (t.text == "false" || t.text == "off" || t.text == "no") return false;
        }
        c.fail("expected a switch (true/false, on/off, yes/no), found '" + tokenSpelling(t) + "'");
    }
};

template<> struct Convert<std::string>
{
    static std::string get(const Converter& c)
    {
        const Token& t = c.single("a word or \"string\"");
        if (t.kind == Token::Kind::punct) c.fail("expected a word or \"string\", found " + c.found());
        return t.text;
    }
};

template<> struct Convert<Vector2>
{
    static Vector2 get(const Converter& c) { return c.vector2(0, c.tokens().size()); }
};

template<> struct Convert<std::vector<double>>
{
    static std::vector<double> get(const Converter& c)
    {
        const auto& t = c.tokens();
        std::vector<double> v;
        std::size_t k = 0;
        for (const auto& [b, e] : c.list("a list of numbers (a b ...)", 0, t.size()))
        {
            ++k;
            const std::string where = "element " + std::to_string(k) + ": ";
            if (e - b != 1) c.fail(where + "expected a number, found a list", t[b].line);
            v.push_back(c.number(t[b], where));
        }
        return v;
    }
};

template<> struct Convert<std::vector<std::string>>
{
    static std::vector<std::string> get(const Converter& c)
    {
        const auto& t = c.tokens();
        std::vector<std::string> v;
        std::size_t k = 0;
        for (const auto& [b, e] : c.list("a list of words (a b ...)", 0, t.size()))
        {
            ++k;
            if (e - b != 1 || t[b].kind == Token::Kind::punct)
                c.fail("element " + std::to_string(k) + ": expected a word, found a list", t[b].line);
            v.push_back(t[b].text);
        }
        return v;
    }
};

template<> struct Convert<std::vector<Vector2>>
{
    static std::vector<Vector2> get(const Converter& c)
    {
        const auto& t = c.tokens();
        std::vector<Vector2> v;
        std::size_t k = 0;
        for (const auto& [b, e] : c.list("a list of vectors ((x y) ...)", 0, t.size()))
        {
            ++k;
            v.push_back(c.vector2(b, e, "element " + std::to_string(k) + ": "));
        }
        return v;
    }
};

} // namespace

template<class T> T Dictionary::getValue(const std::string& key) const
{
    const Entry& e = lookup(key);
    return Convert<T>::get(Converter(*this, e, key));
}

template double Dictionary::getValue<double>(const std::string&) const;
template int Dictionary::getValue<int>(const std::string&) const;
template std::int64_t Dictionary::getValue<std::int64_t>(const std::string&) const;
template bool Dictionary::getValue<bool>(const std::string&) const;
template std::string Dictionary::getValue<std::string>(const std::string&) const;
template Vector2 Dictionary::getValue<Vector2>(const std::string&) const;
template std::vector<double> Dictionary::getValue<std::vector<double>>(const std::string&) const;
template std::vector<std::string> Dictionary::getValue<std::vector<std::string>>(const std::string&) const;
template std::vector<Vector2> Dictionary::getValue<std::vector<Vector2>>(const std::string&) const;

std::string Dictionary::getChoice(const std::string& key, const std::vector<std::string>& valid) const
{
    const std::string v = get<std::string>(key);
    if (std::find(valid.begin(), valid.end(), v) != valid.end()) return v;
    std::string msg = "'" + v + "' is not a valid choice";
    const std::string near = closestWord(v, valid);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    fatal(key, msg + " Valid choices: " + joinWords(valid));
}

std::string Dictionary::getChoiceOrDefault(const std::string& key, const std::vector<std::string>& valid,
                                           const std::string& deflt) const
{
    return found(key) ? getChoice(key, valid) : deflt;
}

std::string Dictionary::rawValue(const std::string& key) const
{
    const Entry& e = lookup(key);
    if (e.dict) return "{\n" + e.dict->toString(4) + "}";
    return e.raw;
}

void Dictionary::checkKeys(const std::vector<std::string>& allowed) const
{
    for (const auto& e : entries_)
    {
        if (std::find(allowed.begin(), allowed.end(), e->key) != allowed.end()) continue;
        std::string msg = "unknown key";
        const std::string near = closestWord(e->key, allowed);
        if (!near.empty()) msg += "; did you mean '" + near + "'?";
        fatal(e->key, msg + (near.empty() ? "." : "") + " Valid keys: " + joinWords(allowed));
    }
}

std::string Dictionary::toString(int indent) const
{
    const std::string pad(static_cast<std::size_t>(std::max(indent, 0)), ' ');
    std::string s;
    for (const auto& e : entries_)
    {
        std::string k = e->key;
        if (std::any_of(k.begin(), k.end(), [](char c) { return isDelimiter(c); }) || k.empty()) k = quoteString(k);
        if (e->dict)
            s += pad + k + "\n" + pad + "{\n" + e->dict->toString(indent + 4) + pad + "}\n";
        else
            s += pad + k + (e->raw.empty() ? "" : std::string(std::max<std::size_t>(1, 16 - std::min<std::size_t>(16, k.size())), ' ') + e->raw) + ";\n";
    }
    return s;
}

} // namespace sph
