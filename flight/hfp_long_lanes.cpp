#include "flight/hfp_long_lanes.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#if defined(__x86_64__)
#include <immintrin.h>
#define DPCHECK_LONG_LANES_AVX2 1
#endif

namespace dpcheck::flight::lanes {

namespace long_detail {

/// Every element open: no AVX2, or a policy the lanes do not model.
void all_open(std::uint8_t* open, std::size_t n) { std::fill(open, open + n, std::uint8_t{1}); }

#ifdef DPCHECK_LONG_LANES_AVX2

// Four binary64 lanes (GCC's vector extension: the arithmetic operators act lane by lane, the
// comparisons give -1 or 0 a lane), compiled for AVX2.
using D4 = double __attribute__((vector_size(32)));
using I4 = std::int64_t __attribute__((vector_size(32)));
using U4 = std::uint64_t __attribute__((vector_size(32)));

#define DPCHECK_LANE [[gnu::target("avx2"), gnu::always_inline]] inline

// The allowance of one operation, 2^-48 of its operands' magnitude bound (in the rules below:
// 32 units of 2^-53). What it covers, in units of 2^-53 of that bound: the long operation's own
// error (an add: 2^-52 + 2^-56 of |a| + |b|, 2.125 units; a multiply or divide: 2^-52 of the
// result, 2 units), binary64's rounding of the value (1 unit), and the rounding of the radius's
// own formula (at most six roundings of non-negative terms, each under 1 unit of a term that is
// at most twice the bound: 12 units). 15.2 units at most: the allowance is twice that.
constexpr double kOp = 0x1p-48;
// Every value a product reads lies in [2^-120, 2^120] or is a true zero (in_range), so every
// product lies in [2^-240, 2^240], inside the format's 16^-65 .. 16^63 (2^-260 .. 2^252): no
// product underflows or overflows. A sum of two such values (or of sums of them, as in the
// dot products) is below 2^242: no sum overflows; one whose enclosure keeps it above 2^-120
// (sum) does not underflow.
constexpr double kLow = 0x1p-120, kHigh = 0x1p120;

DPCHECK_LANE D4 splat(double x) { return D4{x, x, x, x}; }
DPCHECK_LANE D4 mag(D4 x) { return D4(U4(x) & (~std::uint64_t{0} >> 1)); }
DPCHECK_LANE D4 load4(const double* p) { return D4(_mm256_loadu_pd(p)); }
DPCHECK_LANE void store4(double* p, D4 x) { _mm256_storeu_pd(p, x); }

/// A value enclosed: |H - f| <= r in every lane, H the value the scalar routine forms. A true
/// zero (known to be one, from a zero word or a product with one) is f = 0, r = 0: no other
/// value has r = 0 and f = 0, as every rule below adds a positive multiple of a non-zero
/// operand's magnitude.
struct E {
  D4 f, r;
};

DPCHECK_LANE I4 known_zero(const E& a) { return (mag(a.f) + a.r) == 0; }

/// Four long words enclosed. A word that is not a true zero, or not normalized with a
/// characteristic in X'30'..X'50', marks its lane in open. The fraction (56 bits) in two exact
/// parts, hi 2^24 + lo; their binary64 sum rounds once, and its error is exact (Fast2Sum:
/// hi 2^24 >= 2^52 > lo), so r is the conversion's error itself (0 when the word fits binary64,
/// as the units and zeros of the DP matrices do). The scale 2^(4c - 312) (c the characteristic)
/// is exact and normal for every c.
DPCHECK_LANE E from_words(U4 w, I4& open) {
  const I4 frac = I4(w & 0x00FFFFFFFFFFFFFFull);
  const I4 c = I4(w >> 56) & 0x7F;
  const I4 ok =
      (I4(w) == 0) | ((frac >= (I4{} + (std::int64_t{1} << 52))) & (c >= 0x30) & (c <= 0x50));
  open |= ~ok;
  const D4 magic = splat(0x1p52);
  const D4 hi = D4((frac >> 24) | 0x4330000000000000) - magic;
  const D4 lo = D4((frac & 0xFFFFFF) | 0x4330000000000000) - magic;
  const D4 a = hi * 0x1p24;
  const D4 s = a + lo;
  const D4 err = lo - (s - a);
  const D4 scale = D4((c * 4 + 711) << 52);
  return {D4(U4(s * scale) | (w & 0x8000000000000000ull)), mag(err) * scale};
}

/// The long product (multiply, truncated). |Ha Hb - fa fb| <= |fa| rb + ra (|fb| + rb); the
/// product's truncation and binary64's rounding, and the formula's own roundings, within kOp of
/// A B, A = |fa| + ra >= |Ha|, B = |fb| + rb >= |Hb| (kOp's derivation above). A known zero
/// operand gives f = 0, r = 0.
DPCHECK_LANE E product(const E& a, const E& b) {
  const D4 ma = mag(a.f), mb = mag(b.f);
  const D4 A = ma + a.r, B = mb + b.r;
  return {a.f * b.f, ma * b.r + a.r * B + kOp * (A * B)};
}

/// The long add (guard digit or wide: the bound holds for both). |(Ha + Hb) - (fa + fb)| <=
/// ra + rb; the add's own error under 2.125 units of |Ha| + |Hb| <= |fa| + |fb| + ra + rb; the
/// rest as for the product, all within kOp of |fa| + |fb| + ra + rb. Events: both operands known
/// zeros (all four of |fa|, |fb|, ra, rb zero) give the scalar add's 0 + 0, a significance
/// event, counted in `events` (one a lane); otherwise the sum must be known non-zero and above
/// kLow (|f| - r > kLow), or the lane is open.
DPCHECK_LANE E sum(const E& a, const E& b, I4& events, I4& open) {
  const D4 f = a.f + b.f;
  const D4 radii = a.r + b.r, magnitudes = mag(a.f) + mag(b.f);
  const D4 r = radii * (1 + kOp) + kOp * magnitudes;
  const I4 zero = (magnitudes + radii) == 0;
  events -= zero;  // zero is -1 in a lane: one event more
  open |= ~(zero | ((mag(f) - r) > kLow));
  return {f, r};
}

DPCHECK_LANE E negated(const E& a) { return {-a.f, a.r}; }

/// A value a product will read: a known zero, or within [kLow, kHigh]; otherwise open.
DPCHECK_LANE void in_range(const E& a, I4& open) {
  const D4 m = mag(a.f);
  open |= ~(known_zero(a) | (((m - a.r) > kLow) & ((m + a.r) < kHigh)));
}

/// The square root under the thread's SqrtModel, of an argument known to be positive:
/// x.f - x.r > 2^-200, x.f + x.r < 2^200 and x.r <= 2^-20 x.f, or the lane is open. With w = x.r /
/// x.f: |root(Hx) - sqrt(Hx)| <= eps sqrt(Hx) <= eps f (1 + 2^-21)(1 + 2^-53); |sqrt(Hx) -
/// sqrt(fx)| <= x.r / sqrt(fx) <= 2 x.r / f; |sqrt(fx) - f| <= 2^-53 f; 2^-50 f covers that and
/// the formula's roundings. eps: kDsqrtRelativeError for DSQRT as coded (held in
/// tests/flight/test_dsqrt.cpp for arguments from 16^-56 up; here 2^-200 = 16^-50 and up), 2^-52
/// for the exact root truncated.
///
/// DSQRT as coded counts a significance event when its residual x - X2 X2 is zero, X2 a short
/// value: so Hx = X2^2, and X2 lies within h = f (w + 2^-51) of f. In the binade [2^k, 2^(k+1))
/// of f every short value is a multiple of g = 2^(k - 23) (a short value below 16^e has 24
/// fraction bits of weight 2^(4e - 24), and 2^k < 16^e). So when [f - h, f + h] lies in that
/// binade and f's distance to the nearest multiple of g exceeds 2 h, no X2 has X2^2 = Hx: the
/// residual is not zero, and DSQRT counts no event (its other steps, for arguments in this range,
/// neither: tests/flight/test_hfp_long_lanes.cpp counts them). Otherwise the lane is open.
DPCHECK_LANE E root(const E& x, bool as_coded, I4& open) {
  const D4 f = D4(_mm256_sqrt_pd(x.f));
  open |= ~(((x.f - x.r) > 0x1p-200) & ((x.f + x.r) < 0x1p200) & (x.r <= x.f * 0x1p-20));
  if (as_coded) {
    const D4 h = f * (x.r / x.f + 0x1p-51);
    const U4 exponent = U4(f) & 0x7FF0000000000000ull;
    const D4 binade = D4(exponent);
    const D4 g = D4(exponent - (std::uint64_t{23} << 52));
    const D4 q = f / g;  // exact: a power of two
    const D4 nearest = D4(_mm256_round_pd(q, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC));
    const D4 distance = mag(q - nearest) * g;  // exact
    open |= ~(((f - h) > binade) & ((f + h) < binade * 2) & (distance > h * 2));
  }
  const double eps = as_coded ? kDsqrtRelativeError : 0x1p-52;
  return {f, (eps * (1 + 0x1p-18) + 0x1p-50) * f + 2 * x.r / f};
}

/// The long reciprocal 1 / s (QDEDR, truncated) of a value known to be positive with s.r <=
/// 2^-20 s.f (else open): |1/Hs - 1/fs| <= (s.r / fs) (1/fs) (1 + 2^-19); the divide's 2^-52,
/// binary64's 2^-53 and the formula's roundings within 2^-50 of f.
DPCHECK_LANE E reciprocal(const E& s, I4& open) {
  open |= ~((s.f > 0) & (s.r <= s.f * 0x1p-20));
  const D4 f = 1.0 / s.f;
  return {f, f * (s.r / s.f * (1 + 0x1p-17) + 0x1p-50)};
}

/// Lanes of a block of four elements from `at`: indices clamped to the last element, so a
/// partial block reads valid elements (stored only for the lanes below n).
struct Block {
  std::size_t at, n;
  std::size_t index(int l) const { return std::min(at + static_cast<std::size_t>(l), n - 1); }
  int lanes() const { return static_cast<int>(std::min<std::size_t>(4, n - at)); }
  bool whole() const { return at + 4 <= n; }
};

/// The x, y and z words of four vectors: a whole block as three loads of four words (x0 y0 z0
/// x1 | y1 z1 x2 y2 | z2 x3 y3 z3) shuffled into columns; a partial one word by word.
DPCHECK_LANE void words(const Vec3d* v, const Block& b, U4 (&w)[3]) {
  if (b.whole()) {
    const auto* p = reinterpret_cast<const __m256i*>(v + b.at);
    const U4 a = U4(_mm256_loadu_si256(p)), c = U4(_mm256_loadu_si256(p + 1)),
             d = U4(_mm256_loadu_si256(p + 2));
    w[0] = __builtin_shuffle(__builtin_shuffle(a, c, U4{0, 3, 6, 0}), d, U4{0, 1, 2, 5});
    w[1] = __builtin_shuffle(__builtin_shuffle(a, c, U4{1, 4, 7, 0}), d, U4{0, 1, 2, 6});
    w[2] = __builtin_shuffle(__builtin_shuffle(a, c, U4{2, 5, 0, 0}), d, U4{0, 1, 4, 7});
    return;
  }
  for (int k = 0; k < 3; ++k)
    w[k] = U4{v[b.index(0)](k).bits(), v[b.index(1)](k).bits(), v[b.index(2)](k).bits(),
              v[b.index(3)](k).bits()};
}
/// Entry (r, c) of four matrices (column-major: word 3 c + r of nine), gathered.
DPCHECK_LANE U4 entries(const Mat3d* m, const Block& b, int r, int c) {
  if (b.whole()) {
    const auto* base = reinterpret_cast<const long long*>(m + b.at) + (3 * c + r);
    return U4(_mm256_i64gather_epi64(base, _mm256_setr_epi64x(0, 9, 18, 27), 8));
  }
  return U4{m[b.index(0)](r, c).bits(), m[b.index(1)](r, c).bits(), m[b.index(2)](r, c).bits(),
            m[b.index(3)](r, c).bits()};
}

DPCHECK_LANE D4 column(const double* p, const Block& b) {
  if (b.whole()) return load4(p + b.at);
  return D4{p[b.index(0)], p[b.index(1)], p[b.index(2)], p[b.index(3)]};
}
DPCHECK_LANE void put(double* p, const Block& b, D4 x) {
  if (b.whole()) return store4(p + b.at, x);
  for (int l = 0; l < b.lanes(); ++l) p[b.at + static_cast<std::size_t>(l)] = x[l];
}

DPCHECK_LANE void load(const Enclosures& e, const Block& b, E (&v)[3]) {
  v[0] = {column(e.x, b), column(e.rx, b)};
  v[1] = {column(e.y, b), column(e.ry, b)};
  v[2] = {column(e.z, b), column(e.rz, b)};
}
DPCHECK_LANE void store(const Enclosures& e, const Block& b, const E (&v)[3]) {
  put(e.x, b, v[0].f), put(e.rx, b, v[0].r);
  put(e.y, b, v[1].f), put(e.ry, b, v[1].r);
  put(e.z, b, v[2].f), put(e.rz, b, v[2].r);
}

/// What a matrix entry is in every lane: a true zero, the unit X'41100000000000', or neither.
/// The format's identities then hold exactly, with no rounding: 0 v = 0 and 1 v = v (the long
/// multiply of normalized words), x + 0 = x for a normalized x, and 0 + 0 = 0 with a significance
/// event; so a row of the DP matrix with zeros and a unit is formed by them, as the scalar row
/// forms it, with the same events.
enum class Kind { zero, one, general };

DPCHECK_LANE Kind kind_of(std::uint64_t w) {
  return w == 0 ? Kind::zero : w == 0x4110000000000000ull ? Kind::one : Kind::general;
}

/// A term m v of a row (kind: the entry's) and the row's running sum (kind zero: every lane a
/// known zero; general: anything, lanes that are known zeros included).
DPCHECK_LANE Kind term(Kind k, const E& m, const E& v, E& out) {
  if (k == Kind::zero) {
    out = {splat(0), splat(0)};
    return Kind::zero;
  }
  out = k == Kind::one ? v : product(m, v);
  return Kind::general;
}
DPCHECK_LANE Kind accumulate(E& acc, Kind ka, const E& t, Kind kt, I4& events, I4& open) {
  if (ka == Kind::zero && kt == Kind::zero) {
    events -= I4{} - 1;  // 0 + 0 in every lane
    return Kind::zero;
  }
  if (kt == Kind::zero) {  // acc + 0: acc, but 0 + 0 in the lanes where acc is a known zero
    events -= known_zero(acc);
    return Kind::general;
  }
  if (ka == Kind::zero) {
    events -= known_zero(t);
    acc = t;
    return Kind::general;
  }
  acc = sum(acc, t, events, open);
  return Kind::general;
}

/// A row r = (m0 v0 + m1 v1) + m2 v2 by the identities where the entries allow, then held to
/// [kLow, kHigh] for the products that read it.
DPCHECK_LANE E row(const E* m, const Kind* k, const E (&v)[3], I4& events, I4& open) {
  E acc, t;
  Kind ka = term(k[0], m[0], v[0], acc);
#pragma GCC unroll 2
  for (int c = 1; c < 3; ++c) {
    const Kind kt = term(k[c], m[c], v[c], t);
    ka = accumulate(acc, ka, t, kt, events, open);
  }
  in_range(acc, open);
  return acc;
}

/// Four lanes' events (small counts) and open marks added to the elements' bytes.
DPCHECK_LANE void mark(std::uint8_t* events, std::uint8_t* open, const Block& b, I4 ev, I4 op) {
  if (b.whole()) {
    // The low byte of each 64-bit lane, gathered into four bytes (no byte of a count
    // overflows: an element has at most a few events).
    const __m256i bytes =
        _mm256_shuffle_epi8(__m256i(ev), _mm256_setr_epi8(0, 8, -1, -1, -1, -1, -1, -1, -1, -1, -1,
                                                          -1, -1, -1, -1, -1, 0, 8, -1, -1, -1, -1,
                                                          -1, -1, -1, -1, -1, -1, -1, -1, -1, -1));
    const std::uint32_t e = static_cast<std::uint32_t>(_mm256_extract_epi16(bytes, 0)) |
                            static_cast<std::uint32_t>(_mm256_extract_epi16(bytes, 8)) << 16;
    const unsigned bits = static_cast<unsigned>(_mm256_movemask_pd(__m256d(op)));
    const std::uint32_t o =
        ((bits & 1u) | (bits & 2u) << 7 | (bits & 4u) << 14 | (bits & 8u) << 21);
    std::uint32_t x;
    std::memcpy(&x, events + b.at, 4);
    x += e;
    std::memcpy(events + b.at, &x, 4);
    std::memcpy(&x, open + b.at, 4);
    x |= o;
    std::memcpy(open + b.at, &x, 4);
    return;
  }
  for (int l = 0; l < b.lanes(); ++l) {
    const std::size_t i = b.at + static_cast<std::size_t>(l);
    events[i] = static_cast<std::uint8_t>(events[i] + ev[l]);
    open[i] |= op[l] != 0 ? 1 : 0;
  }
}

template <bool each>
[[gnu::target("avx2")]] void matvec(const Mat3d* m, const Vec3d* in, std::size_t n,
                                    const Enclosures& out) {
  // One matrix: its entries enclosed once, with their kinds (row-major).
  E one[9];
  Kind kinds[9];
  I4 one_open = I4{};
  for (int k = 0; k < 9; ++k) {
    const std::uint64_t w = m[0](k / 3, k % 3).bits();
    one[k] = from_words(U4{w, w, w, w}, one_open);
    kinds[k] = each ? Kind::general : kind_of(w);
  }
  for (std::size_t at = 0; at < n; at += 4) {
    const Block b{at, n};
    I4 events = I4{}, open = each ? I4{} : one_open;
    U4 w[3];
    words(in, b, w);
    E v[3];
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) v[c] = from_words(w[c], open);
    E r[3];
    if constexpr (each) {
      E mat[9];
#pragma GCC unroll 9
      for (int k = 0; k < 9; ++k) mat[k] = from_words(entries(m, b, k / 3, k % 3), open);
#pragma GCC unroll 3
      for (int i = 0; i < 3; ++i) r[i] = row(mat + 3 * i, kinds + 3 * i, v, events, open);
    } else {
#pragma GCC unroll 3
      for (int i = 0; i < 3; ++i) r[i] = row(one + 3 * i, kinds + 3 * i, v, events, open);
    }
    store(out, b, r);
    mark(out.events, out.open, b, events, open);
  }
}

[[gnu::target("avx2")]] void unit(const Enclosures& v, std::size_t n, bool as_coded) {
  for (std::size_t at = 0; at < n; at += 4) {
    const Block b{at, n};
    I4 events = I4{}, open = I4{};
    E c[3];
    load(v, b, c);
    // VV9D3's MAG: F0 cleared, then + z^2, + y^2, + x^2 (AEDR).
    E s = {splat(0), splat(0)};
    for (int k = 2; k >= 0; --k) s = sum(s, product(c[k], c[k]), events, open);
    const E recip = reciprocal(root(s, as_coded, open), open);
    E u[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = product(c[k], recip);
      in_range(u[k], open);
    }
    store(v, b, u);
    mark(v.events, v.open, b, events, open);
  }
}

/// VV6D3: (u0 v0 + u1 v1) + u2 v2.
DPCHECK_LANE E dot(const E (&u)[3], const E (&v)[3], I4& events, I4& open) {
  const E s = sum(product(u[0], v[0]), product(u[1], v[1]), events, open);
  return sum(s, product(u[2], v[2]), events, open);
}

/// Lanes where H > t is known (above) and where H <= t is known (below), t a long word enclosed
/// as tt. The comparison's own roundings: the difference fh - ft errs by at most 2^-53 (|fh| +
/// |ft|), and the sum of radii by a few 2^-53 of itself; 2^-50 of each covers them.
DPCHECK_LANE void compare(const E& h, const E& tt, I4& above, I4& below) {
  const D4 diff = h.f - tt.f;
  const D4 slack = (h.r + tt.r) * (1 + 0x1p-50) + 0x1p-50 * (mag(h.f) + mag(tt.f));
  above = diff > slack;
  below = -diff > slack;
}

DPCHECK_LANE E splat_word(hfp64 t, I4& open) {
  const std::uint64_t w = t.bits();
  return from_words(U4{w, w, w, w}, open);
}

/// Decisions of a block stored, with the lane counts.
DPCHECK_LANE void decisions(std::uint8_t* out, const Block& b, I4 accept, I4 open) {
  for (int l = 0; l < b.lanes(); ++l)
    out[b.at + static_cast<std::size_t>(l)] = accept[l] != 0 && open[l] == 0 ? 1 : 0;
}

DPCHECK_LANE void count(const Block& b, I4 open) {
  for (int l = 0; l < b.lanes(); ++l) {
    if (open[l] != 0)
      ++counts().long_open;
    else
      ++counts().long_settled;
  }
}

[[gnu::target("avx2")]] void dot_test(const Enclosures& u, const Enclosures& v, hfp64 t,
                                      std::uint8_t* out, std::size_t n, std::uint8_t* ev_out,
                                      std::uint8_t* open_out) {
  I4 t_open = I4{};
  const E tt = splat_word(t, t_open);
  for (std::size_t at = 0; at < n; at += 4) {
    const Block b{at, n};
    I4 events = I4{}, open = t_open;
    E a[3], c[3];
    load(u, b, a);
    load(v, b, c);
    const E d = dot(a, c, events, open);
    I4 above, below;
    compare(d, tt, above, below);
    open |= ~(above | below);
    decisions(out, b, above, open);
    mark(ev_out, open_out, b, events, open);
    count(b, open);
  }
}

[[gnu::target("avx2")]] void cross_test(const Enclosures& u, const Enclosures& v, hfp64 sin_tol,
                                        std::uint8_t* out, std::size_t n, std::uint8_t* ev_out,
                                        std::uint8_t* open_out, bool as_coded) {
  I4 t_open = I4{};
  const E tt = splat_word(sin_tol, t_open);
  const E zero = {splat(0), splat(0)};
  for (std::size_t at = 0; at < n; at += 4) {
    const Block b{at, n};
    I4 events = I4{}, open = t_open;
    E a[3], c[3];
    load(u, b, a);
    load(v, b, c);
    // VX6D3: (v2 u1 - v1 u2, u2 v0 - u0 v2, u0 v1 - u1 v0), long products, long difference.
    E x[3];
    x[0] = sum(product(c[2], a[1]), negated(product(c[1], a[2])), events, open);
    x[1] = sum(product(a[2], c[0]), negated(product(a[0], c[2])), events, open);
    x[2] = sum(product(a[0], c[1]), negated(product(a[1], c[0])), events, open);
    for (const E& k : x) in_range(k, open);  // each is squared
    // VV9D3: + z^2, + y^2, + x^2 from a true zero, then the square root.
    E s = zero;
    for (int k = 2; k >= 0; --k) s = sum(s, product(x[k], x[k]), events, open);
    const E sine = root(s, as_coded, open);
    I4 above, below;
    compare(sine, tt, above, below);  // sine < tol: below; sine >= tol: above
    open |= ~(above | below);
    // && : the dot product only where the sine passed, its events and open marks with it.
    I4 dot_events = I4{}, dot_open = I4{};
    const E d = dot(a, c, dot_events, dot_open);
    I4 positive, not_positive;
    compare(d, zero, positive, not_positive);
    dot_open |= ~(positive | not_positive);
    events += dot_events & below;
    open |= dot_open & below;
    decisions(out, b, below & positive, open);
    mark(ev_out, open_out, b, events, open);
    count(b, open);
  }
}

#undef DPCHECK_LANE

#endif  // DPCHECK_LONG_LANES_AVX2

bool lanes_on(Path path) { return path == Path::automatic && avx2_available(); }

}  // namespace long_detail

void enclose_matvec(std::span<const Mat3d> m, std::span<const Vec3d> in, Enclosures out,
                    Path path) {
  const std::size_t n = in.size();
  if (n == 0) return;
  if (m.size() != 1 && m.size() < n)
    throw std::invalid_argument("enclose_matvec: give one matrix, or one for each vector");
#ifdef DPCHECK_LONG_LANES_AVX2
  if (long_detail::lanes_on(path)) {
    if (m.size() == 1) return long_detail::matvec<false>(m.data(), in.data(), n, out);
    return long_detail::matvec<true>(m.data(), in.data(), n, out);
  }
#endif
  long_detail::all_open(out.open, n);
}

void enclose_unit(Enclosures v, std::size_t n, Path path) {
  if (n == 0) return;
#ifdef DPCHECK_LONG_LANES_AVX2
  if (long_detail::lanes_on(path) && policy().unit == UnitModel::as_coded)
    return long_detail::unit(v, n, policy().sqrt == SqrtModel::as_coded);
#endif
  long_detail::all_open(v.open, n);
}

void decide_dot(const Enclosures& u, const Enclosures& v, hfp64 t, std::span<std::uint8_t> out,
                std::uint8_t* events, std::uint8_t* open, Path path) {
  if (out.empty()) return;
#ifdef DPCHECK_LONG_LANES_AVX2
  if (long_detail::lanes_on(path))
    return long_detail::dot_test(u, v, t, out.data(), out.size(), events, open);
#endif
  (void)u, (void)v, (void)t, (void)events;
  std::fill(out.begin(), out.end(), std::uint8_t{0});
  long_detail::all_open(open, out.size());
}

void decide_cross(const Enclosures& u, const Enclosures& v, hfp64 sin_tol,
                  std::span<std::uint8_t> out, std::uint8_t* events, std::uint8_t* open,
                  Path path) {
  if (out.empty()) return;
#ifdef DPCHECK_LONG_LANES_AVX2
  if (long_detail::lanes_on(path))
    return long_detail::cross_test(u, v, sin_tol, out.data(), out.size(), events, open,
                                   policy().sqrt == SqrtModel::as_coded);
#endif
  (void)u, (void)v, (void)sin_tol, (void)events;
  std::fill(out.begin(), out.end(), std::uint8_t{0});
  long_detail::all_open(open, out.size());
}

}  // namespace dpcheck::flight::lanes
