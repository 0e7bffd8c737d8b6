#include "flight/hfp_long_lanes.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>

#if defined(__x86_64__)
#include <immintrin.h>
#define DPCHECK_LONG_LANES_X86 1
#endif

namespace dpcheck::flight::lanes {

namespace long_detail {

// The kernel reads W vectors (three words each) and W matrices (nine words each) as contiguous
// words.
static_assert(sizeof(Vec3d) == 3 * sizeof(std::uint64_t) &&
              sizeof(Mat3d) == 9 * sizeof(std::uint64_t));

/// Every element open: no lanes, or a policy the lanes do not model.
void all_open(std::uint8_t* open, std::size_t n) { std::fill(open, open + n, std::uint8_t{1}); }

#ifdef DPCHECK_LONG_LANES_X86

namespace avx2 {
#define DPCHECK_LANES_W 4
#define DPCHECK_LANES_TARGET "avx2,fma"
#include "flight/hfp_long_lanes_kernel.inc"
#undef DPCHECK_LANES_W
#undef DPCHECK_LANES_TARGET
}  // namespace avx2

namespace avx512 {
#define DPCHECK_LANES_W 8
#define DPCHECK_LANES_TARGET "avx512f,avx512dq,avx2,fma"
#include "flight/hfp_long_lanes_kernel.inc"
#undef DPCHECK_LANES_W
#undef DPCHECK_LANES_TARGET
}  // namespace avx512

/// The widest lanes this processor runs under `path`: 8 (AVX-512F and DQ), 4 (AVX2 with FMA), or
/// 0 (none: every element open).
int width(Path path) {
  static const int widest = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")
                                ? 8
                            : avx2_available() && __builtin_cpu_supports("fma") ? 4
                                                                                : 0;
  if (path == Path::scalar) return 0;
  return path == Path::avx2 ? std::min(widest, 4) : widest;
}

#else
int width(Path) { return 0; }
#endif  // DPCHECK_LONG_LANES_X86

}  // namespace long_detail

int long_lanes_width(Path path) { return long_detail::width(path); }

// Each public function runs the kernel of the width this processor and path allow.
#ifdef DPCHECK_LONG_LANES_X86
#define DPCHECK_BY_WIDTH(path, call)    \
  switch (long_detail::width(path)) {   \
    case 8:                             \
      return long_detail::avx512::call; \
    case 4:                             \
      return long_detail::avx2::call;   \
    default:                            \
      break;                            \
  }
#else
#define DPCHECK_BY_WIDTH(path, call)
#endif

void enclose_matvec(std::span<const Mat3d> m, std::span<const Vec3d> in, Enclosures out,
                    Path path) {
  const std::size_t n = in.size();
  if (n == 0) return;
  if (m.size() != 1 && m.size() < n)
    throw std::invalid_argument("enclose_matvec: give one matrix, or one for each vector");
  if (m.size() == 1) {
    DPCHECK_BY_WIDTH(path, matvec<false>(m.data(), in.data(), n, out))
  } else {
    DPCHECK_BY_WIDTH(path, matvec<true>(m.data(), in.data(), n, out))
  }
  long_detail::all_open(out.open, n);
}

void enclose_unit(Enclosures v, std::size_t n, Path path) {
  if (n == 0) return;
  if (policy().unit == UnitModel::as_coded) {
    DPCHECK_BY_WIDTH(path, unit(v, n, policy().sqrt == SqrtModel::as_coded))
  }
  long_detail::all_open(v.open, n);
}

void decide_dot(const Enclosures& u, const Enclosures& v, hfp64 t, std::span<std::uint8_t> out,
                std::uint8_t* events, std::uint8_t* open, Path path) {
  if (out.empty()) return;
  DPCHECK_BY_WIDTH(path, dot_test(u, v, t, out.data(), out.size(), events, open))
  std::fill(out.begin(), out.end(), std::uint8_t{0});
  long_detail::all_open(open, out.size());
}

void decide_cross(const Enclosures& u, const Enclosures& v, hfp64 sin_tol,
                  std::span<std::uint8_t> out, std::uint8_t* events, std::uint8_t* open,
                  Path path) {
  if (out.empty()) return;
  DPCHECK_BY_WIDTH(path, cross_test(u, v, sin_tol, out.data(), out.size(), events, open,
                                    policy().sqrt == SqrtModel::as_coded))
  std::fill(out.begin(), out.end(), std::uint8_t{0});
  long_detail::all_open(open, out.size());
}

#undef DPCHECK_BY_WIDTH

}  // namespace dpcheck::flight::lanes
