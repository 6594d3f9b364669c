/*---------------------------------------------------------------------------*\
  twoPhaseSph: DictionaryParser (see DictionaryParser.H)

  Builds the entry tree of a dictionary from the Lexer's tokens (following
  #include, expanding $macros), or, in "structural" mode, only records
  where every value sits in the text so that setEntryInFile() can splice
  new values in.
\*---------------------------------------------------------------------------*/
#include "DictionaryParser.H"

#include <algorithm>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace sph
{

using namespace detail;

Dictionary DictionaryParser::parseText(const std::string& text, const std::string& file)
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

std::vector<std::string> DictionaryParser::splitScoped(const std::string& name)
{
    std::vector<std::string> parts;
    std::string p;
    std::istringstream s(name);
    while (std::getline(s, p, '/')) if (!p.empty()) parts.push_back(p);
    return parts;
}

void DictionaryParser::setTopName(Dictionary& d, const std::string& name)
{
    d.topName_ = name;
    for (auto& e : d.entries_) if (e->dict) setTopName(*e->dict, name);
}

std::string DictionaryParser::childScope(const Dictionary& d, const std::string& key)
{
    return d.scope_.empty() ? key : d.scope_ + "/" + key;
}

void DictionaryParser::reindex(Dictionary& d)
{
    d.index_.clear();
    for (std::size_t i = 0; i < d.entries_.size(); ++i) d.index_[d.entries_[i]->key] = i;
}

std::shared_ptr<Dictionary> DictionaryParser::cloneDict(const Dictionary& src, const std::string& scope)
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

void DictionaryParser::addEntry(Dictionary& d, std::shared_ptr<Entry> e)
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

const DictionaryParser::Entry& DictionaryParser::resolveMacro(const std::string& name, const Lexer& lx,
                                                              int line) const
{
    std::string n = name;
    bool fromTop = false;
    if (!n.empty() && (n[0] == '/' || n[0] == ':'))
    {
        if (n[0] == ':') std::replace(n.begin(), n.end(), '.', '/');
        fromTop = true;
        n = n.substr(1);
    }
    const std::vector<std::string> parts = splitScoped(n);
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

void DictionaryParser::directive(Lexer& lx, Dictionary& d, const Lexer::Tok& t)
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
        // a scoped key, "water/B", removes B from the sub-dictionary water (a variant
        // replacing one entry of a sub-dictionary, whose other entries it merges)
        for (const std::string& key : keys)
        {
            const std::vector<std::string> parts = splitScoped(key);
            if (parts.empty()) lx.error(t.line, "#remove: empty keyword '" + key + "'");
            Dictionary* owner = &d;
            for (std::size_t k = 0; owner && k + 1 < parts.size(); ++k)
            {
                const auto it = owner->index_.find(parts[k]);
                owner = it == owner->index_.end() ? nullptr : owner->entries_[it->second]->dict.get();
            }
            if (!owner) continue;   // nothing of that name: nothing to remove (as OpenFOAM)
            auto& es = owner->entries_;
            es.erase(std::remove_if(es.begin(), es.end(), [&](const auto& e) { return e->key == parts.back(); }),
                     es.end());
            reindex(*owner);
        }
    }
    else
    {
        lx.error(t.line, "unknown directive '#" + t.text
                 + "' (supported: #include, #includeIfPresent, #remove)");
    }
}

std::size_t DictionaryParser::parseEntries(Lexer& lx, Dictionary& d, const Lexer::Tok* openBrace)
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
            // nesting is recursion here: bounded (100,000 levels overflowed the stack before 2026-12-17)
            if (scopes_.size() >= 100)
                lx.error(t.line, "sub-dictionaries nested more than 100 deep: not a case dictionary");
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

void DictionaryParser::parseValue(Lexer& lx, Entry& e)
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

} // namespace sph
