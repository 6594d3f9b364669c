/*---------------------------------------------------------------------------*\
  twoPhaseSph: DidYouMean

  The one spelling hint of every error that names an unknown word (a key, a
  choice, a model type, a gmsh physical name): the closest candidate,
  compared case-insensitively, if it is within max(1, n/3) edits of the
  word's n characters (one typo in a short word, two in a long one), or, if
  none is, a candidate that the word starts or is the start of ("write" for
  "writeInterval"). Farther candidates are not offered: a wrong guess is
  worse than none, and the message lists the valid words anyway.
\*---------------------------------------------------------------------------*/
#pragma once

#include <string>
#include <vector>

namespace sph
{

//- The closest candidate by the rule above, "" if none is close
std::string closestWord(const std::string& word, const std::vector<std::string>& candidates);

//- "; did you mean 'x'?" for closestWord, "" if none
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

//- The words joined with sep
std::string joinWords(const std::vector<std::string>& words, const std::string& sep = ", ");

} // namespace sph
