// "Did you mean": edit distance and the nearest-name choice used by the model reader and
// the CLI.
#include "odyn/core/Spelling.h"

#include <gtest/gtest.h>

namespace odyn {

TEST(Spelling, EditDistanceCountsSingleByteEdits) {
  EXPECT_EQ(editDistance("", ""), 0u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);  // the textbook pair
  EXPECT_EQ(editDistance("revolut", "revolute"), 1u);
  EXPECT_EQ(editDistance("flaw", "lawn"), 2u);
  EXPECT_EQ(editDistance("same", "same"), 0u);
}

TEST(Spelling, NearestNamePrefersTheLongerCommonPrefixOnTies) {
  const std::vector<std::string> keys = {"bodies", "joints", "forces"};
  EXPECT_EQ(nearestName("bodys", {"nodes", "bodies"}), "bodies");  // both 2 edits away: the shared prefix decides
  EXPECT_EQ(nearestName("bodys", keys), "bodies");
  EXPECT_EQ(nearestName("joint", keys), "joints");
}

TEST(Spelling, FarOrShortWordsSuggestNothing) {
  EXPECT_EQ(nearestName("magnet", {"spring_damper", "bushing", "tire"}), "");
  EXPECT_EQ(nearestName("x", {"ab", "cd"}), "");  // one letter is near every short word
  EXPECT_EQ(nearestName("angle", {"name", "type", "function"}), "");  // 3 edits in 5 letters
  EXPECT_EQ(didYouMean("rn", {"run", "check"}), "; did you mean 'run'?");
  EXPECT_EQ(didYouMean("zzzzzz", {"run", "check"}), "");
}

}  // namespace odyn
