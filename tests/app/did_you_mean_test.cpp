// Edit distance and suggestions, against distances worked out by hand.
#include "app/did_you_mean.hpp"

#include <gtest/gtest.h>

namespace intent::app {
namespace {

TEST(DidYouMean, EditDistanceMatchesKnownValues) {
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);  // k->s, e->i, +g
  EXPECT_EQ(editDistance("", "abc"), 3);
  EXPECT_EQ(editDistance("abc", ""), 3);
  EXPECT_EQ(editDistance("same", "same"), 0);
  EXPECT_EQ(editDistance("teh", "the"), 1);  // one adjacent transposition
  EXPECT_EQ(editDistance("postion", "position"), 1);
  EXPECT_EQ(editDistance("Head", "head"), 0);  // case-insensitive
  EXPECT_EQ(editDistance("ab", "ba"), 1);
  EXPECT_EQ(editDistance("abc", "ca"), 3);  // OSA: no edits of a transposed pair
}

TEST(DidYouMean, EditDistanceIsSymmetric) {
  const std::vector<std::string> words = {"", "a", "table", "tabel", "glasses", "grasps", "xyz"};
  for (const auto& a : words)
    for (const auto& b : words) EXPECT_EQ(editDistance(a, b), editDistance(b, a)) << a << " " << b;
}

TEST(DidYouMean, SuggestsOnlyPlausibleTypos) {
  const std::vector<std::string> keys = {"name", "asset", "position", "rpy", "yaw"};
  EXPECT_EQ(closestMatch("postion", keys), "position");
  EXPECT_EQ(closestMatch("asest", keys), "asset");
  EXPECT_FALSE(closestMatch("colour", keys));  // too far from every key
  EXPECT_FALSE(closestMatch("name", keys));    // an exact match is not a suggestion
  EXPECT_EQ(didYouMean("yav", keys), " (did you mean 'yaw'?)");
  EXPECT_EQ(didYouMean("banana", keys), "");
}

TEST(DidYouMean, TiesGoToTheFirstCandidate) {
  EXPECT_EQ(closestMatch("cat", {"bat", "car"}), "bat");
  EXPECT_EQ(closestMatch("cat", {"car", "bat"}), "car");
}

}  // namespace
}  // namespace intent::app
