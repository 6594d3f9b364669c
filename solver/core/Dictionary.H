/*---------------------------------------------------------------------------*\
  twoPhaseSph: Dictionary

  Reader for OpenFOAM dictionary files (system/controlDict, constant/g, ...).

  Syntax (as OpenFOAM's):
    FoamFile { version 2.0; format ascii; class dictionary; object g; }
    key value;                  // a value is a sequence of tokens:
    endTime 1.5;                //   numbers, words, "quoted strings",
    phases  (water air);        //   lists ( ... ), possibly nested,
    origin  (0 0.5);            //   vectors (x y)
    boundary                    // sub-dictionary
    {
        type    dynamic;
    }
    // line comment; C-style block comments also
    #include "commonSettings"   // entries of another file (path relative to
                                // the including file), merged at that point
    #includeIfPresent "extra"   // the same, silently skipped if missing
    #remove key                 // (or #remove (k1 k2)) removes earlier entries
    dx      0.01;
    h       $dx;                // macro: the value of entry dx, looked up in
                                // this dictionary, then its parents;
                                // $a/b scoped, $/a/b or $:a/b from the top,
                                // $../b from the parent, ${a/b} also accepted;
    inner   $boundary;          // a dictionary macro copies the dictionary;
    other   { $boundary; type x; } // $dict alone as an entry merges it.
  A later duplicate key overrides the earlier value (keeping its position in
  keys()); a duplicate sub-dictionary is merged into the earlier one
  (OpenFOAM's default "#inputMode merge").
  A value "[0 2 -1 0 0 0 0] 1e-6" (OpenFOAM dimensioned scalar) reads as the
  number 1e-6: the dimension set is accepted and not checked.
  Not supported: regular-expression keys (a "quoted key" is a plain key),
  words with parentheses such as div(phi,U), #includeEtc, #includeFunc,
  lists of dictionaries.

  Errors are FatalError, always with file and line, and the key:
    system/controlDict:12: endTime: expected a number, found 'abc'
    system/controlDict:7: unterminated '{' opened here
    constant/g: missing key 'value' in 'g'
    system/sphSchemes:9: kernal: unknown key; did you mean 'kernel'? Valid keys: ...
  The file name shown is the path given to read() (a leading "./" removed).

  A Dictionary is immutable after reading; copies are cheap (entries are
  shared). Scripts edit files with setEntryInFile(), which changes the text of
  one value and keeps every comment and all formatting elsewhere.
\*---------------------------------------------------------------------------*/
#pragma once

#include "NumberFormat.H"   // formatNumber: the values in its messages

#include "Error.H"

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace sph
{

using Vector2 = std::array<double, 2>;

//- The value types of Dictionary::get<T>
template<class T> inline constexpr bool isDictionaryValue =
    std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>
 || std::is_same_v<T, bool> || std::is_same_v<T, std::string> || std::is_same_v<T, Vector2>
 || std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>
 || std::is_same_v<T, std::vector<Vector2>>;

class Dictionary
{
public:
    struct Entry;   // defined in DictionaryParser.H

    //- An empty dictionary (no file)
    Dictionary();

    //- Read a dictionary file; FatalError "<file>: cannot open file" or
    //  "<file>:<line>: ..." on syntax errors
    static Dictionary read(const std::filesystem::path& file);

    //- Parse dictionary text; fileName is used in messages and to resolve
    //  #include paths (relative to its directory)
    static Dictionary parse(const std::string& text, const std::string& fileName);

    //- File the dictionary (or this sub-dictionary) was read from
    const std::string& file() const { return file_; }

    //- Line where this (sub-)dictionary starts (1 for a whole file)
    int line() const { return line_; }

    //- Scoped name, e.g. "sphSchemes/boundary" (the top-level name is the
    //  FoamFile object, else the file name)
    std::string path() const;

    //- Scope inside the file, e.g. "boundary" ("" for the top level)
    const std::string& scope() const { return scope_; }

    bool found(const std::string& key) const;
    bool isDict(const std::string& key) const;

    //- FatalError if missing or not a dictionary
    const Dictionary& subDict(const std::string& key) const;

    //- The sub-dictionary or nullptr if there is no such entry (FatalError
    //  if the entry exists but is not a dictionary)
    const Dictionary* findDict(const std::string& key) const;

    //- Keys in file order (the FoamFile header excluded)
    std::vector<std::string> keys() const;

    bool empty() const { return entries_.empty(); }

    //- Line of the entry, -1 if there is no such key
    int lineOf(const std::string& key) const;

    //- File of the entry (differs from file() for #include'd entries);
    //  file() if there is no such key
    const std::string& fileOf(const std::string& key) const;

    //- The value converted to T; FatalError if missing or of the wrong type.
    //  T: double, int, std::int64_t, bool (true/false/on/off/yes/no),
    //     std::string (word or "quoted"), Vector2 "(x y)",
    //     std::vector<double> "(1 2 3)", std::vector<std::string> "(a b)",
    //     std::vector<Vector2> "((0 0) (1 2))".
    //  Lists may carry an OpenFOAM size prefix, "3(1 2 3)", which is checked.
    template<class T> T get(const std::string& key) const
    {
        static_assert(isDictionaryValue<T>,
            "Dictionary::get<T>: T must be double, int, std::int64_t, bool, std::string, Vector2, "
            "std::vector<double>, std::vector<std::string> or std::vector<Vector2>");
        return getValue<T>(key);
    }

    template<class T> T getOrDefault(const std::string& key, const T& deflt) const
    {
        return found(key) ? get<T>(key) : deflt;
    }
    std::string getOrDefault(const std::string& key, const char* deflt) const
    {
        return found(key) ? get<std::string>(key) : std::string(deflt);
    }

    //- Number in [lo, hi] (inclusive); FatalError naming the range otherwise
    template<class T> T getInRange(const std::string& key, T lo, T hi) const
    {
        static_assert(std::is_arithmetic_v<T>, "getInRange: numbers only");
        const T v = get<T>(key);
        checkRange(key, static_cast<double>(v), static_cast<double>(lo), static_cast<double>(hi));
        return v;
    }
    template<class T> T getOrDefaultInRange(const std::string& key, const T& deflt, T lo, T hi) const
    {
        return found(key) ? getInRange<T>(key, lo, hi) : deflt;
    }

    //- A word that must be one of valid; the error lists the valid words
    std::string getChoice(const std::string& key, const std::vector<std::string>& valid) const;
    std::string getChoiceOrDefault(const std::string& key, const std::vector<std::string>& valid,
                                   const std::string& deflt) const;

    //- The value text as written (after $macro substitution); for a
    //  sub-dictionary its entries in dictionary syntax "{ ... }"
    std::string rawValue(const std::string& key) const;

    //- FatalError at the first key not in allowed: "did you mean 'x'?" and
    //  the list of valid keys
    void checkKeys(const std::vector<std::string>& allowed) const;

    //- Throw FatalError "<file>:<line>: <scope>/<key>: <message>" (line of
    //  the entry, or of the dictionary if the key is absent or empty)
    [[noreturn]] void fatal(const std::string& key, const std::string& message) const;

    //- The whole dictionary in OpenFOAM syntax (no FoamFile header)
    std::string toString(int indent = 0) const;

private:
    friend class DictionaryParser;

    std::string file_;
    int line_ = 1;
    std::string scope_;      // path inside the file, "" at top level
    std::string topName_;    // FoamFile object or file name
    std::vector<std::shared_ptr<Entry>> entries_;
    std::unordered_map<std::string, std::size_t> index_;

    template<class T> T getValue(const std::string& key) const;   // Dictionary.C
    const Entry* find(const std::string& key) const;
    const Entry& lookup(const std::string& key) const;   // FatalError if missing
    void checkRange(const std::string& key, double v, double lo, double hi) const;
};

//- Set the value of entry scopedKey ("a/b/c") in a dictionary file, editing
//  its text in place: comments and formatting elsewhere are kept. A missing
//  key (and missing sub-dictionaries) is inserted before the closing brace of
//  its parent dictionary, or at the end of the file. The new file is checked
//  by parsing it before it replaces the old one (atomically: temp + rename).
//  valueText is the value as it is to be written ("0.5", "(0 -9.81)",
//  "{ type dynamic; }").
void setEntryInFile(const std::filesystem::path& file, const std::string& scopedKey,
                    const std::string& valueText);

} // namespace sph
