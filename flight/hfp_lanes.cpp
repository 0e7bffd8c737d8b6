#include "flight/hfp_lanes.hpp"

#include <bit>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#if defined(__x86_64__)
#include <immintrin.h>
#define DPCHECK_HFP_LANES_AVX2 1
#endif

namespace dpcheck::flight::lanes {

namespace lanes_detail {

enum class Op { add, sub, mul };

/// The scalar operator on elements [begin, end): the reference, and every element the
/// lanes leave to it.
void scalar(Op op, const hfp32* x, const hfp32* y, hfp32* out, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    switch (op) {
      case Op::add:
        out[i] = x[i] + y[i];
        break;
      case Op::sub:
        out[i] = x[i] - y[i];
        break;
      case Op::mul:
        out[i] = x[i] * y[i];
        break;
    }
  }
}

#ifdef DPCHECK_HFP_LANES_AVX2

// Eight short words a register. Each function computes what hfp32's add_words or mul
// computes (flight/hfp.hpp), lane by lane, and marks in `special` the lanes whose result
// the scalar operator must decide (an exponent out of range).

using V = __m256i;

[[gnu::target("avx2")]] inline V splat(std::uint32_t w) {
  return _mm256_set1_epi32(static_cast<int>(w));
}

/// Lanes whose word is neither a true zero nor normalized (first fraction digit 0).
[[gnu::target("avx2")]] inline V invalid(V w) {
  const V frac = _mm256_and_si256(w, splat(0xFFFFFF));
  const V unnormalized = _mm256_cmpgt_epi32(splat(0x100000), frac);
  return _mm256_andnot_si256(_mm256_cmpeq_epi32(w, _mm256_setzero_si256()), unnormalized);
}

/// The guard-digit add (y's sign already flipped for a subtraction). As the scalar path:
/// the larger magnitude (words order as magnitudes) keeps its digits and a guard digit, the
/// smaller is shifted right by the characteristics' difference (a shift of 8 digits or more
/// leaves nothing: the 32-bit variable shift gives 0 for a count of 32 or more), the sum is
/// normalized with the guard digit taking part and truncated to 6 digits. A zero operand
/// needs no case of its own: the sum is then the other operand. `zero` marks a zero sum (a
/// significance event).
[[gnu::target("avx2")]] inline V add8(V x, V y, V& special, V& zero) {
  const V magnitude = splat(0x7FFFFFFF), fm = splat(0xFFFFFF), m7f = splat(0x7F);
  const V swap = _mm256_cmpgt_epi32(_mm256_and_si256(y, magnitude), _mm256_and_si256(x, magnitude));
  const V big = _mm256_blendv_epi8(x, y, swap), small = _mm256_blendv_epi8(y, x, swap);
  const V cx = _mm256_and_si256(_mm256_srli_epi32(big, 24), m7f);
  const V cs = _mm256_and_si256(_mm256_srli_epi32(small, 24), m7f);
  const V bits = _mm256_slli_epi32(_mm256_sub_epi32(cx, cs), 2);  // 4 × digits, 0 .. 508
  const V gx = _mm256_slli_epi32(_mm256_and_si256(big, fm), 4);
  const V gy = _mm256_srlv_epi32(_mm256_slli_epi32(_mm256_and_si256(small, fm), 4), bits);
  const V differ = _mm256_srai_epi32(_mm256_xor_si256(x, y), 31);  // all ones: signs differ
  // gx + gy or gx - gy (gy ^ differ) - differ is -gy where the signs differ): below 2^29.
  const V r = _mm256_add_epi32(gx, _mm256_sub_epi32(_mm256_xor_si256(gy, differ), differ));
  // The top bit of r through a float conversion, exact once r >= 2^24 has its low 5 bits
  // cleared (24 significant bits remain, so nothing rounds up to the next power of 2).
  const V wide = _mm256_cmpgt_epi32(r, splat((1u << 24) - 1));
  const V exact = _mm256_andnot_si256(_mm256_and_si256(wide, splat(31)), r);
  const V top = _mm256_sub_epi32(
      _mm256_srli_epi32(_mm256_castps_si256(_mm256_cvtepi32_ps(exact)), 23), splat(127));
  // r moves k1 = (31 - top) / 4 digits left, bringing its leading digit to bits 28 .. 31,
  // then 2 digits right: k1 = 1 for a normalized sum, 0 for a carry, more for cancellation.
  const V k1 = _mm256_srli_epi32(_mm256_sub_epi32(splat(31), top), 2);
  const V n = _mm256_srli_epi32(_mm256_sllv_epi32(r, _mm256_slli_epi32(k1, 2)), 8);
  const V c = _mm256_add_epi32(_mm256_sub_epi32(cx, k1), splat(1));
  zero = _mm256_cmpeq_epi32(r, _mm256_setzero_si256());
  const V out_of_range =
      _mm256_or_si256(_mm256_cmpgt_epi32(c, m7f), _mm256_cmpgt_epi32(_mm256_setzero_si256(), c));
  special = _mm256_or_si256(special, _mm256_andnot_si256(zero, out_of_range));
  const V w = _mm256_or_si256(_mm256_and_si256(big, splat(0x80000000u)),
                              _mm256_or_si256(_mm256_slli_epi32(c, 24), n));
  return _mm256_andnot_si256(zero, w);
}

/// The multiply: the exact 12-digit product of the fractions (48 bits, formed four lanes at
/// a time in 64 bits), one leading zero digit shifted out, truncated to 6 digits.
[[gnu::target("avx2")]] inline V mul8(V x, V y, V& special) {
  const V fm = splat(0xFFFFFF), m7f = splat(0x7F);
  const V fx = _mm256_and_si256(x, fm), fy = _mm256_and_si256(y, fm);
  const V zero = _mm256_or_si256(_mm256_cmpeq_epi32(x, _mm256_setzero_si256()),
                                 _mm256_cmpeq_epi32(y, _mm256_setzero_si256()));
  V even = _mm256_mul_epu32(fx, fy);  // lanes 0, 2, 4, 6
  V odd = _mm256_mul_epu32(_mm256_srli_epi64(fx, 32), _mm256_srli_epi64(fy, 32));
  const V limit = _mm256_set1_epi64x(std::int64_t(1) << 44);  // below: a leading zero digit
  const V low_even = _mm256_cmpgt_epi64(limit, even), low_odd = _mm256_cmpgt_epi64(limit, odd);
  even = _mm256_sllv_epi64(even, _mm256_and_si256(low_even, _mm256_set1_epi64x(4)));
  odd = _mm256_sllv_epi64(odd, _mm256_and_si256(low_odd, _mm256_set1_epi64x(4)));
  const V frac = _mm256_blend_epi32(_mm256_srli_epi64(even, 24),
                                    _mm256_slli_epi64(_mm256_srli_epi64(odd, 24), 32), 0xAA);
  const V low = _mm256_blend_epi32(low_even, low_odd, 0xAA);  // -1 where a digit was shifted
  const V cx = _mm256_and_si256(_mm256_srli_epi32(x, 24), m7f);
  const V cy = _mm256_and_si256(_mm256_srli_epi32(y, 24), m7f);
  const V c = _mm256_add_epi32(_mm256_sub_epi32(_mm256_add_epi32(cx, cy), splat(64)), low);
  const V out_of_range =
      _mm256_or_si256(_mm256_cmpgt_epi32(c, m7f), _mm256_cmpgt_epi32(_mm256_setzero_si256(), c));
  special = _mm256_or_si256(special, _mm256_andnot_si256(zero, out_of_range));
  const V w = _mm256_or_si256(_mm256_and_si256(_mm256_xor_si256(x, y), splat(0x80000000u)),
                              _mm256_or_si256(_mm256_slli_epi32(c, 24), frac));
  return _mm256_andnot_si256(zero, w);
}

/// One block of eight: stored, its zero sums added to *significance, and true; or, when a
/// lane is special, nothing stored or counted, and false.
[[gnu::target("avx2")]] inline bool block(Op op, const hfp32* x, const hfp32* y, hfp32* out,
                                          std::uint64_t* significance) {
  static_assert(sizeof(hfp32) == 4 && std::is_trivially_copyable_v<hfp32>);
  const V a = _mm256_loadu_si256(reinterpret_cast<const V*>(x));
  V b = _mm256_loadu_si256(reinterpret_cast<const V*>(y));
  V special = _mm256_or_si256(invalid(a), invalid(b));
  V zero = _mm256_setzero_si256(), w;
  if (op == Op::mul) {
    w = mul8(a, b, special);
  } else {
    if (op == Op::sub) b = _mm256_xor_si256(b, splat(0x80000000u));
    w = add8(a, b, special, zero);
  }
  if (!_mm256_testz_si256(special, special)) return false;
  _mm256_storeu_si256(reinterpret_cast<V*>(out), w);
  *significance += static_cast<unsigned>(
      std::popcount(static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(zero)))));
  return true;
}

/// The whole blocks of [0, n) in lanes, each special one redone by the scalar operator;
/// returns where the tail begins. The events and counts are kept in locals and added to
/// the thread's before each scalar block (which may take the interrupt) and at the end.
template <Op op>
[[gnu::target("avx2")]] std::size_t blocks(const hfp32* x, const hfp32* y, hfp32* out,
                                           std::size_t n) {
  std::uint64_t significance = 0, lane_blocks = 0;
  Counts& c = counts();
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    if (block(op, x + i, y + i, out + i, &significance)) {
      ++lane_blocks;
      continue;
    }
    events().significance += significance;
    c.lane_blocks += lane_blocks;
    significance = lane_blocks = 0;
    ++c.scalar_blocks;
    scalar(op, x, y, out, i, i + 8);
  }
  events().significance += significance;
  c.lane_blocks += lane_blocks;
  return i;
}

#endif  // DPCHECK_HFP_LANES_AVX2

void run(Op op, std::span<const hfp32> x, std::span<const hfp32> y, std::span<hfp32> out,
         Path path) {
  const std::size_t n = out.size();
  if (x.size() < n || y.size() < n)
    throw std::invalid_argument("flight::lanes: an operand array is shorter than the result");
  std::size_t i = 0;
#ifdef DPCHECK_HFP_LANES_AVX2
  const bool lanes = path == Path::automatic && avx2_available() &&
                     (op == Op::mul || policy().add == AddPolicy::guard_digit);
  if (lanes) {
    switch (op) {
      case Op::add:
        i = blocks<Op::add>(x.data(), y.data(), out.data(), n);
        break;
      case Op::sub:
        i = blocks<Op::sub>(x.data(), y.data(), out.data(), n);
        break;
      case Op::mul:
        i = blocks<Op::mul>(x.data(), y.data(), out.data(), n);
        break;
    }
  }
#else
  (void)path;
#endif
  scalar(op, x.data(), y.data(), out.data(), i, n);
}

}  // namespace lanes_detail

Counts& counts() {
  static thread_local Counts c;
  return c;
}

bool avx2_available() {
#ifdef DPCHECK_HFP_LANES_AVX2
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

void add(std::span<const hfp32> x, std::span<const hfp32> y, std::span<hfp32> out, Path path) {
  lanes_detail::run(lanes_detail::Op::add, x, y, out, path);
}
void sub(std::span<const hfp32> x, std::span<const hfp32> y, std::span<hfp32> out, Path path) {
  lanes_detail::run(lanes_detail::Op::sub, x, y, out, path);
}
void mul(std::span<const hfp32> x, std::span<const hfp32> y, std::span<hfp32> out, Path path) {
  lanes_detail::run(lanes_detail::Op::mul, x, y, out, path);
}

}  // namespace dpcheck::flight::lanes
