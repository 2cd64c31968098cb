#include "dexrot/claims/shrink.hpp"

namespace dexrot::claims {

Choices shrink_choices(Choices best, const std::function<bool(const Choices&)>& still_fails, std::size_t budget) {
  std::size_t calls = 0;
  auto attempt = [&](const Choices& c) {
    if (calls >= budget) return false;
    ++calls;
    if (!still_fails(c)) return false;
    best = c;
    return true;
  };
  bool progress = true;
  while (progress && calls < budget) {
    progress = false;
    // Shorter first: drop the tail in halving steps (missing choices read as 0).
    for (std::size_t cut = best.size() / 2; cut >= 1; cut /= 2) {
      while (best.size() >= cut) {
        Choices c(best.begin(), best.end() - static_cast<std::ptrdiff_t>(cut));
        if (!attempt(c)) break;
        progress = true;
      }
    }
    // Then each choice towards 0.
    for (std::size_t i = 0; i < best.size(); ++i) {
      if (best[i] == 0) continue;
      for (std::uint64_t v : {std::uint64_t{0}, best[i] / 2, best[i] - 1}) {
        if (v >= best[i]) continue;
        Choices c = best;
        c[i] = v;
        if (attempt(c)) {
          progress = true;
          break;
        }
      }
    }
  }
  while (!best.empty() && best.back() == 0) best.pop_back();  // trailing zeros are implicit
  return best;
}

}  // namespace dexrot::claims
