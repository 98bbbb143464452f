#include "odyn/io/ChannelSelection.h"

#include <fnmatch.h>

#include <algorithm>
#include <stdexcept>

namespace odyn {

namespace {

// The channel names sharing the longest prefix with the pattern's fixed head, for the
// message of a pattern that matches nothing.
std::string nearestNames(const std::vector<Channel>& channels, const std::string& pattern) {
  const std::string head = pattern.substr(0, pattern.find_first_of("*?["));
  std::size_t best = 0;
  for (const Channel& c : channels) {
    std::size_t k = 0;
    while (k < head.size() && k < c.name.size() && head[k] == c.name[k]) ++k;
    best = std::max(best, k);
  }
  std::string out;
  int shown = 0;
  for (const Channel& c : channels)
    if (best > 0 && c.name.compare(0, best, head, 0, best) == 0 && shown++ < 6) out += (out.empty() ? "" : ", ") + c.name;
  return out;
}

}  // namespace

std::vector<std::size_t> selectChannels(const std::vector<Channel>& channels, const std::vector<std::string>& patterns) {
  std::vector<bool> chosen(channels.size(), false);
  for (const std::string& p : patterns) {
    bool any = false;
    for (std::size_t k = 0; k < channels.size(); ++k)
      if (fnmatch(p.c_str(), channels[k].name.c_str(), 0) == 0) chosen[k] = any = true;
    if (!any) {
      const std::string near = nearestNames(channels, p);
      throw std::invalid_argument("--channels: '" + p + "' matches no channel" +
                                  (near.empty() ? std::string(" (odyn info MODEL lists them)") : " (near: " + near + ", ...)"));
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < channels.size(); ++k)
    if (k == 0 || chosen[k]) out.push_back(k);  // channel 0 is time
  return out;
}

}  // namespace odyn
