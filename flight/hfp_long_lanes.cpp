#include "flight/hfp_long_lanes.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#if defined(__x86_64__)
#include <immintrin.h>
#define DPCHECK_LONG_LANES_X86 1
#endif

namespace dpcheck::flight::lanes {

namespace long_detail {

/// Every element open: no lanes, or a policy the lanes do not model.
void all_open(std::uint8_t* open, std::size_t n) { std::fill(open, open + n, std::uint8_t{1}); }

#ifdef DPCHECK_LONG_LANES_X86

namespace avx2 {
constexpr int W = 4;
using D = double __attribute__((vector_size(32)));
using I = std::int64_t __attribute__((vector_size(32)));
using U = std::uint64_t __attribute__((vector_size(32)));
using Bytes = std::uint8_t __attribute__((vector_size(4)));
#define DPCHECK_LANE [[gnu::target("avx2,fma"), gnu::always_inline]] inline
#define DPCHECK_KERNEL [[gnu::target("avx2,fma")]]
DPCHECK_LANE D lanes_sqrt(D x) { return D(_mm256_sqrt_pd(x)); }
DPCHECK_LANE D lanes_nearest(D x) {
  return D(_mm256_round_pd(x, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC));
}
/// a = x0 y0 z0 x1, c = y1 z1 x2 y2, d = z2 x3 y3 z3.
DPCHECK_LANE void lanes_columns(U a, U c, U d, U (&w)[3]) {
  w[0] = __builtin_shuffle(__builtin_shuffle(a, c, U{0, 3, 6, 0}), d, U{0, 1, 2, 5});
  w[1] = __builtin_shuffle(__builtin_shuffle(a, c, U{1, 4, 7, 0}), d, U{0, 1, 2, 6});
  w[2] = __builtin_shuffle(__builtin_shuffle(a, c, U{2, 5, 0, 0}), d, U{0, 1, 4, 7});
}
DPCHECK_LANE U lanes_gather9(const long long* base) {
  return U(_mm256_i64gather_epi64(base, _mm256_setr_epi64x(0, 9, 18, 27), 8));
}
#include "flight/hfp_long_lanes_kernel.inc"
#undef DPCHECK_LANE
#undef DPCHECK_KERNEL
}  // namespace avx2

namespace avx512 {
constexpr int W = 8;
using D = double __attribute__((vector_size(64)));
using I = std::int64_t __attribute__((vector_size(64)));
using U = std::uint64_t __attribute__((vector_size(64)));
using Bytes = std::uint8_t __attribute__((vector_size(8)));
#define DPCHECK_LANE [[gnu::target("avx512f,avx512dq,avx2,fma"), gnu::always_inline]] inline
#define DPCHECK_KERNEL [[gnu::target("avx512f,avx512dq,avx2,fma")]]
// The masked forms, all lanes on: the unmasked ones start from _mm512_undefined_pd, which GCC 12
// reports as maybe uninitialized.
DPCHECK_LANE D lanes_sqrt(D x) { return D(_mm512_mask_sqrt_pd(x, 0xFF, x)); }
DPCHECK_LANE D lanes_nearest(D x) {
  return D(_mm512_mask_roundscale_pd(x, 0xFF, x, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC));
}
/// a = x0 y0 z0 x1 y1 z1 x2 y2, c = z2 x3 y3 z3 x4 y4 z4 x5, d = y5 z5 x6 y6 z6 x7 y7 z7.
DPCHECK_LANE void lanes_columns(U a, U c, U d, U (&w)[3]) {
  w[0] = __builtin_shuffle(__builtin_shuffle(a, c, U{0, 3, 6, 9, 12, 15, 0, 0}), d,
                           U{0, 1, 2, 3, 4, 5, 10, 13});
  w[1] = __builtin_shuffle(__builtin_shuffle(a, c, U{1, 4, 7, 10, 13, 0, 0, 0}), d,
                           U{0, 1, 2, 3, 4, 8, 11, 14});
  w[2] = __builtin_shuffle(__builtin_shuffle(a, c, U{2, 5, 8, 11, 14, 0, 0, 0}), d,
                           U{0, 1, 2, 3, 4, 9, 12, 15});
}
DPCHECK_LANE U lanes_gather9(const long long* base) {
  return U(_mm512_mask_i64gather_epi64(_mm512_setzero_si512(), 0xFF,
                                       _mm512_setr_epi64(0, 9, 18, 27, 36, 45, 54, 63), base, 8));
}
#include "flight/hfp_long_lanes_kernel.inc"
#undef DPCHECK_LANE
#undef DPCHECK_KERNEL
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
