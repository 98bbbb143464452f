#include "odyn/core/Spelling.h"

#include <algorithm>

namespace odyn {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0]++;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

std::string nearestName(const std::string& word, const std::vector<std::string>& candidates, std::size_t maxDistance) {
  std::string best;
  std::size_t bestD = maxDistance + 1, bestPrefix = 0;
  for (const std::string& c : candidates) {
    const std::size_t d = editDistance(word, c);
    std::size_t prefix = 0;
    while (prefix < word.size() && prefix < c.size() && word[prefix] == c[prefix]) ++prefix;
    if (d < bestD || (d == bestD && prefix > bestPrefix)) {
      bestD = d;
      bestPrefix = prefix;
      best = c;
    }
  }
  // A short word is near everything short: at most one edit per two letters typed ("angle"
  // is 3 edits from "name", not a slip of it).
  if (best.empty() || bestD > maxDistance || 2 * bestD > word.size()) return "";
  return best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates, std::size_t maxDistance) {
  const std::string best = nearestName(word, candidates, maxDistance);
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

}  // namespace odyn
