/*---------------------------------------------------------------------------*\
  twoPhaseSph: DictionaryTokenizer (see DictionaryTokenizer.H)

  The Lexer and the text helpers of the dictionary reader. The lexer works
  on byte offsets into the text so that the structural parse of
  setEntryInFile() can splice a new value in exactly where the old one was.
\*---------------------------------------------------------------------------*/
#include "DictionaryTokenizer.H"

#include "Error.H"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace sph::detail
{

// * * * * * * * * * * * * * * * * Helpers * * * * * * * * * * * * * * * * //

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
    // a device or a pipe (#include "/dev/zero" read until memory ran out before 2026-12-17), or a
    // file far larger than any dictionary
    if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
        throw FatalError(where + shown + ": not a regular file (a device, pipe or socket): not read");
    constexpr std::uintmax_t maxSize = 16u << 20;
    if (fs::exists(file, ec) && fs::file_size(file, ec) > maxSize)
        throw FatalError(where + shown + ": " + std::to_string(fs::file_size(file, ec) >> 20)
                         + " MB, more than a dictionary's 16 MB: not read");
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

// * * * * * * * * * * * * * * * * * Lexer * * * * * * * * * * * * * * * * * //

Lexer::Lexer(const std::string& text, std::string file) : text_(text), file_(std::move(file))
{
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;   // UTF-8 byte order mark
}

void Lexer::error(int line, const std::string& msg) const
{
    throw FatalError(file_ + ":" + std::to_string(line) + ": " + msg);
}

Lexer::Tok Lexer::peek()
{
    if (!peeked_) peeked_ = read();
    return *peeked_;
}

Lexer::Tok Lexer::next()
{
    if (peeked_) { Tok t = std::move(*peeked_); peeked_.reset(); return t; }
    return read();
}

bool Lexer::commentStart(std::size_t p) const
{
    return text_[p] == '/' && p + 1 < text_.size() && (text_[p + 1] == '/' || text_[p + 1] == '*');
}

void Lexer::skipSpace()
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

std::string Lexer::run()
{
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !isDelimiter(text_[pos_]) && !commentStart(pos_)) ++pos_;
    return text_.substr(b, pos_ - b);
}

Lexer::Tok Lexer::read()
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

} // namespace sph::detail
