#pragma once
#include <string>
#include <vector>

namespace rehab::dsl {

// The candidate closest to `word` by edit distance (Levenshtein, case
// folded), or empty when none is close enough to be a plausible typo: at most
// a third of the word's length, and at least 1 edit allowed.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

// " did you mean 'x'?" or empty.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace rehab::dsl
