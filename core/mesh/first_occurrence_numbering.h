// Numbering keys (vertex positions) in order of first occurrence with a hash table: open
// addressing over the key numbers, linear probing, at most half full. A lookup never depends on
// where other keys sit in the table, so the numbering does not depend on the hash.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>
#include <vector>

namespace dk {

/// A hash of a position given as three floats or doubles, by their bits: -0 and +0 hash alike
/// (they compare equal, so they are one position).
template <typename Real>
struct PositionHash {
  std::uint64_t operator()(const std::array<Real, 3>& position) const {
    using Bits = std::conditional_t<sizeof(Real) == 4, std::uint32_t, std::uint64_t>;
    std::uint64_t h = 0;
    for (const Real x : position) {
      Bits bits;
      const Real normal = x + Real(0);
      std::memcpy(&bits, &normal, sizeof bits);
      h = (h ^ bits) * 0x9E3779B97F4A7C15ull;
      h ^= h >> 29;
    }
    return h;
  }
};

/// The distinct keys seen so far, numbered 0, 1, ... in order of first occurrence. Keys are the
/// same when operator== says so (a key with a NaN coordinate is never found again); `Hash` maps
/// a key to a std::uint64_t and must give equal keys equal hashes.
template <typename Key, typename Hash>
class FirstOccurrenceNumbering {
 public:
  /// An empty numbering whose table starts with `capacity` slots, a power of two.
  FirstOccurrenceNumbering(std::size_t capacity, Hash hash)
      : slots_(capacity, -1), mask_(capacity - 1), hash_(std::move(hash)) {}

  /// Room for `count` distinct keys without reallocating the key list.
  void reserve(std::size_t count) { keys_.reserve(count); }

  /// The number of `key`: that of its first occurrence, or the next one if it is new.
  int number(const Key& key) {
    std::size_t at = hash_(key) & mask_;
    for (; slots_[at] >= 0; at = (at + 1) & mask_) {
      if (keys_[slots_[at]] == key) return slots_[at];
    }
    slots_[at] = static_cast<int>(keys_.size());
    keys_.push_back(key);
    if (2 * keys_.size() > slots_.size()) grow();
    return static_cast<int>(keys_.size()) - 1;
  }

  /// The distinct keys, in order of first occurrence (key k has number k).
  const std::vector<Key>& keys() const { return keys_; }

  /// The distinct keys, moved out; the numbering is left empty of keys.
  std::vector<Key> takeKeys() { return std::move(keys_); }

 private:
  // Doubles the table and puts every key back.
  void grow() {
    slots_.assign(2 * slots_.size(), -1);
    mask_ = slots_.size() - 1;
    for (std::size_t k = 0; k < keys_.size(); ++k) {
      std::size_t to = hash_(keys_[k]) & mask_;
      while (slots_[to] >= 0) to = (to + 1) & mask_;
      slots_[to] = static_cast<int>(k);
    }
  }

  std::vector<Key> keys_;
  std::vector<int> slots_;  // key numbers, -1 where free
  std::size_t mask_;
  Hash hash_;
};

}  // namespace dk
