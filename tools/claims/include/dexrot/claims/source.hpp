// source.hpp - where generators get their choices from.
//
// Every generator in dexrot is a deterministic function of a Source: a stream
// of bounded nonnegative integers. Three sources share the same generators:
//  - PrngSource: seeded pseudo-random choices (dexrot verify, regeneration);
//    it records what it drew so a failure can be replayed and shrunk;
//  - ReplaySource: a fixed vector of choices (RapidCheck generates and shrinks
//    the vector; the shrinker in shrink.hpp edits it); past its end it yields 0;
//  - the FuzzedDataProvider source in fuzz/ (bytes from libFuzzer).
// Choice 0 always means "the smallest, simplest option", so shrinking choices
// towards 0 shrinks instances towards small integers.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>
#include <vector>

namespace dexrot::claims {

/// A recorded or replayed sequence of choices.
using Choices = std::vector<std::uint64_t>;

class Source {
 public:
  virtual ~Source() = default;
  /// A choice in [0, bound].
  virtual std::uint64_t draw(std::uint64_t bound) = 0;

  std::int64_t range(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(draw(static_cast<std::uint64_t>(hi - lo)));
  }
  /// An integer in [-m, m]; choice 0 -> 0, 1 -> -1, 2 -> 1, 3 -> -2, ...
  std::int64_t small_signed(std::int64_t m) {
    auto v = static_cast<std::int64_t>(draw(static_cast<std::uint64_t>(2 * m)));
    return (v % 2) ? -(v + 1) / 2 : v / 2;
  }
  bool coin() { return draw(1) == 1; }
  /// True with probability about 1/n (choice 0 -> false).
  bool one_in(std::uint64_t n) { return draw(n - 1) == n - 1; }
  std::size_t pick(std::size_t n) { return static_cast<std::size_t>(draw(n - 1)); }
};

/// The splitmix64 finaliser: a well-mixed 64-bit hash step.
inline std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// 64-bit FNV-1a of a string (stable names for streams and files).
inline std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

/// The seed of case `index` of the stream `name` (a claim label): streams are
/// independent, so adding one changes no other.
inline std::uint64_t case_seed(std::uint64_t seed, std::string_view name, std::size_t index) {
  return splitmix(splitmix(seed ^ fnv1a(name)) + index);
}

class PrngSource final : public Source {
 public:
  explicit PrngSource(std::uint64_t seed) : rng_(seed) {}
  std::uint64_t draw(std::uint64_t bound) override {
    std::uint64_t v = bound == UINT64_MAX ? rng_() : rng_() % (bound + 1);
    drawn_.push_back(v);
    return v;
  }
  const std::vector<std::uint64_t>& drawn() const { return drawn_; }

 private:
  std::mt19937_64 rng_;
  std::vector<std::uint64_t> drawn_;
};

class ReplaySource final : public Source {
 public:
  explicit ReplaySource(std::vector<std::uint64_t> choices) : choices_(std::move(choices)) {}
  std::uint64_t draw(std::uint64_t bound) override {
    if (pos_ >= choices_.size()) return 0;
    std::uint64_t v = choices_[pos_++];
    return bound == UINT64_MAX ? v : v % (bound + 1);
  }
  std::size_t consumed() const { return pos_; }

 private:
  std::vector<std::uint64_t> choices_;
  std::size_t pos_ = 0;
};

}  // namespace dexrot::claims
