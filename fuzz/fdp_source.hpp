// fdp_source.hpp - the bytes of a fuzz input as a generator Source.
//
// The shared generators of tools/claims draw bounded choices from a
// Source (source.hpp); here the choices come from libFuzzer's bytes through
// FuzzedDataProvider: draw(bound) = ConsumeIntegralInRange(0, bound), and 0
// (the simplest option) once the bytes are used up. So every byte string
// decodes deterministically into a valid instance (convex polygon, grip,
// rotation, sense, ...), and libFuzzer's mutations become edits of choices.
// The drawn choices are recorded: a finding prints them, and ReplaySource
// replays them without the fuzzer.
#pragma once

#include "dexrot/claims/source.hpp"

#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <string>
#include <vector>

namespace dexrot::fuzz {

class FdpSource final : public claims::Source {
 public:
  explicit FdpSource(FuzzedDataProvider& fdp) : fdp_(fdp) {}

  std::uint64_t draw(std::uint64_t bound) override {
    std::uint64_t v = fdp_.ConsumeIntegralInRange<std::uint64_t>(0, bound);
    drawn_.push_back(v);
    return v;
  }

  /// A rational p/q with |p| < 2^bits and 1 <= q < 2^bits (1 <= bits <= 62),
  /// as the oracle's text: the raw material for big-number perturbations.
  /// Drawn through draw(), so ReplaySource(drawn()) replays it.
  std::string rational(int bits) {
    const std::uint64_t m = (std::uint64_t(1) << bits) - 1;
    auto p = static_cast<std::int64_t>(draw(2 * m)) - static_cast<std::int64_t>(m);
    auto q = static_cast<std::int64_t>(1 + draw(m - 1));
    return std::to_string(p) + "/" + std::to_string(q);
  }

  std::size_t remaining_bytes() { return fdp_.remaining_bytes(); }
  const claims::Choices& drawn() const { return drawn_; }

 private:
  FuzzedDataProvider& fdp_;
  claims::Choices drawn_;
};

}  // namespace dexrot::fuzz
