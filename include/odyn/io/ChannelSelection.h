#pragma once
// Choosing result channels by name patterns (`odyn run --channels`): shell globs (*, ?,
// [abc]) matched against the whole channel name; time is always kept, first.
#include <string>
#include <vector>

#include "odyn/system/Channels.h"

namespace odyn {

/// The indices of the channels that match any pattern, in channel order, time first.
/// Throws std::invalid_argument naming a pattern that matches no channel (with the nearest
/// channel names), so a typo is never an empty column set.
std::vector<std::size_t> selectChannels(const std::vector<Channel>& channels, const std::vector<std::string>& patterns);

}  // namespace odyn
