#include "flight/hfp_lanes.hpp"

#include <bit>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "flight/halsrt.hpp"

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

/// Three columns of words seen as 3-vectors: element i read as a vector, written through a
/// proxy, offset like a pointer (the stages take Vec3s arrays or columns alike).
struct ColumnRef {
  Columns c;
  std::size_t i;
  ColumnRef& operator=(const Vec3s& v) {
    c.x[i] = v(0);
    c.y[i] = v(1);
    c.z[i] = v(2);
    return *this;
  }
};
struct ColumnsIn {
  const hfp32 *x, *y, *z;
  Vec3s operator[](std::size_t i) const { return Vec3s(x[i], y[i], z[i]); }
  ColumnsIn operator+(std::size_t k) const { return {x + k, y + k, z + k}; }
};
struct ColumnsOut {
  Columns c;
  ColumnRef operator[](std::size_t i) const { return {c, i}; }
  ColumnsOut operator+(std::size_t k) const { return {{c.x + k, c.y + k, c.z + k}}; }
};

/// The scalar stages on [begin, end): the references, and every block the lanes leave.
template <class In, class Out>
void scalar_matvec(const Mat3s& m, In in, Out out, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) out[i] = Vec3s(m * Vec3s(in[i]));
}
template <class In, class Out>
void scalar_matvec_each(const Mat3s* m, In in, Out out, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) out[i] = Vec3s(m[i] * Vec3s(in[i]));
}
void scalar_matmul_each(const Mat3s* a, const Mat3s* b, Mat3s* out, std::size_t begin,
                        std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) out[i] = a[i] * b[i];
}
template <class In>
void scalar_dot(In u, In v, hfp32 t, std::uint8_t* out, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) out[i] = Vec3s(u[i]).dot(Vec3s(v[i])) > t ? 1 : 0;
}

void scalar_sqrt(const hfp32* x, hfp32* out, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) out[i] = flight::sqrt(x[i]);
}
void scalar_abval(const Vec3s* v, hfp32* out, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) out[i] = hal_abval(v[i]);
}
template <class In>
void scalar_cross_test(In u, In v, hfp32 tol, std::uint8_t* out, std::size_t begin,
                       std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3s a = u[i], b = v[i];
    out[i] = hal_abval(hal_cross(a, b)) < tol && a.dot(b) > hfp32() ? 1 : 0;
  }
}
template <class In, class Out>
void scalar_unit(In v, Out out, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) out[i] = hal_unit(Vec3s(v[i]));
}
void scalar_cross(const Vec3s* u, const Vec3s* v, Vec3s* out, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) out[i] = hal_cross(u[i], v[i]);
}

#ifdef DPCHECK_HFP_LANES_AVX2

// Eight short words a register. Each function computes what hfp32's add_words or mul
// computes (flight/hfp.hpp), lane by lane, and marks in `special` the lanes whose result
// the scalar operator must decide (an exponent out of range).

using V = __m256i;

[[gnu::target("avx2"), gnu::always_inline]] inline V splat(std::uint32_t w) {
  return _mm256_set1_epi32(static_cast<int>(w));
}

/// Lanes whose word is neither a true zero nor normalized (first fraction digit 0).
[[gnu::target("avx2"), gnu::always_inline]] inline V invalid(V w) {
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
[[gnu::target("avx2"), gnu::always_inline]] inline V add8(V x, V y, V& special, V& zero) {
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

/// add8 for operands whose sign bits are clear (squares, SQRT's positive steps), the same sum
/// with what the signs settle taken out: the words order as the values, the fractions add with
/// no cancellation, so the sum r of the two windows (the larger's digits and guard digit, at
/// least 2^24 unless both are zero) is normalized by at most a carry out of its top digit
/// (r >= 2^28: one digit right and the characteristic one higher). Only the carry can leave the
/// range; a zero sum is two zeros.
[[gnu::target("avx2"), gnu::always_inline]] inline V add8_positive(V x, V y, V& special, V& zero) {
  const V fm = splat(0xFFFFFF);
  const V swap = _mm256_cmpgt_epi32(y, x);
  const V big = _mm256_blendv_epi8(x, y, swap), small = _mm256_blendv_epi8(y, x, swap);
  const V cx = _mm256_srli_epi32(big, 24), cs = _mm256_srli_epi32(small, 24);
  const V bits = _mm256_slli_epi32(_mm256_sub_epi32(cx, cs), 2);
  const V gx = _mm256_slli_epi32(_mm256_and_si256(big, fm), 4);
  const V gy = _mm256_srlv_epi32(_mm256_slli_epi32(_mm256_and_si256(small, fm), 4), bits);
  const V r = _mm256_add_epi32(gx, gy);
  const V carry = _mm256_cmpgt_epi32(r, splat((1u << 28) - 1));
  const V n = _mm256_blendv_epi8(_mm256_srli_epi32(r, 4), _mm256_srli_epi32(r, 8), carry);
  const V c = _mm256_sub_epi32(cx, carry);
  zero = _mm256_cmpeq_epi32(r, _mm256_setzero_si256());
  special = _mm256_or_si256(special, _mm256_cmpgt_epi32(c, splat(0x7F)));
  return _mm256_or_si256(_mm256_slli_epi32(c, 24), n);
}

/// The multiply: the exact 12-digit product of the fractions (48 bits, formed four lanes at
/// a time in 64 bits), one leading zero digit shifted out, truncated to 6 digits.
[[gnu::target("avx2"), gnu::always_inline]] inline V mul8(V x, V y, V& special) {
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

/// x times one half (X'40800000', SQRT's F3), as mul8(x, splat(X'40800000')) gives it: the
/// fractions' product f 2^23 has a leading zero digit exactly when f < X'200000', and is then
/// shifted left one digit, so the six digits are f / 2 truncated (f >> 1) with x's
/// characteristic, or f 8 exactly (f << 3) with the characteristic one lower, which is out of
/// range (special) for a characteristic of 0. A true zero gives a true zero. (SQRT never
/// halves a value that small: its arguments are at least 16^-65, so y1 and the difference
/// (y1 + unit) - q, a whole number of q's last digits, are at least 16^-39. The check keeps
/// the function's contract; no SQRT operand reaches it, so the SQRT tests cannot.)
[[gnu::target("avx2"), gnu::always_inline]] inline V half8(V x, V& special) {
  const V fm = splat(0xFFFFFF);
  const V f = _mm256_and_si256(x, fm);
  const V shifted = _mm256_cmpgt_epi32(splat(0x200000), f);  // all ones: the left shift
  const V frac = _mm256_blendv_epi8(_mm256_srli_epi32(f, 1), _mm256_slli_epi32(f, 3), shifted);
  const V top = _mm256_andnot_si256(fm, x);  // sign and characteristic
  const V zero = _mm256_cmpeq_epi32(x, _mm256_setzero_si256());
  const V lowest =
      _mm256_cmpeq_epi32(_mm256_and_si256(top, splat(0x7F000000u)), _mm256_setzero_si256());
  special = _mm256_or_si256(special, _mm256_andnot_si256(zero, _mm256_and_si256(shifted, lowest)));
  const V w =
      _mm256_or_si256(_mm256_add_epi32(top, _mm256_and_si256(shifted, splat(0xFF000000u))), frac);
  return _mm256_andnot_si256(zero, w);
}

/// One block of eight: stored, its zero sums added to *significance, and true; or, when a
/// lane is special, nothing stored or counted, and false.
[[gnu::target("avx2"), gnu::always_inline]] inline bool block(Op op, const hfp32* x, const hfp32* y,
                                                              hfp32* out,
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

// Eight 3-vectors (24 words, three registers) to and from one register a component.
// Word j of the block is component j % 3 of vector j / 3, in register j / 8 at position j % 8.
static_assert(sizeof(Vec3s) == 3 * sizeof(hfp32), "Vec3s holds its three words contiguously");

/// The positions of register r that hold component k of the lanes (loading) ...
constexpr int load_mask(int k, int r) {
  int m = 0;
  for (int i = 0; i < 8; ++i)
    if ((3 * i + k) / 8 == r) m |= 1 << i;
  return m;
}
/// ... and the positions of stored register r that take component k.
constexpr int store_mask(int k, int r) {
  int m = 0;
  for (int p = 0; p < 8; ++p)
    if ((8 * r + p) % 3 == k) m |= 1 << p;
  return m;
}

template <int k>
[[gnu::target("avx2"), gnu::always_inline]] inline V component(V a, V b, V c) {
  const V idx = _mm256_setr_epi32(k % 8, (3 + k) % 8, (6 + k) % 8, (9 + k) % 8, (12 + k) % 8,
                                  (15 + k) % 8, (18 + k) % 8, (21 + k) % 8);
  const V from_ab = _mm256_blend_epi32(_mm256_permutevar8x32_epi32(a, idx),
                                       _mm256_permutevar8x32_epi32(b, idx), load_mask(k, 1));
  return _mm256_blend_epi32(from_ab, _mm256_permutevar8x32_epi32(c, idx), load_mask(k, 2));
}

[[gnu::target("avx2"), gnu::always_inline]] inline void load3(const Vec3s* p, V& x, V& y, V& z) {
  const V* w = reinterpret_cast<const V*>(p);
  const V a = _mm256_loadu_si256(w), b = _mm256_loadu_si256(w + 1), c = _mm256_loadu_si256(w + 2);
  x = component<0>(a, b, c);
  y = component<1>(a, b, c);
  z = component<2>(a, b, c);
}

template <int r>
[[gnu::target("avx2"), gnu::always_inline]] inline V interleaved(V x, V y, V z) {
  const V idx =
      _mm256_setr_epi32(8 * r / 3, (8 * r + 1) / 3, (8 * r + 2) / 3, (8 * r + 3) / 3,
                        (8 * r + 4) / 3, (8 * r + 5) / 3, (8 * r + 6) / 3, (8 * r + 7) / 3);
  const V xy = _mm256_blend_epi32(_mm256_permutevar8x32_epi32(x, idx),
                                  _mm256_permutevar8x32_epi32(y, idx), store_mask(1, r));
  return _mm256_blend_epi32(xy, _mm256_permutevar8x32_epi32(z, idx), store_mask(2, r));
}

[[gnu::target("avx2"), gnu::always_inline]] inline void store3(Vec3s* p, V x, V y, V z) {
  V* w = reinterpret_cast<V*>(p);
  _mm256_storeu_si256(w, interleaved<0>(x, y, z));
  _mm256_storeu_si256(w + 1, interleaved<1>(x, y, z));
  _mm256_storeu_si256(w + 2, interleaved<2>(x, y, z));
}

[[gnu::target("avx2"), gnu::always_inline]] inline void load3(ColumnsIn p, V& x, V& y, V& z) {
  x = _mm256_loadu_si256(reinterpret_cast<const V*>(p.x));
  y = _mm256_loadu_si256(reinterpret_cast<const V*>(p.y));
  z = _mm256_loadu_si256(reinterpret_cast<const V*>(p.z));
}
[[gnu::target("avx2"), gnu::always_inline]] inline void store3(ColumnsOut p, V x, V y, V z) {
  _mm256_storeu_si256(reinterpret_cast<V*>(p.c.x), x);
  _mm256_storeu_si256(reinterpret_cast<V*>(p.c.y), y);
  _mm256_storeu_si256(reinterpret_cast<V*>(p.c.z), z);
}

[[gnu::target("avx2"), gnu::always_inline]] inline unsigned lanes_set(V mask) {
  return static_cast<unsigned>(
      std::popcount(static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(mask)))));
}

/// Eight decisions, bit i for element i, stored as eight bytes 0 or 1.
[[gnu::target("avx2"), gnu::always_inline]] inline void store_bits8(unsigned bits,
                                                                    std::uint8_t* out) {
  const __m128i bit = _mm_setr_epi8(1, 2, 4, 8, 16, 32, 64, -128, 0, 0, 0, 0, 0, 0, 0, 0);
  const __m128i set =
      _mm_cmpeq_epi8(_mm_and_si128(_mm_set1_epi8(static_cast<char>(bits & 0xFFu)), bit), bit);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(out), _mm_and_si128(set, _mm_set1_epi8(1)));
}

/// The matrix's nine words, m[3 i + j] = m(i, j), and what each is to the product: a true
/// zero, the unit X'41100000', or any other value.
enum class Entry : std::uint8_t { zero, one, general };
struct Matrix9 {
  std::uint32_t m[9];
  Entry kind[9];
};

/// m_ij v_j for matrix entry k; *known_zero set when it is a true zero in every lane, known
/// from the matrix alone. The format's identities, which hold for every operand the lanes
/// take (a normalized value or a true zero): 0 * v is a true zero and 1 * v is v, with no
/// event (the multiply's characteristic is v's; its fraction, v's times 16^-1, shifted back
/// one digit).
[[gnu::target("avx2"), gnu::always_inline]] inline V term(const Matrix9& a, int k, V v, V& special,
                                                          bool* known_zero) {
  *known_zero = a.kind[k] == Entry::zero;
  if (a.kind[k] == Entry::zero) return _mm256_setzero_si256();
  if (a.kind[k] == Entry::one) return v;
  return mul8(splat(a.m[k]), v, special);
}

/// acc += t, the guard-digit add, counting its zero sums in *zeros. With a term known to be
/// zero the add is the identity x + 0 = x for a normalized x, and 0 + 0 a true zero with a
/// significance event (flight/hfp.hpp, add_words): the other term's zero lanes are counted.
/// (Values and flags kept apart: a struct of both, copied through memory, stalls the
/// store forwarding and costs more than the arithmetic saved.)
[[gnu::target("avx2"), gnu::always_inline]] inline void accumulate(V& acc, bool& acc_zero, V t,
                                                                   bool t_zero, V& special,
                                                                   unsigned& zeros) {
  if (acc_zero && t_zero) {
    zeros += 8;
  } else if (t_zero) {
    zeros += lanes_set(_mm256_cmpeq_epi32(acc, _mm256_setzero_si256()));
  } else if (acc_zero) {
    zeros += lanes_set(_mm256_cmpeq_epi32(t, _mm256_setzero_si256()));
    acc = t;
    acc_zero = false;
  } else {
    V zero;
    acc = add8(acc, t, special, zero);
    zeros += lanes_set(zero);
  }
}

/// Eight matrix-vector products in the scalar product's order: the rows advance together,
/// row i = (m_i0 x + m_i1 y) + m_i2 z, each product the short multiply, each sum the
/// guard-digit add (zero and unit entries by the identities above). Stored with its zero
/// sums added to *significance, or (a special lane) nothing done and false.
template <class In, class Out>
[[gnu::target("avx2")]] bool matvec_block(const Matrix9& a, In in, Out out,
                                          std::uint64_t* significance) {
  V x, y, z;
  load3(in, x, y, z);
  V special = _mm256_or_si256(invalid(x), _mm256_or_si256(invalid(y), invalid(z)));
  unsigned zeros = 0;
  bool z0, z1, z2, tz;
  V r0 = term(a, 0, x, special, &z0);
  V r1 = term(a, 3, x, special, &z1);
  V r2 = term(a, 6, x, special, &z2);
  V t = term(a, 1, y, special, &tz);
  accumulate(r0, z0, t, tz, special, zeros);
  t = term(a, 4, y, special, &tz);
  accumulate(r1, z1, t, tz, special, zeros);
  t = term(a, 7, y, special, &tz);
  accumulate(r2, z2, t, tz, special, zeros);
  t = term(a, 2, z, special, &tz);
  accumulate(r0, z0, t, tz, special, zeros);
  t = term(a, 5, z, special, &tz);
  accumulate(r1, z1, t, tz, special, zeros);
  t = term(a, 8, z, special, &tz);
  accumulate(r2, z2, t, tz, special, zeros);
  if (!_mm256_testz_si256(special, special)) return false;
  store3(out, r0, r1, r2);
  *significance += zeros;
  return true;
}

// A matrix an element (matvec_each, matmul_each): entry k (column-major, k = 3 c + r, as
// Eigen holds a Mat3s) of eight consecutive matrices, gathered nine words apart.
static_assert(sizeof(Mat3s) == 9 * sizeof(hfp32), "Mat3s holds its nine words contiguously");

[[gnu::target("avx2"), gnu::always_inline]] inline V entry8(const Mat3s* p, int k) {
  const V idx = _mm256_setr_epi32(0, 9, 18, 27, 36, 45, 54, 63);
  return _mm256_i32gather_epi32(reinterpret_cast<const int*>(p) + k, idx, 4);
}

/// The nine entries of eight matrices, each lane's special words marked in *special.
[[gnu::target("avx2"), gnu::always_inline]] inline void load9(const Mat3s* p, V (&m)[9],
                                                              V& special) {
#pragma GCC unroll 9
  for (int k = 0; k < 9; ++k) {
    m[k] = entry8(p, k);
    special = _mm256_or_si256(special, invalid(m[k]));
  }
}

/// What an entry is in all eight lanes at once: a true zero, the unit X'41100000', or
/// anything else (the rotations' and DP matrices' fixed entries are the first two in every
/// trial of a batch).
[[gnu::target("avx2"), gnu::always_inline]] inline Entry uniform_kind(V w) {
  if (_mm256_testz_si256(w, w)) return Entry::zero;
  const V one = _mm256_cmpeq_epi32(w, splat(0x41100000u));
  return _mm256_movemask_ps(_mm256_castsi256_ps(one)) == 0xFF ? Entry::one : Entry::general;
}

/// a b in every lane, by the format's identities where a or b is the same zero or unit in
/// every lane (term's, above), else the short multiply; *known_zero when it is a true zero
/// in every lane.
[[gnu::target("avx2"), gnu::always_inline]] inline V product(V a, Entry ka, V b, Entry kb,
                                                             V& special, bool* known_zero) {
  *known_zero = ka == Entry::zero || kb == Entry::zero;
  if (*known_zero) return _mm256_setzero_si256();
  if (ka == Entry::one) return b;
  if (kb == Entry::one) return a;
  return mul8(a, b, special);
}

/// (a0 b0 + a1 b1) + a2 b2 in every lane: the scalar product's sum for one coefficient (short
/// multiplies, guard-digit adds, left to right), its zero sums counted in *zeros; a product
/// whose operand is the same zero or unit in every lane (ka, kb) by the identities, and a sum
/// with a known zero by accumulate.
[[gnu::target("avx2"), gnu::always_inline]] inline V sum3(const V (&a)[3], const Entry (&ka)[3],
                                                          const V (&b)[3], const Entry (&kb)[3],
                                                          V& special, unsigned& zeros) {
  bool acc_zero, t_zero;
  V acc = product(a[0], ka[0], b[0], kb[0], special, &acc_zero);
#pragma GCC unroll 2
  for (int k = 1; k < 3; ++k) {
    const V t = product(a[k], ka[k], b[k], kb[k], special, &t_zero);
    accumulate(acc, acc_zero, t, t_zero, special, zeros);
  }
  return acc;
}

/// Eight products m[l] * in[l], each with its own matrix: row i = (m_i0 x + m_i1 y) + m_i2 z.
/// Stored with its zero sums added to *significance, or (a special lane) nothing done and false.
template <class In, class Out>
[[gnu::target("avx2")]] bool matvec_each_block(const Mat3s* m, In in, Out out,
                                               std::uint64_t* significance) {
  V x, y, z;
  load3(in, x, y, z);
  V special = _mm256_or_si256(invalid(x), _mm256_or_si256(invalid(y), invalid(z)));
  V e[9];
  load9(m, e, special);
  unsigned zeros = 0;
  // No identities: the entries differ from lane to lane (the Monte Carlo's chains).
  constexpr Entry any[3] = {Entry::general, Entry::general, Entry::general};
  const V v[3] = {x, y, z};
  const V r0 = sum3({e[0], e[3], e[6]}, any, v, any, special, zeros);
  const V r1 = sum3({e[1], e[4], e[7]}, any, v, any, special, zeros);
  const V r2 = sum3({e[2], e[5], e[8]}, any, v, any, special, zeros);
  if (!_mm256_testz_si256(special, special)) return false;
  store3(out, r0, r1, r2);
  *significance += zeros;
  return true;
}

/// Eight matrix products a[l] * b[l]: coefficient (i, j) = (a_i0 b_0j + a_i1 b_1j) + a_i2 b_2j,
/// by sum3 (so a product known to be zero costs no add, its zero sums counted).
/// Every operand is read before anything is stored, so out may be a or b.
[[gnu::target("avx2")]] bool matmul_each_block(const Mat3s* a, const Mat3s* b, Mat3s* out,
                                               std::uint64_t* significance) {
  V special = _mm256_setzero_si256();
  V ea[9], eb[9];
  load9(a, ea, special);
  load9(b, eb, special);
  Entry ka[9], kb[9];
#pragma GCC unroll 9
  for (int k = 0; k < 9; ++k) {
    ka[k] = uniform_kind(ea[k]);
    kb[k] = uniform_kind(eb[k]);
  }
  unsigned zeros = 0;
  alignas(32) std::uint32_t r[9][8];  // r[3 j + i][l]: coefficient (i, j) of product l
#pragma GCC unroll 3
  for (int j = 0; j < 3; ++j)
#pragma GCC unroll 3
    for (int i = 0; i < 3; ++i)
      _mm256_store_si256(reinterpret_cast<V*>(r[3 * j + i]),
                         sum3({ea[i], ea[3 + i], ea[6 + i]}, {ka[i], ka[3 + i], ka[6 + i]},
                              {eb[3 * j], eb[3 * j + 1], eb[3 * j + 2]},
                              {kb[3 * j], kb[3 * j + 1], kb[3 * j + 2]}, special, zeros));
  if (!_mm256_testz_si256(special, special)) return false;
  for (int l = 0; l < 8; ++l)
    for (int k = 0; k < 9; ++k) out[l](k % 3, k / 3) = hfp32::raw(r[k][l]);
  *significance += zeros;
  return true;
}

/// Lanes whose word is neither a true zero nor normalized with a characteristic in
/// X'30'..X'50' (dot_exceeds's range, flight/hfp_lanes.hpp).
[[gnu::target("avx2"), gnu::always_inline]] inline V outside_dot_range(V w) {
  const V c = _mm256_and_si256(_mm256_srli_epi32(w, 24), splat(0x7F));
  const V in_range = _mm256_and_si256(
      _mm256_cmpgt_epi32(_mm256_and_si256(w, splat(0xFFFFFF)), splat(0xFFFFF)),
      _mm256_and_si256(_mm256_cmpgt_epi32(c, splat(0x2F)), _mm256_cmpgt_epi32(splat(0x51), c)));
  const V ok = _mm256_or_si256(in_range, _mm256_cmpeq_epi32(w, _mm256_setzero_si256()));
  return _mm256_xor_si256(ok, splat(0xFFFFFFFFu));
}

using D = __m256d;

/// Eight short words (true zeros, or normalized in dot_exceeds's range) as binary64, exactly,
/// four a register (lo: lanes 0-3, hi: 4-7): the fraction f (24 bits) times the signed power
/// 2^(4c - 280), c the characteristic, that power formed once for all eight as the upper 32
/// bits of a double (the sign, then the biased exponent 4c + 743 at bit 20) and widened.
[[gnu::target("avx2"), gnu::always_inline]] inline void to_binary64(V w, D& lo, D& hi) {
  const V frac = _mm256_and_si256(w, splat(0xFFFFFF));
  const V c4 = _mm256_srli_epi32(_mm256_and_si256(w, splat(0x7F000000u)), 22);
  const V upper = _mm256_or_si256(_mm256_and_si256(w, splat(0x80000000u)),
                                  _mm256_slli_epi32(_mm256_add_epi32(c4, splat(743)), 20));
  const V scale_lo = _mm256_slli_epi64(_mm256_cvtepu32_epi64(_mm256_castsi256_si128(upper)), 32);
  const V scale_hi =
      _mm256_slli_epi64(_mm256_cvtepu32_epi64(_mm256_extracti128_si256(upper, 1)), 32);
  lo = _mm256_mul_pd(_mm256_cvtepi32_pd(_mm256_castsi256_si128(frac)),
                     _mm256_castsi256_pd(scale_lo));
  hi = _mm256_mul_pd(_mm256_cvtepi32_pd(_mm256_extracti128_si256(frac, 1)),
                     _mm256_castsi256_pd(scale_hi));
}

[[gnu::target("avx2"), gnu::always_inline]] inline D magnitude(D x) {
  return _mm256_andnot_pd(_mm256_set1_pd(-0.0), x);
}

/// Four dot products of components as binary64 against t+ (flight/hfp_lanes.hpp,
/// dot_exceeds): the decided lanes' answers in *accept, the undecided in *undecided, the zero
/// first sums in *zero_first (bit masks).
[[gnu::target("avx2"), gnu::always_inline]] inline void dot4(const D (&u)[3], const D (&v)[3],
                                                             D t_plus, int* accept, int* undecided,
                                                             int* zero_first) {
  const D p0 = _mm256_mul_pd(u[0], v[0]);
  const D p1 = _mm256_mul_pd(u[1], v[1]);
  const D p2 = _mm256_mul_pd(u[2], v[2]);
  const D s1 = _mm256_add_pd(p0, p1);
  const D sum = _mm256_add_pd(s1, p2);
  const D largest = _mm256_max_pd(magnitude(p0), _mm256_max_pd(magnitude(p1), magnitude(p2)));
  const D b = _mm256_mul_pd(largest, _mm256_set1_pd(0x1p-44));
  const D yes = _mm256_cmp_pd(_mm256_sub_pd(sum, b), t_plus, _CMP_GE_OQ);
  const D no = _mm256_cmp_pd(_mm256_add_pd(sum, b), t_plus, _CMP_LT_OQ);
  const D near_zero = _mm256_cmp_pd(magnitude(sum), b, _CMP_LE_OQ);
  *accept = _mm256_movemask_pd(yes);
  *undecided = _mm256_movemask_pd(_mm256_or_pd(
      _mm256_xor_pd(_mm256_or_pd(yes, no), _mm256_castsi256_pd(splat(~0u))), near_zero));
  *zero_first = _mm256_movemask_pd(_mm256_cmp_pd(s1, _mm256_setzero_pd(), _CMP_EQ_OQ));
}

/// Eight decisions: stored with the zero first sums added to *significance, or (a lane
/// outside the range, or undecided) nothing done and false.
template <class In>
[[gnu::target("avx2")]] bool dot_block(In u, In v, double t_next, std::uint8_t* out,
                                       std::uint64_t* significance) {
  const D t_plus = _mm256_set1_pd(t_next);
  V w[6];
  load3(u, w[0], w[1], w[2]);
  load3(v, w[3], w[4], w[5]);
  V special = _mm256_setzero_si256();
  for (const V& x : w) special = _mm256_or_si256(special, outside_dot_range(x));
  if (!_mm256_testz_si256(special, special)) return false;
  int accept[2], undecided[2], zero_first[2];
  D u2[2][3], v2[2][3];
#pragma GCC unroll 9
  for (int k = 0; k < 3; ++k) {
    to_binary64(w[k], u2[0][k], u2[1][k]);
    to_binary64(w[3 + k], v2[0][k], v2[1][k]);
  }
#pragma GCC unroll 9
  for (int h = 0; h < 2; ++h) dot4(u2[h], v2[h], t_plus, &accept[h], &undecided[h], &zero_first[h]);
  if ((undecided[0] | undecided[1]) != 0) return false;
  const unsigned bits = static_cast<unsigned>(accept[0] | (accept[1] << 4));
  store_bits8(bits, out);
  *significance += static_cast<unsigned>(
      std::popcount(static_cast<unsigned>(zero_first[0] | (zero_first[1] << 4))));
  return true;
}

// ---- Divide, SQRT, ABVAL (VV9S3) and the cross product (VX6S3) --------------------------

/// floor(num / fb) in four lanes, num = fa 2^24, or fa 2^20 where fa >= fb: the quotient's
/// six digits (flight/hfp.hpp, div). num < 2^48 and fb < 2^24 are exact in binary64 and the
/// quotient is below 2^24, so binary64's correctly rounded quotient lies within 2^-30 of the
/// exact one; an exact quotient that is not an integer lies at least 1 / fb > 2^-24 from every
/// integer. So the rounded quotient has the exact one's integer part, and truncation (the
/// conversion's own) gives the floor with no correction.
[[gnu::target("avx2"), gnu::always_inline]] inline __m128i quotient4(__m128i fa, __m128i fb,
                                                                     __m128i ge) {
  const D a = _mm256_cvtepi32_pd(fa), b = _mm256_cvtepi32_pd(fb);
  const D wide = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(ge));
  const D num =
      _mm256_mul_pd(a, _mm256_blendv_pd(_mm256_set1_pd(0x1p24), _mm256_set1_pd(0x1p20), wide));
  return _mm256_cvttpd_epi32(_mm256_div_pd(num, b));
}

[[gnu::target("avx2"), gnu::always_inline]] inline __m128i low(V a) {
  return _mm256_castsi256_si128(a);
}
[[gnu::target("avx2"), gnu::always_inline]] inline __m128i high(V a) {
  return _mm256_extracti128_si256(a, 1);
}

/// The short divide x / y (operands normalized or true zeros): the exact quotient truncated to
/// six digits. A zero divisor (DivideByZero) or an exponent out of range is special.
[[gnu::target("avx2"), gnu::always_inline]] inline V div8(V x, V y, V& special) {
  const V fm = splat(0xFFFFFF), m7f = splat(0x7F);
  const V fx = _mm256_and_si256(x, fm), fy = _mm256_and_si256(y, fm);
  const V ge = _mm256_xor_si256(_mm256_cmpgt_epi32(fy, fx), splat(~0u));  // fx >= fy
  const V q = _mm256_set_m128i(quotient4(high(fx), high(fy), high(ge)),
                               quotient4(low(fx), low(fy), low(ge)));
  const V cx = _mm256_and_si256(_mm256_srli_epi32(x, 24), m7f);
  const V cy = _mm256_and_si256(_mm256_srli_epi32(y, 24), m7f);
  const V c = _mm256_sub_epi32(_mm256_add_epi32(_mm256_sub_epi32(cx, cy), splat(64)), ge);
  const V xzero = _mm256_cmpeq_epi32(x, _mm256_setzero_si256());
  const V out_of_range =
      _mm256_or_si256(_mm256_cmpgt_epi32(c, m7f), _mm256_cmpgt_epi32(_mm256_setzero_si256(), c));
  special = _mm256_or_si256(special, _mm256_cmpeq_epi32(y, _mm256_setzero_si256()));
  special = _mm256_or_si256(special, _mm256_andnot_si256(xzero, out_of_range));
  const V w = _mm256_or_si256(_mm256_and_si256(_mm256_xor_si256(x, y), splat(0x80000000u)),
                              _mm256_or_si256(_mm256_slli_epi32(c, 24), q));
  return _mm256_andnot_si256(xzero, w);
}

/// SQRT's DR R6,R7 in four lanes, toward zero, as magnitudes: floor(|B| 2^31 / r7), |B| the
/// Q-th constant (24 significant bits: |B| 2^31 is exact in binary64) and 0 < r7 < 2^31. The
/// quotient is below 2^25, so the truncated binary64 quotient is the floor or one above it,
/// settled by the exact 64-bit product.
[[gnu::target("avx2"), gnu::always_inline]] inline __m128i fixed_quotient4(__m128i r7, __m128i q1) {
  constexpr std::uint64_t b0 = std::uint64_t(0u - sqrt_data::kB[0]) << 31;
  constexpr std::uint64_t b1 = std::uint64_t(0u - sqrt_data::kB[1]) << 31;
  const V odd = _mm256_cvtepi32_epi64(q1);
  const D num = _mm256_blendv_pd(_mm256_set1_pd(static_cast<double>(b0)),
                                 _mm256_set1_pd(static_cast<double>(b1)), _mm256_castsi256_pd(odd));
  const D q = _mm256_round_pd(_mm256_div_pd(num, _mm256_cvtepi32_pd(r7)),
                              _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
  const V q64 = _mm256_cvtepu32_epi64(_mm256_cvttpd_epi32(q));
  const V prod = _mm256_mul_epu32(q64, _mm256_cvtepu32_epi64(r7));
  const V n64 = _mm256_blendv_epi8(_mm256_set1_epi64x(static_cast<std::int64_t>(b0)),
                                   _mm256_set1_epi64x(static_cast<std::int64_t>(b1)), odd);
  const V fixed = _mm256_add_epi64(q64, _mm256_cmpgt_epi64(prod, n64));  // one less if over
  return _mm256_castsi256_si128(
      _mm256_permutevar8x32_epi32(fixed, _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
}

/// Eight bits as eight lane masks.
[[gnu::target("avx2"), gnu::always_inline]] inline V lane_mask(int bits) {
  const V bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  return _mm256_cmpeq_epi32(_mm256_and_si256(splat(static_cast<std::uint32_t>(bits)), bit), bit);
}
/// Per-lane event counters: one more in every lane of `mask` (all ones there).
[[gnu::target("avx2"), gnu::always_inline]] inline V counted(V counter, V mask) {
  return _mm256_sub_epi32(counter, mask);
}
/// The sum of eight counters.
[[gnu::target("avx2"), gnu::always_inline]] inline unsigned lane_sum(V v) {
  __m128i s = _mm_add_epi32(low(v), high(v));
  s = _mm_add_epi32(s, _mm_shuffle_epi32(s, 0x4E));
  s = _mm_add_epi32(s, _mm_shuffle_epi32(s, 0xB1));
  return static_cast<unsigned>(_mm_cvtsi128_si32(s));
}
template <int N>
[[gnu::target("avx2"), gnu::always_inline]] inline unsigned lane_sum(const V (&v)[N]) {
  unsigned total = 0;
#pragma GCC unroll 9
  for (int b = 0; b < N; ++b) total += lane_sum(v[b]);
  return total;
}

/// HAL/S SQRT as coded (flight/halsrt.cpp, sqrt_steps, with DR toward zero) in N registers
/// of eight lanes, instruction by instruction: the seed in the general registers,
/// y1 = (x / y0 + y0) 0.5, q = x / y1, the unit of y0's characteristic added to y1 by the rule
/// for any operands (flight/hfp.hpp, add_general: one unit when y1 has y0's characteristic,
/// sixteen when y1's is one lower, nothing when it is one higher; any other difference is
/// special), and y2 = q + ((y1 + unit) - q) 0.5. A true zero gives 0 with no event (the
/// routine's exit); a negative argument is special (AERROR 5 is the scalar routine's). Zero
/// sums (significance events) are counted lane by lane in events[]. Each step runs over the N
/// registers before the next: the routine is one chain of dependent steps, and N chains side by
/// side keep the pipeline full where one would wait on each step's latency.
template <int N>
[[gnu::target("avx2"), gnu::always_inline]] inline void sqrt_n(const V (&x)[N], V (&out)[N],
                                                               V& special, V (&events)[N]) {
  using namespace sqrt_data;
  static_assert(kFhalf == 0x40800000u, "SQRT's F3 is one half, which half8 multiplies by");
  const V fm = splat(0xFFFFFF), m7f = splat(0x7F);
  V xzero[N], bad[N], q1[N], seed[N], y1[N], q[N], f0[N], zero;
#pragma GCC unroll 9
  for (int b = 0; b < N; ++b) {
    xzero[b] = _mm256_cmpeq_epi32(x[b], _mm256_setzero_si256());
    bad[b] = _mm256_srai_epi32(x[b], 31);  // negative
    // LFXR R7,F0; XR R6,R6; SLDL R6,7; SLL R6,24; (Q = 1) AHI R6,X'0100'; LR R5,R6.
    const V shifted = _mm256_slli_epi32(x[b], 7);
    q1[b] = _mm256_srai_epi32(shifted, 31);  // all ones where Q = 1
    const V r5 = _mm256_add_epi32(_mm256_slli_epi32(_mm256_srli_epi32(x[b], 25), 24),
                                  _mm256_and_si256(q1[b], splat(0x01000000u)));
    // SRA R7,1; A R7,C.
    const V r7 = _mm256_add_epi32(_mm256_srai_epi32(shifted, 1),
                                  _mm256_blendv_epi8(splat(kC[0]), splat(kC[1]), q1[b]));
    // L R6,B; DR R6,R7 (B < 0 < R7: the quotient toward zero is minus the magnitudes' floor);
    // A R6,A; AR R6,R5; LFLR F1,R6.
    const V quot = _mm256_set_m128i(fixed_quotient4(high(r7), high(q1[b])),
                                    fixed_quotient4(low(r7), low(q1[b])));
    seed[b] =
        _mm256_add_epi32(_mm256_add_epi32(_mm256_sub_epi32(_mm256_setzero_si256(), quot),
                                          _mm256_blendv_epi8(splat(kA[0]), splat(kA[1]), q1[b])),
                         r5);
  }
// DER F0,F1; AER F0,F1; MER F0,F3.
#pragma GCC unroll 9
  for (int b = 0; b < N; ++b) y1[b] = div8(x[b], seed[b], bad[b]);
#pragma GCC unroll 9
  for (int b = 0; b < N; ++b) {
    y1[b] = add8_positive(y1[b], seed[b], bad[b], zero);  // both positive (else bad)
    events[b] = counted(events[b], _mm256_andnot_si256(xzero[b], zero));
  }
#pragma GCC unroll 9
  for (int b = 0; b < N; ++b) y1[b] = half8(y1[b], bad[b]);
// DER F2,F0.
#pragma GCC unroll 9
  for (int b = 0; b < N; ++b) q[b] = div8(x[b], y1[b], bad[b]);
// NHI R6,X'FF00'; A R6,ROUND; LFLR F1,R6; AER F0,F1.
#pragma GCC unroll 9
  for (int b = 0; b < N; ++b) {
    const V cy = _mm256_and_si256(_mm256_srli_epi32(y1[b], 24), m7f);
    const V d = _mm256_sub_epi32(_mm256_and_si256(_mm256_srli_epi32(seed[b], 24), m7f), cy);
    bad[b] = _mm256_or_si256(bad[b], _mm256_or_si256(_mm256_cmpgt_epi32(d, splat(1)),
                                                     _mm256_cmpgt_epi32(splat(~0u), d)));
    const V inc =
        _mm256_or_si256(_mm256_and_si256(_mm256_cmpeq_epi32(d, _mm256_setzero_si256()), splat(1)),
                        _mm256_and_si256(_mm256_cmpeq_epi32(d, splat(1)), splat(16)));
    V frac = _mm256_add_epi32(_mm256_and_si256(y1[b], fm), inc);
    const V carry = _mm256_cmpgt_epi32(frac, fm);
    frac = _mm256_blendv_epi8(frac, _mm256_srli_epi32(frac, 4), carry);
    f0[b] = _mm256_or_si256(_mm256_slli_epi32(_mm256_sub_epi32(cy, carry), 24), frac);
  }
// SER F0,F2; MER F0,F3; AER F0,F2.
#pragma GCC unroll 9
  for (int b = 0; b < N; ++b) {
    f0[b] = add8(f0[b], _mm256_xor_si256(q[b], splat(0x80000000u)), bad[b], zero);
    events[b] = counted(events[b], _mm256_andnot_si256(xzero[b], zero));
  }
#pragma GCC unroll 9
  for (int b = 0; b < N; ++b) f0[b] = half8(f0[b], bad[b]);
#pragma GCC unroll 9
  for (int b = 0; b < N; ++b) {
    f0[b] = add8(f0[b], q[b], bad[b], zero);
    events[b] = counted(events[b], _mm256_andnot_si256(xzero[b], zero));
    special = _mm256_or_si256(special, _mm256_andnot_si256(xzero[b], bad[b]));
    out[b] = _mm256_andnot_si256(xzero[b], f0[b]);
  }
}

/// Registers a SQRT and ABVAL block keeps side by side: 32 arguments.
constexpr int kRootChains = 4;
constexpr std::size_t kRootBlock = 8 * kRootChains;

[[gnu::target("avx2")]] bool sqrt_block(const hfp32* x, hfp32* out, std::uint64_t* significance) {
  V w[kRootChains], r[kRootChains];
  V special = _mm256_setzero_si256();
#pragma GCC unroll 9
  for (int b = 0; b < kRootChains; ++b) {
    w[b] = _mm256_loadu_si256(reinterpret_cast<const V*>(x + 8 * b));
    special = _mm256_or_si256(special, invalid(w[b]));
  }
  V ev[kRootChains] = {};
  sqrt_n<kRootChains>(w, r, special, ev);
  if (!_mm256_testz_si256(special, special)) return false;
  const unsigned zeros = lane_sum(ev);
#pragma GCC unroll 9
  for (int b = 0; b < kRootChains; ++b)
    _mm256_storeu_si256(reinterpret_cast<V*>(out + 8 * b), r[b]);
  *significance += zeros;
  return true;
}

/// VV9S3: the squares by MER, summed short by AER in the order x, y, z, and SQRT.
[[gnu::target("avx2")]] bool abval_block(const Vec3s* v, hfp32* out, std::uint64_t* significance) {
  V s[kRootChains], r[kRootChains];
  V special = _mm256_setzero_si256(), zero;
  unsigned zeros = 0;
#pragma GCC unroll 9
  for (int b = 0; b < kRootChains; ++b) {
    V x, y, z;
    load3(v + 8 * b, x, y, z);
    special = _mm256_or_si256(special,
                              _mm256_or_si256(invalid(x), _mm256_or_si256(invalid(y), invalid(z))));
    s[b] = add8_positive(mul8(x, x, special), mul8(y, y, special), special, zero);
    zeros += lanes_set(zero);
    s[b] = add8_positive(s[b], mul8(z, z, special), special, zero);
    zeros += lanes_set(zero);
  }
  V ev[kRootChains] = {};
  sqrt_n<kRootChains>(s, r, special, ev);
  if (!_mm256_testz_si256(special, special)) return false;
  zeros += lane_sum(ev);
#pragma GCC unroll 9
  for (int b = 0; b < kRootChains; ++b)
    _mm256_storeu_si256(reinterpret_cast<V*>(out + 8 * b), r[b]);
  *significance += zeros;
  return true;
}

/// Four positive binary64 values (normal, their short characteristic in range) as short
/// words, truncated: the leading 21 + k bits of the significand, k = the binary exponent
/// modulo 4 (the leading hexadecimal digit holds k + 1 of them). *dropped: how many of the
/// 52 stored significand bits the truncation drops, 32 - k, a 64-bit lane each.
[[gnu::target("avx2"), gnu::always_inline]] inline __m128i short_word4(D y, V* dropped) {
  const V bits = _mm256_castpd_si256(y);
  const V e1 = _mm256_add_epi64(_mm256_srli_epi64(bits, 52), _mm256_set1_epi64x(1));  // biased + 1
  const V k = _mm256_and_si256(e1, _mm256_set1_epi64x(3));
  // value = 0.f 16^h with h = floor((biased - 1023) / 4) + 1: characteristic (biased+1)/4 - 191.
  const V c = _mm256_sub_epi64(_mm256_srli_epi64(e1, 2), _mm256_set1_epi64x(191));
  const V mant =
      _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi64x((std::int64_t(1) << 52) - 1)),
                      _mm256_set1_epi64x(std::int64_t(1) << 52));
  *dropped = _mm256_sub_epi64(_mm256_set1_epi64x(32), k);
  const V frac = _mm256_srlv_epi64(mant, *dropped);
  const V w = _mm256_or_si256(_mm256_slli_epi64(c, 24), frac);
  return _mm256_castsi256_si128(
      _mm256_permutevar8x32_epi32(w, _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
}

/// Four 64-bit lane masks as four 32-bit ones.
[[gnu::target("avx2"), gnu::always_inline]] inline __m128i narrow(D m) {
  return _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(
      _mm256_castpd_si256(m), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
}

/// Whether positive binary64 values lo <= hi truncate to the same short word, given the bits
/// short_word4 dropped from lo: yes when their patterns differ only in those bits (the same
/// exponent and every kept bit). Where hi has the next binary exponent but the same word this
/// says no, which leaves the lane to the scalar routine and costs nothing else. As four 32-bit
/// lane masks.
[[gnu::target("avx2"), gnu::always_inline]] inline __m128i same_word4(D lo, D hi, V dropped) {
  const V x = _mm256_xor_si256(_mm256_castpd_si256(lo), _mm256_castpd_si256(hi));
  return narrow(_mm256_castsi256_pd(
      _mm256_cmpeq_epi64(_mm256_srlv_epi64(x, dropped), _mm256_setzero_si256())));
}

/// One component of VX6S3 in four lanes: to_short(a b - c d), the exact ME products' long
/// difference (SEDR) stored short, from the operands as binary64. The long difference L errs
/// from the exact one by less than 1.01 * 16^-12 P (flight/hfp_lanes.hpp's derivation for one
/// add), P the larger product, and binary64's rounded difference d by 2^-52 P more; with
/// B = 2^-45 P (over seven times their sum) the stored word is the truncation of |d| - B and
/// of |d| + B when the two are the same word (the truncation is monotone, so it is |d|'s and
/// L's). A lane where they differ, or |d| <= B, is undecided. L is zero exactly when the
/// products are equal: a true zero and a significance event (*zero_lanes).
[[gnu::target("avx2"), gnu::always_inline]] inline __m128i difference4(D a, D b, D c, D d,
                                                                       __m128i* undecided,
                                                                       __m128i* zero_lanes) {
  const D p = _mm256_mul_pd(a, b);
  const D q = _mm256_mul_pd(c, d);
  const D diff = _mm256_sub_pd(p, q);
  const D mag = magnitude(diff);
  const D bound = _mm256_mul_pd(_mm256_max_pd(magnitude(p), magnitude(q)), _mm256_set1_pd(0x1p-45));
  const D equal = _mm256_cmp_pd(p, q, _CMP_EQ_OQ);
  const D near_zero = _mm256_andnot_pd(equal, _mm256_cmp_pd(mag, bound, _CMP_LE_OQ));
  // Where |d| <= B the values are replaced by 1, whose word is harmless: the lane is
  // undecided or zero.
  const D out = _mm256_or_pd(near_zero, equal);
  const D below = _mm256_blendv_pd(_mm256_sub_pd(mag, bound), _mm256_set1_pd(1.0), out);
  const D above = _mm256_blendv_pd(_mm256_add_pd(mag, bound), _mm256_set1_pd(1.0), out);
  V dropped;
  const __m128i lo = short_word4(below, &dropped);
  *undecided = _mm_or_si128(_mm_xor_si128(same_word4(below, above, dropped), _mm_set1_epi32(-1)),
                            narrow(near_zero));
  *zero_lanes = narrow(equal);
  const __m128i sign = _mm_and_si128(narrow(_mm256_cmp_pd(diff, _mm256_setzero_pd(), _CMP_LT_OQ)),
                                     _mm_set1_epi32(static_cast<int>(0x80000000u)));
  return _mm_andnot_si128(*zero_lanes, _mm_or_si128(lo, sign));
}

/// VX6S3 for eight pairs: each component to_short(ME - ME) (difference4).
[[gnu::target("avx2")]] bool cross_block(const Vec3s* u, const Vec3s* v, Vec3s* out,
                                         std::uint64_t* significance) {
  V a[3], b[3];
  load3(u, a[0], a[1], a[2]);
  load3(v, b[0], b[1], b[2]);
  V special = _mm256_setzero_si256();
#pragma GCC unroll 9
  for (int k = 0; k < 3; ++k)
    special =
        _mm256_or_si256(special, _mm256_or_si256(outside_dot_range(a[k]), outside_dot_range(b[k])));
  if (!_mm256_testz_si256(special, special)) return false;
  // c0 = u1 v2 - u2 v1, c1 = u2 v0 - u0 v2, c2 = u0 v1 - u1 v0.
  constexpr int first[3] = {1, 2, 0}, second[3] = {2, 0, 1};
  D ua[2][3], va[2][3];  // by half, then component
#pragma GCC unroll 9
  for (int k = 0; k < 3; ++k) {
    to_binary64(a[k], ua[0][k], ua[1][k]);
    to_binary64(b[k], va[0][k], va[1][k]);
  }
  V c[3];
  unsigned zeros = 0;
#pragma GCC unroll 9
  for (int k = 0; k < 3; ++k) {
    const int i = first[k], j = second[k];
    __m128i und[2], zer[2], r[2];
#pragma GCC unroll 9
    for (int h = 0; h < 2; ++h)
      r[h] = difference4(ua[h][i], va[h][j], ua[h][j], va[h][i], &und[h], &zer[h]);
    const V undecided = _mm256_set_m128i(und[1], und[0]);
    if (!_mm256_testz_si256(undecided, undecided)) return false;
    zeros += lanes_set(_mm256_set_m128i(zer[1], zer[0]));
    c[k] = _mm256_set_m128i(r[1], r[0]);
  }
  store3(out, c[0], c[1], c[2]);
  *significance += zeros;
  return true;
}

/// VV10S3, UNIT(V), for 32 vectors (four registers a component, for SQRT's chains): the
/// exact ME squares summed long from a cleared F0 in the order z, y, x and stored short, SQRT,
/// each component divided by the magnitude (DER). The long sum is decided as dot_exceeds's
/// is (flight/hfp_lanes.hpp): the squares are exact in binary64, the long sum L errs from the
/// exact one S by under 2^-46.9 P and binary64's two roundings by 2^-50.6 P (P the largest
/// square), and L's stored word is that of S - B and of S + B, B = 2^-44 P, when they are the
/// same word; otherwise the block is the scalar routine's. Events as the routine's: the long
/// adds 0 + z^2 and (0 + 0) + y^2 are zero sums when z, then y, are zero; a zero vector
/// (AERROR 28) and components outside X'30'..X'50' (not true zeros) are special.
template <class In, class Out>
[[gnu::target("avx2")]] bool unit_block(In v, Out out, std::uint64_t* significance) {
  V c[kRootChains][3], mag[kRootChains], t[kRootChains];
  V special = _mm256_setzero_si256();
  unsigned zeros = 0;
#pragma GCC unroll 9
  for (int b = 0; b < kRootChains; ++b) {
    load3(v + 8 * b, c[b][0], c[b][1], c[b][2]);
#pragma GCC unroll 9
    for (int k = 0; k < 3; ++k) special = _mm256_or_si256(special, outside_dot_range(c[b][k]));
  }
  if (!_mm256_testz_si256(special, special)) return false;
#pragma GCC unroll 9
  for (int b = 0; b < kRootChains; ++b) {
    const V zero = _mm256_setzero_si256();
    const V z0 = _mm256_cmpeq_epi32(c[b][2], zero), y0 = _mm256_cmpeq_epi32(c[b][1], zero),
            x0 = _mm256_cmpeq_epi32(c[b][0], zero);
    zeros += lanes_set(z0) + lanes_set(_mm256_and_si256(z0, y0));
    special = _mm256_or_si256(special, _mm256_and_si256(_mm256_and_si256(z0, y0), x0));
    __m128i words[2];
    D comp[2][3];
#pragma GCC unroll 9
    for (int k = 0; k < 3; ++k) to_binary64(c[b][k], comp[0][k], comp[1][k]);
#pragma GCC unroll 9
    for (int h = 0; h < 2; ++h) {
      D sq[3];
#pragma GCC unroll 9
      for (int k = 0; k < 3; ++k) sq[k] = _mm256_mul_pd(comp[h][k], comp[h][k]);
      const D sum = _mm256_add_pd(_mm256_add_pd(sq[2], sq[1]), sq[0]);
      const D bound =
          _mm256_mul_pd(_mm256_max_pd(sq[0], _mm256_max_pd(sq[1], sq[2])), _mm256_set1_pd(0x1p-44));
      // A zero vector's lanes take 1 (harmless: they are special).
      const D nothing = _mm256_cmp_pd(sum, _mm256_setzero_pd(), _CMP_EQ_OQ);
      const D below = _mm256_blendv_pd(_mm256_sub_pd(sum, bound), _mm256_set1_pd(1.0), nothing);
      const D above = _mm256_blendv_pd(_mm256_add_pd(sum, bound), _mm256_set1_pd(1.0), nothing);
      V dropped;
      const __m128i lo = short_word4(below, &dropped);
      if (_mm_movemask_epi8(same_word4(below, above, dropped)) != 0xFFFF) return false;
      words[h] = lo;
    }
    t[b] = _mm256_set_m128i(words[1], words[0]);
  }
  V ev[kRootChains] = {};
  sqrt_n<kRootChains>(t, mag, special, ev);
  zeros += lane_sum(ev);
#pragma GCC unroll 9
  for (int b = 0; b < kRootChains; ++b)
#pragma GCC unroll 9
    for (int k = 0; k < 3; ++k) c[b][k] = div8(c[b][k], mag[b], special);
  if (!_mm256_testz_si256(special, special)) return false;
#pragma GCC unroll 9
  for (int b = 0; b < kRootChains; ++b) store3(out + 8 * b, c[b][0], c[b][1], c[b][2]);
  *significance += zeros;
  return true;
}

/// The cross-product test for 32 pairs, its routines side by side: VX6S3 (difference4), VV9S3
/// (the squares and short sums, then SQRT's four chains), the sine against sin_tol (words of
/// non-negative values order as the values), and U.V > 0 from the same binary64 components
/// (dot4 against the least positive value) for the pairs whose sine passed, as && takes it:
/// their zero first sums alone are events. Events are kept lane by lane, so that a pair the
/// lanes cannot settle (an undecided cross-product component, or an undecided U.V where the
/// sine passed) is left out of the block's decisions and events and marked in *patch for the
/// scalar test alone. No lane in range can take an interrupt (magnitudes up to 16^16 keep
/// every product, square, root and quotient in range, and SQRT divides by positive values),
/// so the pairs after a patched one may be stored first. A block with a special lane is the
/// scalar test's, whole.
template <class In>
[[gnu::target("avx2")]] bool cross_test_block(In u, In v, std::uint32_t tol, std::uint8_t* out,
                                              std::uint64_t* significance, std::uint32_t* patch) {
  V s[kRootChains], sine[kRootChains], ev[kRootChains] = {}, cross_undecided[kRootChains];
  V positive[kRootChains], dot_undecided[kRootChains], dot_zero_first[kRootChains];
  V special = _mm256_setzero_si256();
  const D least = _mm256_set1_pd(0x1p-260);  // 16^-65, X'00100000'
  constexpr int first[3] = {1, 2, 0}, second[3] = {2, 0, 1};
  for (int b = 0; b < kRootChains; ++b) {
    V a[3], w[3];
    load3(u + 8 * b, a[0], a[1], a[2]);
    load3(v + 8 * b, w[0], w[1], w[2]);
#pragma GCC unroll 9
    for (int k = 0; k < 3; ++k)
      special = _mm256_or_si256(special,
                                _mm256_or_si256(outside_dot_range(a[k]), outside_dot_range(w[k])));
    if (!_mm256_testz_si256(special, special)) return false;
    D ua[2][3], va[2][3];
#pragma GCC unroll 9
    for (int k = 0; k < 3; ++k) {
      to_binary64(a[k], ua[0][k], ua[1][k]);
      to_binary64(w[k], va[0][k], va[1][k]);
    }
    V c[3];
    cross_undecided[b] = _mm256_setzero_si256();
#pragma GCC unroll 9
    for (int k = 0; k < 3; ++k) {
      const int i = first[k], j = second[k];
      __m128i und[2], zer[2], r[2];
#pragma GCC unroll 9
      for (int h = 0; h < 2; ++h)
        r[h] = difference4(ua[h][i], va[h][j], ua[h][j], va[h][i], &und[h], &zer[h]);
      cross_undecided[b] = _mm256_or_si256(cross_undecided[b], _mm256_set_m128i(und[1], und[0]));
      ev[b] = counted(ev[b], _mm256_set_m128i(zer[1], zer[0]));
      c[k] = _mm256_set_m128i(r[1], r[0]);
    }
    int acc[2], und[2], zf[2];
#pragma GCC unroll 9
    for (int h = 0; h < 2; ++h) dot4(ua[h], va[h], least, &acc[h], &und[h], &zf[h]);
    positive[b] = lane_mask(acc[0] | (acc[1] << 4));
    dot_undecided[b] = lane_mask(und[0] | (und[1] << 4));
    dot_zero_first[b] = lane_mask(zf[0] | (zf[1] << 4));
    V zero;
    s[b] = add8_positive(mul8(c[0], c[0], special), mul8(c[1], c[1], special), special, zero);
    ev[b] = counted(ev[b], zero);
    s[b] = add8_positive(s[b], mul8(c[2], c[2], special), special, zero);
    ev[b] = counted(ev[b], zero);
  }
  sqrt_n<kRootChains>(s, sine, special, ev);
  if (!_mm256_testz_si256(special, special)) return false;
  unsigned zeros = 0;
  std::uint32_t left = 0;
  for (int b = 0; b < kRootChains; ++b) {
    const V pass = _mm256_cmpgt_epi32(splat(tol), sine[b]);
    ev[b] = counted(ev[b], _mm256_and_si256(pass, dot_zero_first[b]));
    const V undecided =
        _mm256_or_si256(cross_undecided[b], _mm256_and_si256(pass, dot_undecided[b]));
    zeros += lane_sum(_mm256_andnot_si256(undecided, ev[b]));
    left |= static_cast<std::uint32_t>(_mm256_movemask_ps(_mm256_castsi256_ps(undecided)))
            << (8 * b);
    const auto yes = static_cast<unsigned>(
        _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_and_si256(pass, positive[b]))));
    store_bits8(yes, out + 8 * b);
  }
  *significance += zeros;
  *patch = left;
  return true;
}

/// The whole blocks of `width` elements of [0, n) as stage_blocks does them, with a lanes
/// function that may leave single elements to the scalar one: `lanes(i, &significance,
/// &patch)` returns false to leave the whole block, or true with the bit of each element it
/// left in patch (which the scalar stage then does alone, and which takes no interrupt).
template <std::size_t width, class Lanes, class Scalar>
std::size_t stage_blocks_patched(std::size_t n, Lanes lanes, Scalar scalar) {
  static_assert(width <= 32, "one patch bit an element");
  constexpr std::uint64_t eights = width / 8;
  std::uint64_t significance = 0, lane_blocks = 0;
  Counts& c = counts();
  std::size_t i = 0;
  for (; i + width <= n; i += width) {
    std::uint32_t patch = 0;
    if (lanes(i, &significance, &patch)) {
      lane_blocks += eights;
      for (; patch != 0; patch &= patch - 1) {
        const std::size_t at = i + static_cast<std::size_t>(std::countr_zero(patch));
        ++c.patched;
        scalar(at, at + 1);
      }
      continue;
    }
    events().significance += significance;
    c.lane_blocks += lane_blocks;
    significance = lane_blocks = 0;
    c.scalar_blocks += eights;
    scalar(i, i + width);
  }
  events().significance += significance;
  c.lane_blocks += lane_blocks;
  return i;
}

/// The whole blocks of `width` elements of [0, n): each done by `lanes(i, &significance)` or,
/// when it declines, by `scalar(i, i + width)` after the events so far are added to the thread's
/// (the scalar stage may take the interrupt). Returns where the tail begins.
template <std::size_t width = 8, class Lanes, class Scalar>
std::size_t stage_blocks(std::size_t n, Lanes lanes, Scalar scalar) {
  constexpr std::uint64_t eights = width / 8;  // Counts are in blocks of eight
  std::uint64_t significance = 0, lane_blocks = 0;
  Counts& c = counts();
  std::size_t i = 0;
  for (; i + width <= n; i += width) {
    if (lanes(i, &significance)) {
      lane_blocks += eights;
      continue;
    }
    events().significance += significance;
    c.lane_blocks += lane_blocks;
    significance = lane_blocks = 0;
    c.scalar_blocks += eights;
    scalar(i, i + width);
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
  const bool lanes = path != Path::scalar && avx2_available() &&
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

template <class In, class Out>
void matvec_impl(const Mat3s& m, In in, Out out, std::size_t n, Path path) {
  std::size_t i = 0;
#ifdef DPCHECK_HFP_LANES_AVX2
  bool lanes = path != Path::scalar && avx2_available() && policy().add == AddPolicy::guard_digit;
  for (int k = 0; k < 9 && lanes; ++k) {
    const hfp32 e = m(k / 3, k % 3);
    lanes = e.is_zero() || (e.bits() & 0x00F00000u) != 0;
  }
  if (lanes) {
    lanes_detail::Matrix9 s;
#pragma GCC unroll 9
    for (int k = 0; k < 9; ++k) {
      s.m[k] = m(k / 3, k % 3).bits();
      s.kind[k] = s.m[k] == 0             ? lanes_detail::Entry::zero
                  : s.m[k] == 0x41100000u ? lanes_detail::Entry::one
                                          : lanes_detail::Entry::general;
    }
    i = lanes_detail::stage_blocks(
        n,
        [&](std::size_t at, std::uint64_t* significance) {
          return lanes_detail::matvec_block(s, in + at, out + at, significance);
        },
        [&](std::size_t begin, std::size_t end) {
          lanes_detail::scalar_matvec(m, in, out, begin, end);
        });
  }
#else
  (void)path;
#endif
  lanes_detail::scalar_matvec(m, in, out, i, n);
}

template <class In, class Out>
void matvec_each_impl(const Mat3s* m, In in, Out out, std::size_t n, Path path) {
  std::size_t i = 0;
#ifdef DPCHECK_HFP_LANES_AVX2
  if (path != Path::scalar && avx2_available() && policy().add == AddPolicy::guard_digit)
    i = lanes_detail::stage_blocks(
        n,
        [&](std::size_t at, std::uint64_t* significance) {
          return lanes_detail::matvec_each_block(m + at, in + at, out + at, significance);
        },
        [&](std::size_t begin, std::size_t end) {
          lanes_detail::scalar_matvec_each(m, in, out, begin, end);
        });
#else
  (void)path;
#endif
  lanes_detail::scalar_matvec_each(m, in, out, i, n);
}

void sqrt(std::span<const hfp32> x, std::span<hfp32> out, Path path) {
  const std::size_t n = out.size();
  if (x.size() < n)
    throw std::invalid_argument(
        "flight::lanes::sqrt: the argument array is shorter than the result");
  std::size_t i = 0;
#ifdef DPCHECK_HFP_LANES_AVX2
  if (path != Path::scalar && avx2_available() && policy().sqrt == SqrtModel::as_coded)
    i = lanes_detail::stage_blocks<lanes_detail::kRootBlock>(
        n,
        [&](std::size_t at, std::uint64_t* significance) {
          return lanes_detail::sqrt_block(x.data() + at, out.data() + at, significance);
        },
        [&](std::size_t begin, std::size_t end) {
          lanes_detail::scalar_sqrt(x.data(), out.data(), begin, end);
        });
#else
  (void)path;
#endif
  lanes_detail::scalar_sqrt(x.data(), out.data(), i, n);
}

void abval(std::span<const Vec3s> v, std::span<hfp32> out, Path path) {
  const std::size_t n = out.size();
  if (v.size() < n)
    throw std::invalid_argument(
        "flight::lanes::abval: the vector array is shorter than the result");
  std::size_t i = 0;
#ifdef DPCHECK_HFP_LANES_AVX2
  if (path != Path::scalar && avx2_available() && policy().sqrt == SqrtModel::as_coded &&
      policy().add == AddPolicy::guard_digit)
    i = lanes_detail::stage_blocks<lanes_detail::kRootBlock>(
        n,
        [&](std::size_t at, std::uint64_t* significance) {
          return lanes_detail::abval_block(v.data() + at, out.data() + at, significance);
        },
        [&](std::size_t begin, std::size_t end) {
          lanes_detail::scalar_abval(v.data(), out.data(), begin, end);
        });
#else
  (void)path;
#endif
  lanes_detail::scalar_abval(v.data(), out.data(), i, n);
}

template <class In>
void cross_test_impl(In u, In v, hfp32 sin_tol, std::span<std::uint8_t> out, Path path) {
  const std::size_t n = out.size();
  std::size_t i = 0;
#ifdef DPCHECK_HFP_LANES_AVX2
  const int c = sin_tol.characteristic();
  if (path != Path::scalar && avx2_available() && policy().cross == CrossModel::as_coded &&
      policy().sqrt == SqrtModel::as_coded && policy().add == AddPolicy::guard_digit &&
      !sin_tol.negative() && !sin_tol.is_zero() && c >= 0x30 && c <= 0x50)
    i = lanes_detail::stage_blocks_patched<lanes_detail::kRootBlock>(
        n,
        [&](std::size_t at, std::uint64_t* significance, std::uint32_t* patch) {
          return lanes_detail::cross_test_block(u + at, v + at, sin_tol.bits(), out.data() + at,
                                                significance, patch);
        },
        [&](std::size_t begin, std::size_t end) {
          lanes_detail::scalar_cross_test(u, v, sin_tol, out.data(), begin, end);
        });
#else
  (void)path;
#endif
  lanes_detail::scalar_cross_test(u, v, sin_tol, out.data(), i, n);
}

template <class In, class Out>
void unit_impl(In v, Out out, std::size_t n, Path path) {
  std::size_t i = 0;
#ifdef DPCHECK_HFP_LANES_AVX2
  if (path != Path::scalar && avx2_available() && policy().unit == UnitModel::as_coded &&
      policy().sqrt == SqrtModel::as_coded && policy().add == AddPolicy::guard_digit)
    i = lanes_detail::stage_blocks<lanes_detail::kRootBlock>(
        n,
        [&](std::size_t at, std::uint64_t* significance) {
          return lanes_detail::unit_block(v + at, out + at, significance);
        },
        [&](std::size_t begin, std::size_t end) { lanes_detail::scalar_unit(v, out, begin, end); });
#else
  (void)path;
#endif
  lanes_detail::scalar_unit(v, out, i, n);
}

void cross(std::span<const Vec3s> u, std::span<const Vec3s> v, std::span<Vec3s> out, Path path) {
  const std::size_t n = out.size();
  if (u.size() < n || v.size() < n)
    throw std::invalid_argument(
        "flight::lanes::cross: an operand array is shorter than the result");
  std::size_t i = 0;
#ifdef DPCHECK_HFP_LANES_AVX2
  if (path != Path::scalar && avx2_available() && policy().cross == CrossModel::as_coded)
    i = lanes_detail::stage_blocks(
        n,
        [&](std::size_t at, std::uint64_t* significance) {
          return lanes_detail::cross_block(u.data() + at, v.data() + at, out.data() + at,
                                           significance);
        },
        [&](std::size_t begin, std::size_t end) {
          lanes_detail::scalar_cross(u.data(), v.data(), out.data(), begin, end);
        });
#else
  (void)path;
#endif
  lanes_detail::scalar_cross(u.data(), v.data(), out.data(), i, n);
}

template <class In>
void dot_impl(In u, In v, hfp32 t, std::span<std::uint8_t> out, Path path) {
  const std::size_t n = out.size();
  std::size_t i = 0;
#ifdef DPCHECK_HFP_LANES_AVX2
  const int c = t.characteristic();
  if (path != Path::scalar && avx2_available() && !t.negative() &&
      (t.is_zero() || (c >= 0x30 && c <= 0x50))) {
    const double t_plus = static_cast<double>(t.next_up());
    i = lanes_detail::stage_blocks(
        n,
        [&](std::size_t at, std::uint64_t* significance) {
          return lanes_detail::dot_block(u + at, v + at, t_plus, out.data() + at, significance);
        },
        [&](std::size_t begin, std::size_t end) {
          lanes_detail::scalar_dot(u, v, t, out.data(), begin, end);
        });
  }
#else
  (void)path;
#endif
  lanes_detail::scalar_dot(u, v, t, out.data(), i, n);
}

void matvec(const Mat3s& m, std::span<const Vec3s> in, std::span<Vec3s> out, Path path) {
  if (in.size() < out.size())
    throw std::invalid_argument(
        "flight::lanes::matvec: the input array is shorter than the result");
  matvec_impl(m, in.data(), out.data(), out.size(), path);
}
void matvec(const Mat3s& m, std::span<const Vec3s> in, Columns out, Path path) {
  matvec_impl(m, in.data(), lanes_detail::ColumnsOut{out}, in.size(), path);
}

void matvec_each(std::span<const Mat3s> m, std::span<const Vec3s> in, Columns out, Path path) {
  if (m.size() < in.size())
    throw std::invalid_argument("flight::lanes::matvec_each: fewer matrices than vectors");
  matvec_each_impl(m.data(), in.data(), lanes_detail::ColumnsOut{out}, in.size(), path);
}

void matmul_each(std::span<const Mat3s> a, std::span<const Mat3s> b, std::span<Mat3s> out,
                 Path path) {
  const std::size_t n = out.size();
  if (a.size() < n || b.size() < n)
    throw std::invalid_argument(
        "flight::lanes::matmul_each: an operand array is shorter than the result");
  std::size_t i = 0;
#ifdef DPCHECK_HFP_LANES_AVX2
  if (path != Path::scalar && avx2_available() && policy().add == AddPolicy::guard_digit)
    i = lanes_detail::stage_blocks(
        n,
        [&](std::size_t at, std::uint64_t* significance) {
          return lanes_detail::matmul_each_block(a.data() + at, b.data() + at, out.data() + at,
                                                 significance);
        },
        [&](std::size_t begin, std::size_t end) {
          lanes_detail::scalar_matmul_each(a.data(), b.data(), out.data(), begin, end);
        });
#else
  (void)path;
#endif
  lanes_detail::scalar_matmul_each(a.data(), b.data(), out.data(), i, n);
}

void unit(std::span<const Vec3s> v, std::span<Vec3s> out, Path path) {
  if (v.size() < out.size())
    throw std::invalid_argument("flight::lanes::unit: the vector array is shorter than the result");
  unit_impl(v.data(), out.data(), out.size(), path);
}
void unit(Columns v, std::size_t n, Path path) {
  unit_impl(lanes_detail::ColumnsIn{v.x, v.y, v.z}, lanes_detail::ColumnsOut{v}, n, path);
}

void dot_exceeds(std::span<const Vec3s> u, std::span<const Vec3s> v, hfp32 t,
                 std::span<std::uint8_t> out, Path path) {
  if (u.size() < out.size() || v.size() < out.size())
    throw std::invalid_argument(
        "flight::lanes::dot_exceeds: an operand array is shorter than the result");
  dot_impl(u.data(), v.data(), t, out, path);
}
void dot_exceeds(Columns u, Columns v, hfp32 t, std::span<std::uint8_t> out, Path path) {
  dot_impl(lanes_detail::ColumnsIn{u.x, u.y, u.z}, lanes_detail::ColumnsIn{v.x, v.y, v.z}, t, out,
           path);
}

void cross_test(std::span<const Vec3s> u, std::span<const Vec3s> v, hfp32 sin_tol,
                std::span<std::uint8_t> out, Path path) {
  if (u.size() < out.size() || v.size() < out.size())
    throw std::invalid_argument(
        "flight::lanes::cross_test: an operand array is shorter than the result");
  cross_test_impl(u.data(), v.data(), sin_tol, out, path);
}
void cross_test(Columns u, Columns v, hfp32 sin_tol, std::span<std::uint8_t> out, Path path) {
  cross_test_impl(lanes_detail::ColumnsIn{u.x, u.y, u.z}, lanes_detail::ColumnsIn{v.x, v.y, v.z},
                  sin_tol, out, path);
}

}  // namespace dpcheck::flight::lanes
