#pragma once
// "Did you mean ...?" suggestions for misspelt names, keys, verbs and options.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace intent::app {

// Optimal-string-alignment edit distance (insertions, deletions, substitutions and adjacent
// transpositions each cost 1), compared case-insensitively.
int editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word`, if one is close enough to be a plausible typo: distance at
// most max(1, |word| / 3), ties broken by the candidates' order. Never `word` itself.
std::optional<std::string> closestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" for the closest candidate, or "" when none is close.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace intent::app
