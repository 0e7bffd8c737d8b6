// Ops::decide in hfp64 through the pieces' enclosures (variants/building_blocks.hpp,
// decide_enclosed): the chunk loop every assembled variant shares, compiled once.
#include "variants/building_blocks.hpp"

#include <algorithm>
#include <array>
#include <cstring>

namespace dpcheck::variants::blocks {

namespace {
/// The sum of n bytes, eight at a time: a word times 0x0101..01 carries the sum of its bytes
/// into its top byte while that sum stays below 256. A pair's certain events are at most 26
/// (two a row in each end point's product, three in each UNIT, six in the cross-product test,
/// two in the dot product), so eight pairs' are at most 208.
std::uint64_t byte_sum(const std::uint8_t* p, std::size_t n) {
  std::uint64_t total = 0;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    total += (w * 0x0101010101010101ull) >> 56;
  }
  for (; i < n; ++i) total += p[i];
  return total;
}
}  // namespace

void decide_enclosed(std::span<const Mat3<hfp64>> dp, std::span<const Vec3<hfp64>> u,
                     std::span<const Vec3<hfp64>> v, const Thresholds<hfp64>& th,
                     std::span<std::uint8_t> out, LongEndpoints endpoints, LongTest test,
                     LongLoop loop) {
  constexpr std::size_t kChunk = 256;
  struct Enclosed {
    std::array<double, kChunk> x, y, z, rx, ry, rz;
  };
  Enclosed eu, ev;
  std::array<std::uint8_t, kChunk> events, open, decided;
  const auto columns = [&](Enclosed& e) {
    return flight::lanes::Enclosures{e.x.data(),  e.y.data(),  e.z.data(),    e.rx.data(),
                                     e.ry.data(), e.rz.data(), events.data(), open.data()};
  };
  const flight::lanes::Enclosures cu = columns(eu), cv = columns(ev);
  for (std::size_t at = 0; at < out.size(); at += kChunk) {
    const std::size_t n = std::min(kChunk, out.size() - at);
    const auto m = dp.size() == 1 ? dp : dp.subspan(at, n);  // the chunk's matrices
    std::fill_n(events.begin(), n, std::uint8_t{0});
    std::fill_n(open.begin(), n, std::uint8_t{0});
    endpoints(m, u.subspan(at, n), cu);
    endpoints(m, v.subspan(at, n), cv);
    test(cu, cv, th, std::span(decided).first(n), events.data(), open.data());
    // Open marks are 0 or 1 (flight/hfp_long_lanes.hpp).
    if (std::memchr(open.data(), 1, n) == nullptr) {
      // Every pair settled (the common case): the decisions and the events as they stand.
      std::memcpy(out.data() + at, decided.data(), n);
      flight::events().significance += byte_sum(events.data(), n);
      continue;
    }
    const flight::Events before = flight::events();
    try {
      std::uint64_t significance = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (open[i] != 0)
          loop(m.size() == 1 ? m : m.subspan(i, 1), u.subspan(at + i, 1), v.subspan(at + i, 1), th,
               out.subspan(at + i, 1));
        else
          out[at + i] = decided[i], significance += events[i];
      }
      flight::events().significance += significance;
    } catch (...) {
      flight::events() = before;
      loop(m, u.subspan(at, n), v.subspan(at, n), th, out.subspan(at, n));
    }
  }
}

}  // namespace dpcheck::variants::blocks
