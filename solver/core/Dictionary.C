/*---------------------------------------------------------------------------*\
  twoPhaseSph: Dictionary (see Dictionary.H)

  Implementation: a Lexer turns text into tokens with line numbers and byte
  offsets; the DictionaryParser builds the entry tree (following #include,
  expanding $macros), or, in "structural" mode, only records where every
  value sits in the text so that setEntryInFile() can splice new values in.
\*---------------------------------------------------------------------------*/
#include "Dictionary.H"

#include "DidYouMean.H"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace sph
{

namespace detail
{

struct Token
{
    enum class Kind : std::uint8_t { word, string, number, punct };
    Kind kind = Kind::word;
    std::string text;        // word / number spelling, string contents, punctuation
    int line = 0;
    bool isInteger = false;
    double number = 0.0;

    bool is(char c) const { return kind == Kind::punct && text.size() == 1 && text[0] == c; }
};

} // namespace detail

using detail::Token;

struct Dictionary::Entry
{
    static constexpr std::size_t npos = std::string::npos;

    std::string key;
    std::string file;
    int line = 0;
    std::vector<Token> tokens;       // value tokens (not for dictionaries)
    std::string raw;                 // value text as written (macros substituted)
    std::shared_ptr<Dictionary> dict;

    // Where the entry is in the text of `file` (structural parse only)
    std::size_t valueBegin = npos;   // value: first token; dictionary: '{'
    std::size_t valueEnd = npos;     // value: end of last token; dictionary: after '}'
    std::size_t closeBrace = npos;   // dictionary: offset of its (last) '}'
};

// * * * * * * * * * * * * * * * * Helpers * * * * * * * * * * * * * * * * //

namespace
{

std::string quoteString(const std::string& s)
{
    std::string r = "\"";
    for (char c : s) { if (c == '"' || c == '\\') r += '\\'; r += c; }
    return r + "\"";
}

//- Value text for messages: one line, at most 60 characters
std::string shortText(std::string s)
{
    for (auto& c : s) if (c == '\n' || c == '\t' || c == '\r') c = ' ';
    std::string r;
    for (char c : s) if (!(c == ' ' && !r.empty() && r.back() == ' ')) r += c;
    if (r.size() > 60) r = r.substr(0, 57) + "...";
    return r;
}

bool isDelimiter(char c)
{
    return std::isspace(static_cast<unsigned char>(c)) || c == ';' || c == '{' || c == '}'
        || c == '(' || c == ')' || c == '[' || c == ']' || c == '"';
}

//- Whole string is a number: [+-] digits [. digits] [e [+-] digits]
bool classifyNumber(const std::string& s, double& value, bool& isInteger)
{
    std::size_t i = 0;
    const std::size_t n = s.size();
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) { ++i; ++digits; }
    isInteger = true;
    if (i < n && s[i] == '.')
    {
        isInteger = false;
        ++i;
        while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) { ++i; ++digits; }
    }
    if (digits == 0) return false;
    if (i < n && (s[i] == 'e' || s[i] == 'E'))
    {
        isInteger = false;
        ++i;
        if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
        std::size_t ed = 0;
        while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) { ++i; ++ed; }
        if (ed == 0) return false;
    }
    if (i != n) return false;
    value = std::strtod(s.c_str(), nullptr);
    return true;
}

//- 'text' (built by appending: avoids a GCC 12 -Wrestrict false positive)
std::string inQuotes(const std::string& text)
{
    std::string r(1, '\'');
    r += text;
    r += '\'';
    return r;
}

std::string tokenSpelling(const Token& t)
{
    return t.kind == Token::Kind::string ? quoteString(t.text) : t.text;
}

} // namespace

std::string formatNumber(double value)
{
    if (value == 0.0) return "0";
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof(buf), value);
    return std::string(buf, r.ptr);
}

// * * * * * * * * * * * * * * * * * Lexer * * * * * * * * * * * * * * * * * //

namespace
{

class Lexer
{
public:
    enum class Kind { end, word, string, number, punct, macro, directive };

    struct Tok
    {
        Kind kind = Kind::end;
        std::string text;      // word/number spelling, string contents, punct, macro/directive name
        int line = 0;
        std::size_t begin = 0, end = 0;
        bool isInteger = false;
        double number = 0.0;
        bool is(char c) const { return kind == Kind::punct && text[0] == c; }
    };

    Lexer(const std::string& text, std::string file) : text_(text), file_(std::move(file))
    {
        if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;   // UTF-8 byte order mark
    }

    const std::string& file() const { return file_; }
    const std::string& text() const { return text_; }

    [[noreturn]] void error(int line, const std::string& msg) const
    {
        throw FatalError(file_ + ":" + std::to_string(line) + ": " + msg);
    }

    Tok peek()
    {
        if (!peeked_) peeked_ = read();
        return *peeked_;
    }

    Tok next()
    {
        if (peeked_) { Tok t = std::move(*peeked_); peeked_.reset(); return t; }
        return read();
    }

private:
    const std::string& text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    std::optional<Tok> peeked_;

    bool commentStart(std::size_t p) const
    {
        return text_[p] == '/' && p + 1 < text_.size() && (text_[p + 1] == '/' || text_[p + 1] == '*');
    }

    void skipSpace()
    {
        const std::size_t n = text_.size();
        while (pos_ < n)
        {
            const char c = text_[pos_];
            if (c == '\n') { ++line_; ++pos_; }
            else if (std::isspace(static_cast<unsigned char>(c))) ++pos_;
            else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '/')
            {
                while (pos_ < n && text_[pos_] != '\n') ++pos_;
            }
            else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '*')
            {
                const int startLine = line_;
                pos_ += 2;
                for (;;)
                {
                    if (pos_ + 1 >= n) error(startLine, "unterminated comment '/*' opened here");
                    if (text_[pos_] == '*' && text_[pos_ + 1] == '/') { pos_ += 2; break; }
                    if (text_[pos_] == '\n') ++line_;
                    ++pos_;
                }
            }
            else break;
        }
    }

    std::string run()
    {
        const std::size_t b = pos_;
        while (pos_ < text_.size() && !isDelimiter(text_[pos_]) && !commentStart(pos_)) ++pos_;
        return text_.substr(b, pos_ - b);
    }

    Tok read()
    {
        skipSpace();
        Tok t;
        t.line = line_;
        t.begin = pos_;
        const std::size_t n = text_.size();
        if (pos_ >= n) { t.kind = Kind::end; t.end = pos_; return t; }

        const char c = text_[pos_];
        if (c == ';' || c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']')
        {
            t.kind = Kind::punct;
            t.text = std::string(1, c);
            ++pos_;
        }
        else if (c == '"')
        {
            t.kind = Kind::string;
            ++pos_;
            for (;;)
            {
                if (pos_ >= n) error(t.line, "unterminated string (missing '\"') opened here");
                const char d = text_[pos_];
                if (d == '"') { ++pos_; break; }
                if (d == '\\' && pos_ + 1 < n && (text_[pos_ + 1] == '"' || text_[pos_ + 1] == '\\'))
                {
                    t.text += text_[pos_ + 1];
                    pos_ += 2;
                    continue;
                }
                if (d == '\n') ++line_;
                t.text += d;
                ++pos_;
            }
        }
        else if (c == '$')
        {
            t.kind = Kind::macro;
            ++pos_;
            if (pos_ < n && text_[pos_] == '{')
            {
                const std::size_t close = text_.find('}', pos_);
                const std::size_t eol = text_.find('\n', pos_);
                if (close == std::string::npos || (eol != std::string::npos && eol < close))
                    error(t.line, "unterminated macro '${' (missing '}')");
                t.text = text_.substr(pos_ + 1, close - pos_ - 1);
                pos_ = close + 1;
            }
            else t.text = run();
            if (t.text.empty()) error(t.line, "'$' without a macro name");
        }
        else if (c == '#')
        {
            t.kind = Kind::directive;
            ++pos_;
            while (pos_ < n && std::isalnum(static_cast<unsigned char>(text_[pos_]))) t.text += text_[pos_++];
            if (t.text.empty()) error(t.line, "'#' without a directive name (expected #include, #includeIfPresent or #remove)");
        }
        else
        {
            t.text = run();
            t.kind = classifyNumber(t.text, t.number, t.isInteger) ? Kind::number : Kind::word;
        }
        t.end = pos_;
        return t;
    }
};

Token toToken(const Lexer::Tok& t)
{
    Token k;
    k.line = t.line;
    k.text = t.text;
    switch (t.kind)
    {
        case Lexer::Kind::string: k.kind = Token::Kind::string; break;
        case Lexer::Kind::number: k.kind = Token::Kind::number; k.isInteger = t.isInteger; k.number = t.number; break;
        case Lexer::Kind::punct:  k.kind = Token::Kind::punct; break;
        case Lexer::Kind::macro:  k.kind = Token::Kind::word; k.text = "$" + t.text; break;
        default:                  k.kind = Token::Kind::word; break;
    }
    return k;
}

std::string readFileText(const fs::path& file, const std::string& shown, const std::string& where)
{
    std::error_code ec;
    if (fs::is_directory(file, ec))
        throw FatalError(where + shown + ": cannot open file (it is a directory)");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw FatalError(where + shown + ": cannot open file"
                         + std::string(fs::exists(file, ec) ? " (permission denied?)" : " (no such file)"));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string displayName(const fs::path& p)
{
    std::string s = p.lexically_normal().generic_string();
    return s.empty() ? std::string(".") : s;
}

} // namespace

// * * * * * * * * * * * * * * * * Parser * * * * * * * * * * * * * * * * * //

class DictionaryParser
{
public:
    using Entry = Dictionary::Entry;

    explicit DictionaryParser(bool structural) : structural_(structural) {}

    Dictionary parseText(const std::string& text, const std::string& file)
    {
        Dictionary d;
        d.file_ = file;
        d.line_ = 1;
        Lexer lx(text, file);
        scopes_ = {&d};
        parseEntries(lx, d, nullptr);
        scopes_.clear();
        const std::string name = topName_.empty() ? fs::path(file).filename().string() : topName_;
        setTopName(d, name);
        return d;
    }

    static void setEntry(const fs::path& file, const std::string& scopedKey, const std::string& valueText);

private:
    bool structural_;
    std::vector<Dictionary*> scopes_;
    int includeDepth_ = 0;
    std::string topName_;

    static void setTopName(Dictionary& d, const std::string& name)
    {
        d.topName_ = name;
        for (auto& e : d.entries_) if (e->dict) setTopName(*e->dict, name);
    }

    static std::string childScope(const Dictionary& d, const std::string& key)
    {
        return d.scope_.empty() ? key : d.scope_ + "/" + key;
    }

    static void reindex(Dictionary& d)
    {
        d.index_.clear();
        for (std::size_t i = 0; i < d.entries_.size(); ++i) d.index_[d.entries_[i]->key] = i;
    }

    //- Deep copy of a dictionary (from a $macro) placed at scope
    static std::shared_ptr<Dictionary> cloneDict(const Dictionary& src, const std::string& scope)
    {
        auto d = std::make_shared<Dictionary>(src);
        d->scope_ = scope;
        for (auto& e : d->entries_)
        {
            auto c = std::make_shared<Entry>(*e);
            c->valueBegin = c->valueEnd = c->closeBrace = Entry::npos;
            if (e->dict) c->dict = cloneDict(*e->dict, scope + "/" + e->key);
            e = c;
        }
        return d;
    }

    static void addEntry(Dictionary& d, std::shared_ptr<Entry> e)
    {
        auto it = d.index_.find(e->key);
        if (it == d.index_.end())
        {
            d.index_[e->key] = d.entries_.size();
            d.entries_.push_back(std::move(e));
            return;
        }
        auto& old = d.entries_[it->second];
        if (old->dict && e->dict)
        {
            // merge (OpenFOAM's default #inputMode merge)
            for (auto& c : e->dict->entries_) addEntry(*old->dict, c);
            if (e->closeBrace != Entry::npos && e->file == old->file) old->closeBrace = e->closeBrace;
        }
        else
        {
            old = std::move(e);
        }
    }

    //- Entry named by a macro ("a", "a/b", "/a/b", ":a.b", "../a")
    const Entry& resolveMacro(const std::string& name, const Lexer& lx, int line) const
    {
        std::string n = name;
        bool fromTop = false;
        if (!n.empty() && (n[0] == '/' || n[0] == ':'))
        {
            if (n[0] == ':') std::replace(n.begin(), n.end(), '.', '/');
            fromTop = true;
            n = n.substr(1);
        }
        std::vector<std::string> parts;
        {
            std::string p;
            std::istringstream s(n);
            while (std::getline(s, p, '/')) if (!p.empty()) parts.push_back(p);
        }
        if (parts.empty()) lx.error(line, "$" + name + ": empty macro name");

        long scope = fromTop ? 0 : static_cast<long>(scopes_.size()) - 1;
        std::size_t k = 0;
        while (!fromTop && k < parts.size() && parts[k] == "..")
        {
            if (--scope < 0) lx.error(line, "$" + name + ": '..' goes above the top-level dictionary");
            ++k;
        }
        if (k == parts.size()) lx.error(line, "$" + name + ": macro names no entry");

        const Entry* e = nullptr;
        for (long s = scope; s >= (fromTop ? scope : 0) && !e; --s) e = scopes_[s]->find(parts[k]);
        if (!e)
            lx.error(line, "$" + name + ": undefined macro: no entry '" + parts[k]
                     + "' defined before this line in this dictionary or its parents");
        for (++k; k < parts.size(); ++k)
        {
            if (!e->dict)
                lx.error(line, "$" + name + ": '" + e->key + "' is not a dictionary");
            const Entry* c = e->dict->find(parts[k]);
            if (!c) lx.error(line, "$" + name + ": no entry '" + parts[k] + "' in '" + e->dict->path() + "'");
            e = c;
        }
        return *e;
    }

    void directive(Lexer& lx, Dictionary& d, const Lexer::Tok& t)
    {
        if (t.text == "include" || t.text == "includeIfPresent")
        {
            const Lexer::Tok f = lx.next();
            if (f.kind != Lexer::Kind::string && f.kind != Lexer::Kind::word)
                lx.error(t.line, "#" + t.text + ": expected a file name in quotes");
            if (structural_) return;
            fs::path inc(f.text);
            if (inc.is_relative()) inc = fs::path(lx.file()).parent_path() / inc;
            const std::string shown = displayName(inc);
            std::error_code ec;
            if (t.text == "includeIfPresent" && !fs::is_regular_file(inc, ec)) return;
            if (includeDepth_ >= 32)
                lx.error(t.line, "#include nested more than 32 deep (does '" + shown + "' include itself?)");
            const std::string text =
                readFileText(inc, shown, lx.file() + ":" + std::to_string(t.line) + ": #include: ");
            Lexer sub(text, shown);
            ++includeDepth_;
            parseEntries(sub, d, nullptr);
            --includeDepth_;
        }
        else if (t.text == "remove")
        {
            std::vector<std::string> keys;
            Lexer::Tok k = lx.next();
            if (k.is('('))
            {
                for (k = lx.next(); !k.is(')'); k = lx.next())
                {
                    if (k.kind != Lexer::Kind::word && k.kind != Lexer::Kind::string)
                        lx.error(k.line, "#remove: expected keywords in ( ), found '" + k.text + "'");
                    keys.push_back(k.text);
                }
            }
            else if (k.kind == Lexer::Kind::word || k.kind == Lexer::Kind::string) keys.push_back(k.text);
            else lx.error(t.line, "#remove: expected a keyword or a list of keywords");
            if (structural_) return;
            auto& es = d.entries_;
            es.erase(std::remove_if(es.begin(), es.end(), [&](const auto& e) {
                         return std::find(keys.begin(), keys.end(), e->key) != keys.end(); }), es.end());
            reindex(d);
        }
        else
        {
            lx.error(t.line, "unknown directive '#" + t.text
                     + "' (supported: #include, #includeIfPresent, #remove)");
        }
    }

    //- Entries up to the closing '}' (openBrace given) or the end of the
    //  text; returns the offset of the '}'
    std::size_t parseEntries(Lexer& lx, Dictionary& d, const Lexer::Tok* openBrace)
    {
        for (;;)
        {
            const Lexer::Tok t = lx.next();
            switch (t.kind)
            {
                case Lexer::Kind::end:
                    if (openBrace) lx.error(openBrace->line, "unterminated '{' opened here");
                    return t.begin;
                case Lexer::Kind::punct:
                    if (t.is('}'))
                    {
                        if (openBrace) return t.begin;
                        lx.error(t.line, "unexpected '}' (no matching '{')");
                    }
                    if (t.is(';')) continue;
                    lx.error(t.line, "expected a keyword, found '" + t.text + "'");
                case Lexer::Kind::directive:
                    directive(lx, d, t);
                    continue;
                case Lexer::Kind::macro:
                {
                    if (lx.peek().is(';')) lx.next();
                    if (structural_) continue;
                    const Entry& e = resolveMacro(t.text, lx, t.line);
                    if (!e.dict)
                        lx.error(t.line, "$" + t.text + ": a macro in place of a keyword must name a "
                                 "dictionary (whose entries are merged here)");
                    auto copy = cloneDict(*e.dict, d.scope_);
                    for (auto& c : copy->entries_) addEntry(d, c);
                    continue;
                }
                default:
                    break;
            }

            // keyword
            auto e = std::make_shared<Entry>();
            e->key = t.text;
            e->file = lx.file();
            e->line = t.line;
            const Lexer::Tok v = lx.peek();
            if (v.is('{'))
            {
                lx.next();
                auto child = std::make_shared<Dictionary>();
                child->file_ = lx.file();
                child->line_ = t.line;
                child->scope_ = childScope(d, t.text);
                scopes_.push_back(child.get());
                const std::size_t close = parseEntries(lx, *child, &v);
                scopes_.pop_back();
                e->dict = child;
                e->valueBegin = v.begin;
                e->valueEnd = close + 1;
                e->closeBrace = close;
            }
            else
            {
                parseValue(lx, *e);
            }

            // The FoamFile header of a file (also of an #include'd one) is not an entry
            if (t.text == "FoamFile" && e->dict && !openBrace)
            {
                if (const Entry* o = e->dict->find("object");
                    o && o->tokens.size() == 1 && includeDepth_ == 0 && &d == scopes_.front())
                    topName_ = o->tokens[0].text;
                continue;
            }
            addEntry(d, e);
        }
    }

    void parseValue(Lexer& lx, Entry& e)
    {
        const std::string& text = lx.text();
        std::vector<Lexer::Tok> opens;
        std::size_t lastEnd = Entry::npos;
        bool first = true;
        for (;;)
        {
            Lexer::Tok t = lx.next();
            if (t.kind == Lexer::Kind::end || t.is('}'))
            {
                if (!opens.empty())
                    lx.error(opens.back().line, e.key + ": unterminated '" + opens.back().text + "' opened here");
                lx.error(e.line, e.key + ": missing ';' at the end of the value");
            }
            if (t.is('{'))
                lx.error(t.line, e.key + ": unexpected '{' inside a value (missing ';' before it?)");
            if (t.is(';'))
            {
                if (!opens.empty())
                    lx.error(opens.back().line, e.key + ": unterminated '" + opens.back().text
                             + "' opened here (found ';' on line " + std::to_string(t.line) + ")");
                if (first) e.valueBegin = e.valueEnd = t.begin;
                return;
            }
            if (t.kind == Lexer::Kind::directive)
                lx.error(t.line, e.key + ": directive '#" + t.text + "' inside a value");
            if (t.is('(') || t.is('[')) opens.push_back(t);
            if (t.is(')') || t.is(']'))
            {
                const char want = t.is(')') ? '(' : '[';
                if (opens.empty() || !opens.back().is(want))
                    lx.error(t.line, e.key + ": unmatched '" + t.text + "'");
                opens.pop_back();
            }

            if (lastEnd != Entry::npos) e.raw += text.substr(lastEnd, t.begin - lastEnd);
            if (first) e.valueBegin = t.begin;

            if (t.kind == Lexer::Kind::macro && !structural_)
            {
                const Entry& m = resolveMacro(t.text, lx, t.line);
                if (m.dict)
                {
                    if (!first || !lx.peek().is(';'))
                        lx.error(t.line, e.key + ": $" + t.text + " is a dictionary and cannot be part of a value");
                    lx.next();
                    e.dict = cloneDict(*m.dict, scopes_.back()->scope_.empty()
                                                    ? e.key : scopes_.back()->scope_ + "/" + e.key);
                    e.dict->line_ = e.line;
                    return;
                }
                for (Token k : m.tokens) { k.line = t.line; e.tokens.push_back(std::move(k)); }
                e.raw += m.raw;
            }
            else
            {
                e.tokens.push_back(toToken(t));
                e.raw += text.substr(t.begin, t.end - t.begin);
            }
            lastEnd = t.end;
            e.valueEnd = t.end;
            first = false;
        }
    }
};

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
    if (!scope_.empty()) msg += ":" + std::to_string(line_);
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

// * * * * * * * * * * * * * * setEntryInFile * * * * * * * * * * * * * * * //

void DictionaryParser::setEntry(const fs::path& file, const std::string& scopedKey, const std::string& valueText)
{
    const std::string shown = displayName(file);
    const std::string text = readFileText(file, shown, "");

    std::vector<std::string> parts;
    {
        std::string p;
        std::istringstream s(scopedKey);
        while (std::getline(s, p, '/')) if (!p.empty()) parts.push_back(p);
    }
    if (parts.empty()) throw FatalError(shown + ": empty entry name");

    std::string value = valueText;
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back()))) value.pop_back();
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.front()))) value.erase(0, 1);
    if (value.empty()) throw FatalError(shown + ": " + scopedKey + ": empty value (nothing to set)");
    const bool valueIsDict = value[0] == '{';

    // The value must be one well-formed value
    {
        const std::string probe = "v " + value + (valueIsDict ? "" : ";");
        Dictionary pd;
        try { pd = DictionaryParser(true).parseText(probe, "<value>"); }
        catch (const FatalError& err)
        {
            throw FatalError(shown + ": " + scopedKey + ": invalid value '" + shortText(value) + "': " + err.what());
        }
        if (pd.keys() != std::vector<std::string>{"v"})
            throw FatalError(shown + ": " + scopedKey + ": invalid value '" + shortText(value)
                             + "': not a single value (contains ';' or '}'?)");
    }

    const Dictionary tree = DictionaryParser(true).parseText(text, shown);

    std::string out;
    const Dictionary* d = &tree;
    const Entry* parentEntry = nullptr;
    std::size_t k = 0;
    for (; k < parts.size(); ++k)
    {
        const Entry* e = d->find(parts[k]);
        if (!e || e->file != shown || e->valueBegin == Entry::npos) break;
        if (k + 1 == parts.size())
        {
            std::string repl = value;
            if (e->dict && !valueIsDict) repl += ";";
            else if (!e->dict && e->valueBegin == e->valueEnd) repl = " " + repl;
            out = text.substr(0, e->valueBegin) + repl + text.substr(e->valueEnd);
            break;
        }
        if (!e->dict)
            throw FatalError(shown + ":" + std::to_string(e->line) + ": "
                             + (d->scope_.empty() ? parts[k] : d->scope_ + "/" + parts[k])
                             + ": not a dictionary, cannot hold '" + parts[k + 1] + "'");
        parentEntry = e;
        d = e->dict.get();
    }

    if (out.empty() && k < parts.size())
    {
        // insert parts[k..] into d (before its closing brace, or at the end of the file)
        std::size_t at;
        std::string indent;
        bool oneLine = false;
        if (parentEntry)
        {
            at = parentEntry->closeBrace;
            std::size_t ls = text.rfind('\n', at);
            ls = (ls == std::string::npos) ? 0 : ls + 1;
            const std::string before = text.substr(ls, at - ls);
            if (std::all_of(before.begin(), before.end(), [](char c) { return c == ' ' || c == '\t'; }))
            {
                indent = before + "    ";
                at = ls;
            }
            else oneLine = true;
        }
        else
        {
            at = text.size();
            // before a trailing "// ***** //" line
            std::size_t end = text.find_last_not_of(" \t\r\n");
            if (end != std::string::npos)
            {
                std::size_t ls = text.rfind('\n', end);
                ls = (ls == std::string::npos) ? 0 : ls + 1;
                const std::size_t fs = text.find_first_not_of(" \t", ls);
                if (text.compare(fs, 4, "// *") == 0) at = ls;
            }
        }

        std::string ins;
        if (oneLine)
        {
            for (std::size_t i = k; i < parts.size(); ++i)
                ins += parts[i] + (i + 1 == parts.size() ? " " + value + (valueIsDict ? " " : "; ") : " { ");
            for (std::size_t i = k + 1; i < parts.size(); ++i) ins += "} ";
        }
        else
        {
            auto padKey = [](const std::string& key) {
                return key + std::string(key.size() < 16 ? 16 - key.size() : 1, ' ');
            };
            std::string ind = indent;
            for (std::size_t i = k; i < parts.size(); ++i)
            {
                if (i + 1 == parts.size()) ins += ind + padKey(parts[i]) + value + (valueIsDict ? "\n" : ";\n");
                else { ins += ind + parts[i] + "\n" + ind + "{\n"; ind += "    "; }
            }
            for (std::size_t i = k + 1; i < parts.size(); ++i)
            {
                ind.resize(ind.size() - 4);
                ins += ind + "}\n";
            }
            if (!parentEntry)
            {
                if (at == text.size() && !text.empty() && text.back() != '\n') ins = "\n" + ins;
                if (at < text.size()) ins += "\n";
            }
        }
        out = text.substr(0, at) + ins + text.substr(at);
    }

    // The edited file must still be a valid dictionary (includes, macros)
    try { (void)Dictionary::parse(out, shown); }
    catch (const FatalError& err)
    {
        throw FatalError(std::string("setting '") + scopedKey + "' would make an invalid dictionary, file not changed: "
                         + err.what());
    }

    const fs::path tmp = fs::path(file.string() + ".tmp");
    {
        std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
        if (!o) throw FatalError(shown + ": cannot write '" + displayName(tmp) + "'");
        o << out;
        o.close();
        if (!o) throw FatalError(shown + ": error writing '" + displayName(tmp) + "'");
    }
    std::error_code ec;
    fs::permissions(tmp, fs::status(file, ec).permissions(), ec);
    fs::rename(tmp, file, ec);
    if (ec)
    {
        fs::remove(tmp, ec);
        throw FatalError(shown + ": cannot replace file: " + ec.message());
    }
}

void setEntryInFile(const fs::path& file, const std::string& scopedKey, const std::string& valueText)
{
    DictionaryParser::setEntry(file, scopedKey, valueText);
}

} // namespace sph
