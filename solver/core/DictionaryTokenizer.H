/*---------------------------------------------------------------------------*\
  twoPhaseSph: DictionaryTokenizer (internal to Dictionary*.C)

  The lexical layer of the dictionary reader: the Lexer, which turns text
  into tokens with line numbers and byte offsets (comments skipped, strings
  unquoted, $macros and #directives recognised), the Token a value keeps
  once parsed, and the small text helpers the reader's messages share
  (quoting, shortening, file names as shown).

  Not part of the public interface: only the Dictionary*.C files include
  it; other code uses Dictionary.H. Everything is in sph::detail so that
  these common names cannot clash with the rest of namespace sph.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace sph::detail
{

//- One token of a parsed value (what Dictionary::Entry keeps)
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

    //- text is referenced, not copied: it must outlive the Lexer
    Lexer(const std::string& text, std::string file);

    const std::string& file() const { return file_; }
    const std::string& text() const { return text_; }

    //- Throw FatalError "<file>:<line>: <msg>"
    [[noreturn]] void error(int line, const std::string& msg) const;

    Tok peek();
    Tok next();

private:
    const std::string& text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    std::optional<Tok> peeked_;

    bool commentStart(std::size_t p) const;
    void skipSpace();
    std::string run();
    Tok read();
};

//- s in double quotes, '"' and '\' escaped
std::string quoteString(const std::string& s);

//- Value text for messages: one line, at most 60 characters
std::string shortText(std::string s);

//- Characters that end a word (white space, punctuation, '"')
bool isDelimiter(char c);

//- Whole string is a number: [+-] digits [. digits] [e [+-] digits]
bool classifyNumber(const std::string& s, double& value, bool& isInteger);

//- 'text'
std::string inQuotes(const std::string& text);

//- The token as written (strings quoted again)
std::string tokenSpelling(const Token& t);

//- The value token of a lexer token (a macro becomes the word "$name")
Token toToken(const Lexer::Tok& t);

//- The whole file; FatalError "<where><shown>: cannot open file (...)"
std::string readFileText(const std::filesystem::path& file, const std::string& shown,
                         const std::string& where);

//- The file name as shown in messages (normalised, "./" removed)
std::string displayName(const std::filesystem::path& p);

} // namespace sph::detail
