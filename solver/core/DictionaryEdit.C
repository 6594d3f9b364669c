/*---------------------------------------------------------------------------*\
  twoPhaseSph: DictionaryEdit (setEntryInFile, see Dictionary.H)

  Sets one value in a dictionary file by editing its text: a structural
  parse of the file gives the byte range of the old value (or the closing
  brace of the dictionary that is to hold a new key), the new text is
  spliced in there, and everything else (comments, layout, #include lines,
  $macros) stays as written. The result is parsed in full before it
  replaces the file, so that a bad edit never leaves a broken dictionary.
\*---------------------------------------------------------------------------*/
#include "DictionaryParser.H"

#include "AtomicFile.H"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <system_error>

namespace fs = std::filesystem;

namespace sph
{

using namespace detail;

namespace
{

using Entry = Dictionary::Entry;

//- Where the text of keys missing from the file goes
struct InsertionPoint
{
    std::size_t at = 0;
    std::string indent;      // of the new lines (multi-line layout)
    bool oneLine = false;    // the parent's '}' shares its line with other text
};

//- valueText without leading and trailing white space
std::string trimmedValue(const std::string& valueText)
{
    std::string value = valueText;
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back()))) value.pop_back();
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.front()))) value.erase(0, 1);
    return value;
}

//- FatalError unless value is one well-formed value (it is parsed as the
//  value of a dummy entry, so a ';' or '}' in it would make more than one)
void checkSingleValue(const std::string& shown, const std::string& scopedKey, const std::string& value,
                      bool valueIsDict)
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

//- Before the closing brace of parentEntry (on a line of its own, indented
//  one level deeper than the brace), or, at the top level, at the end of
//  the file but before a trailing "// ***** //" line
InsertionPoint insertionPoint(const std::string& text, const Entry* parentEntry)
{
    InsertionPoint p;
    if (parentEntry)
    {
        p.at = parentEntry->closeBrace;
        std::size_t ls = text.rfind('\n', p.at);
        ls = (ls == std::string::npos) ? 0 : ls + 1;
        const std::string before = text.substr(ls, p.at - ls);
        if (std::all_of(before.begin(), before.end(), [](char c) { return c == ' ' || c == '\t'; }))
        {
            p.indent = before + "    ";
            p.at = ls;
        }
        else p.oneLine = true;
    }
    else
    {
        p.at = text.size();
        // before a trailing "// ***** //" line
        std::size_t end = text.find_last_not_of(" \t\r\n");
        if (end != std::string::npos)
        {
            std::size_t ls = text.rfind('\n', end);
            ls = (ls == std::string::npos) ? 0 : ls + 1;
            const std::size_t fs = text.find_first_not_of(" \t", ls);
            if (text.compare(fs, 4, "// *") == 0) p.at = ls;
        }
    }
    return p;
}

//- Text of the entries parts[k..] (sub-dictionaries for all but the last
//  part, which gets value), laid out for insertion at p
std::string insertionText(const std::vector<std::string>& parts, std::size_t k, const std::string& value,
                          bool valueIsDict, const InsertionPoint& p, const std::string& text, bool topLevel)
{
    std::string ins;
    if (p.oneLine)
    {
        for (std::size_t i = k; i < parts.size(); ++i)
            ins += parts[i] + (i + 1 == parts.size() ? " " + value + (valueIsDict ? " " : "; ") : " { ");
        for (std::size_t i = k + 1; i < parts.size(); ++i) ins += "} ";
        return ins;
    }
    auto padKey = [](const std::string& key) {
        return key + std::string(key.size() < 16 ? 16 - key.size() : 1, ' ');
    };
    std::string ind = p.indent;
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
    if (topLevel)
    {
        if (p.at == text.size() && !text.empty() && text.back() != '\n') ins = "\n" + ins;
        if (p.at < text.size()) ins += "\n";
    }
    return ins;
}

//- Replace file by text: written to "<file>.tmp", given the permissions of
//  file, then renamed over it, so that readers never see half a file
void replaceFile(const fs::path& file, const std::string& shown, const std::string& out)
{
    std::error_code ec;
    const auto st = fs::status(file, ec);
    writeFileAtomically(file, out.data(), out.size(), shown,
                        ec ? std::nullopt : std::optional<fs::perms>(st.permissions()));
}

} // namespace

void DictionaryParser::setEntry(const fs::path& file, const std::string& scopedKey, const std::string& valueText)
{
    const std::string shown = displayName(file);
    const std::string text = readFileText(file, shown, "");

    const std::vector<std::string> parts = splitScoped(scopedKey);
    if (parts.empty()) throw FatalError(shown + ": empty entry name");

    const std::string value = trimmedValue(valueText);
    if (value.empty()) throw FatalError(shown + ": " + scopedKey + ": empty value (nothing to set)");
    const bool valueIsDict = value[0] == '{';
    checkSingleValue(shown, scopedKey, value, valueIsDict);

    const Dictionary tree = DictionaryParser(true).parseText(text, shown);

    // Follow parts down the tree as far as they are written in this file:
    // replace the value of the last one, or stop where one is missing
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
        const InsertionPoint p = insertionPoint(text, parentEntry);
        const std::string ins = insertionText(parts, k, value, valueIsDict, p, text, !parentEntry);
        out = text.substr(0, p.at) + ins + text.substr(p.at);
    }

    // The edited file must still be a valid dictionary (includes, macros)
    try { (void)Dictionary::parse(out, shown); }
    catch (const FatalError& err)
    {
        throw FatalError(std::string("setting '") + scopedKey + "' would make an invalid dictionary, file not changed: "
                         + err.what());
    }

    replaceFile(file, shown, out);
}

void setEntryInFile(const fs::path& file, const std::string& scopedKey, const std::string& valueText)
{
    DictionaryParser::setEntry(file, scopedKey, valueText);
}

} // namespace sph
