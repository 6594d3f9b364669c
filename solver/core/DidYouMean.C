#include "DidYouMean.H"

#include <algorithm>
#include <cctype>
#include <limits>

namespace sph
{

namespace
{

std::string lower(std::string s)
{
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

//- Levenshtein distance
std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

} // namespace

std::string closestWord(const std::string& word, const std::vector<std::string>& candidates)
{
    const std::string lw = lower(word);
    const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
    std::string best, prefix;
    std::size_t bestD = std::numeric_limits<std::size_t>::max();
    for (const auto& c : candidates)
    {
        const std::string lc = lower(c);
        const std::size_t d = editDistance(lw, lc);
        if (d <= limit && d < bestD)
        {
            best = c;
            bestD = d;
        }
        if (prefix.empty() && !lw.empty() && !lc.empty() && (lc.rfind(lw, 0) == 0 || lw.rfind(lc, 0) == 0))
            prefix = c;
    }
    return best.empty() ? prefix : best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates)
{
    const std::string c = closestWord(word, candidates);
    return c.empty() ? std::string() : "; did you mean '" + c + "'?";
}

std::string joinWords(const std::vector<std::string>& words, const std::string& sep)
{
    std::string s;
    for (std::size_t i = 0; i < words.size(); ++i) s += (i ? sep : "") + words[i];
    return s;
}

} // namespace sph
