#pragma once
// "Did you mean" for names a user typed: model-file keys and element types, CLI commands
// and options, channel names.
#include <cstddef>
#include <string>
#include <vector>

namespace odyn {

/// Levenshtein distance (insertions, deletions, substitutions of one byte each).
std::size_t editDistance(const std::string& a, const std::string& b);

/// The candidate nearest to word by edit distance, ties to the longer common prefix
/// ("bodys" -> "bodies"); "" when none is within maxDistance edits, or within one edit per
/// two letters of the word (so "x" suggests nothing, nor "angle" "name").
std::string nearestName(const std::string& word, const std::vector<std::string>& candidates, std::size_t maxDistance = 3);

/// "; did you mean 'NAME'?" for nearestName's answer, "" when there is none.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates, std::size_t maxDistance = 3);

}  // namespace odyn
