#include "core/mesh/first_occurrence_numbering.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace dk {
namespace {

using Key = std::array<double, 3>;

// The bits of the coordinates, -0 taken as +0 so that equal keys hash alike.
std::uint64_t hashKey(const Key& key) {
  std::uint64_t h = 0;
  for (double x : key) {
    x += 0.0;
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    h = (h ^ bits) * 0x9E3779B97F4A7C15ull;
  }
  return h;
}

// A hash that sends every key to one slot: the numbering must not depend on the hash.
std::uint64_t collide(const Key&) { return 7; }

TEST(FirstOccurrenceNumbering, NumbersInOrderOfFirstOccurrence) {
  FirstOccurrenceNumbering<Key, decltype(&hashKey)> numbering(16, &hashKey);
  EXPECT_EQ(numbering.number({1, 2, 3}), 0);
  EXPECT_EQ(numbering.number({4, 5, 6}), 1);
  EXPECT_EQ(numbering.number({1, 2, 3}), 0);
  EXPECT_EQ(numbering.number({-0.0, 0, 0}), 2);
  EXPECT_EQ(numbering.number({0, 0, 0}), 2);  // -0 and +0 are one position
  EXPECT_EQ(numbering.keys(), (std::vector<Key>{{1, 2, 3}, {4, 5, 6}, {-0.0, 0, 0}}));
}

TEST(FirstOccurrenceNumbering, NaNKeysAreNeverFoundAgain) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  FirstOccurrenceNumbering<Key, decltype(&hashKey)> numbering(16, &hashKey);
  EXPECT_EQ(numbering.number({nan, 0, 0}), 0);
  EXPECT_EQ(numbering.number({nan, 0, 0}), 1);
  EXPECT_EQ(numbering.keys().size(), 2u);
}

TEST(FirstOccurrenceNumbering, GrowingKeepsTheNumbersWhateverTheHash) {
  FirstOccurrenceNumbering<Key, decltype(&hashKey)> spread(16, &hashKey);
  FirstOccurrenceNumbering<Key, decltype(&collide)> clumped(16, &collide);
  spread.reserve(100);
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < 100; ++i) {
      const Key key{double(i % 37), double(i), 0.5};
      EXPECT_EQ(spread.number(key), i);
      EXPECT_EQ(clumped.number(key), i);
    }
  }
  const std::vector<Key> keys = spread.takeKeys();
  ASSERT_EQ(keys.size(), 100u);
  EXPECT_EQ(keys, clumped.keys());
}

}  // namespace
}  // namespace dk
