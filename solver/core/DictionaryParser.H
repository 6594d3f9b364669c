/*---------------------------------------------------------------------------*\
  twoPhaseSph: DictionaryParser (internal to Dictionary*.C)

  Dictionary::Entry, the node of the entry tree, and the DictionaryParser
  that builds the tree from Lexer tokens: entries and sub-dictionaries,
  #include/#includeIfPresent/#remove, $macros, the FoamFile header. In
  "structural" mode it follows no #include and expands no macro, and only
  records where every value sits in the text, so that setEntryInFile()
  (DictionaryEdit.C) can splice a new value in.

  Not part of the public interface: only the Dictionary*.C files include
  it; other code uses Dictionary.H.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"
#include "DictionaryTokenizer.H"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sph
{

struct Dictionary::Entry
{
    static constexpr std::size_t npos = std::string::npos;

    std::string key;
    std::string file;
    int line = 0;
    std::vector<detail::Token> tokens;   // value tokens (not for dictionaries)
    std::string raw;                 // value text as written (macros substituted)
    std::shared_ptr<Dictionary> dict;

    // Where the entry is in the text of `file` (structural parse only)
    std::size_t valueBegin = npos;   // value: first token; dictionary: '{'
    std::size_t valueEnd = npos;     // value: end of last token; dictionary: after '}'
    std::size_t closeBrace = npos;   // dictionary: offset of its (last) '}'
};

class DictionaryParser
{
public:
    using Entry = Dictionary::Entry;
    using Lexer = detail::Lexer;

    explicit DictionaryParser(bool structural) : structural_(structural) {}

    //- The dictionary of text; file is the name shown in messages and the
    //  base of relative #include paths
    Dictionary parseText(const std::string& text, const std::string& file);

    //- setEntryInFile() (DictionaryEdit.C)
    static void setEntry(const std::filesystem::path& file, const std::string& scopedKey,
                         const std::string& valueText);

private:
    bool structural_;
    std::vector<Dictionary*> scopes_;
    int includeDepth_ = 0;
    std::string topName_;

    //- The non-empty parts of "a/b/c" (of a scoped key or a macro name)
    static std::vector<std::string> splitScoped(const std::string& name);

    static void setTopName(Dictionary& d, const std::string& name);
    static std::string childScope(const Dictionary& d, const std::string& key);
    static void reindex(Dictionary& d);

    //- Deep copy of a dictionary (from a $macro) placed at scope
    static std::shared_ptr<Dictionary> cloneDict(const Dictionary& src, const std::string& scope);

    static void addEntry(Dictionary& d, std::shared_ptr<Entry> e);

    //- Entry named by a macro ("a", "a/b", "/a/b", ":a.b", "../a")
    const Entry& resolveMacro(const std::string& name, const Lexer& lx, int line) const;

    void directive(Lexer& lx, Dictionary& d, const Lexer::Tok& t);

    //- Entries up to the closing '}' (openBrace given) or the end of the
    //  text; returns the offset of the '}'
    std::size_t parseEntries(Lexer& lx, Dictionary& d, const Lexer::Tok* openBrace);

    void parseValue(Lexer& lx, Entry& e);
};

} // namespace sph
