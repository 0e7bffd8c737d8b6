// The long format's lanes (flight/hfp_long_lanes.hpp), written once for a width of W binary64
// lanes and included by flight/hfp_long_lanes.cpp once per instruction set, each time inside its
// own namespace, with DPCHECK_LANES_W (4: AVX2 with FMA; 8: AVX-512F and DQ) and
// DPCHECK_LANES_TARGET (the target attribute's string) defined. The vector types are GCC's
// vector extension: the operators act lane by lane, and a comparison gives -1 or 0 a lane.
// Where the compiler fuses a multiply and an add, one rounding is removed: every bound below
// counts each operation's rounding separately, so it holds with fewer.
//
// No include guard: this is not a header.

constexpr int W = DPCHECK_LANES_W;
using D = double __attribute__((vector_size(8 * DPCHECK_LANES_W)));
using I = std::int64_t __attribute__((vector_size(8 * DPCHECK_LANES_W)));
using U = std::uint64_t __attribute__((vector_size(8 * DPCHECK_LANES_W)));
using Bytes = std::uint8_t __attribute__((vector_size(DPCHECK_LANES_W)));
#define DPCHECK_LANE [[gnu::target(DPCHECK_LANES_TARGET), gnu::always_inline]] inline
#define DPCHECK_KERNEL [[gnu::target(DPCHECK_LANES_TARGET)]]

// The instructions the width names: the square root, rounding to the nearest integer, three
// registers of interleaved x, y, z words into columns, and word k of W matrices of nine.
#if DPCHECK_LANES_W == 4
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
#else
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
#endif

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

DPCHECK_LANE D splat(double x) { return D{} + x; }
DPCHECK_LANE D mag(D x) { return D(U(x) & (~std::uint64_t{0} >> 1)); }
DPCHECK_LANE D loadw(const double* p) {
  D x;
  std::memcpy(&x, p, sizeof x);
  return x;
}
DPCHECK_LANE void storew(double* p, D x) { std::memcpy(p, &x, sizeof x); }

/// A value enclosed: |H - f| <= r in every lane, H the value the scalar routine forms. A true
/// zero (known to be one, from a zero word or a product with one) is f = 0, r = 0: no other
/// value has r = 0 and f = 0, as every rule below adds a positive multiple of a non-zero
/// operand's magnitude.
struct E {
  D f, r;
};

DPCHECK_LANE I known_zero(const E& a) { return (mag(a.f) + a.r) == 0; }

/// W long words enclosed. A word that is not a true zero, or not normalized with a
/// characteristic in X'30'..X'50', marks its lane in open. The fraction (56 bits) in two exact
/// parts, hi 2^24 + lo; their binary64 sum rounds once, and its error is exact (Fast2Sum:
/// hi 2^24 >= 2^52 > lo), so r is the conversion's error itself (0 when the word fits binary64,
/// as the units and zeros of the DP matrices do). The scale 2^(4c - 312) (c the characteristic)
/// is exact and normal for every c.
DPCHECK_LANE E from_words(U w, I& open) {
  const I frac = I(w & 0x00FFFFFFFFFFFFFFull);
  const I c = I(w >> 56) & 0x7F;
  const I ok =
      (I(w) == 0) | ((frac >= (I{} + (std::int64_t{1} << 52))) & (c >= 0x30) & (c <= 0x50));
  open |= ~ok;
  const D magic = splat(0x1p52);
  const D hi = D((frac >> 24) | 0x4330000000000000) - magic;
  const D lo = D((frac & 0xFFFFFF) | 0x4330000000000000) - magic;
  const D a = hi * 0x1p24;
  const D s = a + lo;
  const D err = lo - (s - a);
  const D scale = D((c * 4 + 711) << 52);
  return {D(U(s * scale) | (w & 0x8000000000000000ull)), mag(err) * scale};
}

/// The long product (multiply, truncated). |Ha Hb - fa fb| <= |fa| rb + ra (|fb| + rb); the
/// product's truncation and binary64's rounding, and the formula's own roundings, within kOp of
/// A B, A = |fa| + ra >= |Ha|, B = |fb| + rb >= |Hb| (kOp's derivation above). A known zero
/// operand gives f = 0, r = 0.
DPCHECK_LANE E product(const E& a, const E& b) {
  const D ma = mag(a.f), mb = mag(b.f);
  const D A = ma + a.r, B = mb + b.r;
  return {a.f * b.f, ma * b.r + a.r * B + kOp * (A * B)};
}

/// The long add (guard digit or wide: the bound holds for both). |(Ha + Hb) - (fa + fb)| <=
/// ra + rb; the add's own error under 2.125 units of |Ha| + |Hb| <= |fa| + |fb| + ra + rb; the
/// rest as for the product, all within kOp of |fa| + |fb| + ra + rb. Events: both operands known
/// zeros (all four of |fa|, |fb|, ra, rb zero) give the scalar add's 0 + 0, a significance
/// event, counted in `events` (one a lane); otherwise the sum must be known non-zero and above
/// kLow (|f| - r > kLow), or the lane is open.
DPCHECK_LANE E sum(const E& a, const E& b, I& events, I& open) {
  const D f = a.f + b.f;
  const D radii = a.r + b.r, magnitudes = mag(a.f) + mag(b.f);
  const D r = radii * (1 + kOp) + kOp * magnitudes;
  const I zero = (magnitudes + radii) == 0;
  events -= zero;  // zero is -1 in a lane: one event more
  open |= ~(zero | ((mag(f) - r) > kLow));
  return {f, r};
}

DPCHECK_LANE E negated(const E& a) { return {-a.f, a.r}; }

/// A value a product will read: a known zero, or within [kLow, kHigh]; otherwise open.
DPCHECK_LANE void in_range(const E& a, I& open) {
  const D m = mag(a.f);
  open |= ~(known_zero(a) | (((m - a.r) > kLow) & ((m + a.r) < kHigh)));
}

/// The square root under the thread's SqrtModel, of an argument known to be positive:
/// x.f - x.r > 2^-200, x.f + x.r < 2^200 and w = x.r / x.f <= 2^-8, or the lane is open.
/// |root(Hx) - sqrt(Hx)| <= eps sqrt(Hx) <= eps f (1 + w / 2)(1 + 2^-53) <= eps f (1 + 2^-7);
/// |sqrt(Hx) - sqrt(fx)| = |Hx - fx| / (sqrt(Hx) + sqrt(fx)) <= x.r / sqrt(fx) <= 2 x.r / f;
/// |sqrt(fx) - f| <= 2^-53 f; 2^-50 f covers that and the formula's roundings. eps:
/// kDsqrtRelativeError for DSQRT as coded (held in tests/flight/test_dsqrt.cpp for arguments
/// from 16^-56 up; here 2^-200 = 16^-50 and up), 2^-52 for the exact root truncated.
///
/// DSQRT as coded counts a significance event when its residual x - X2 X2 is zero, X2 a short
/// value (tests/flight/test_hfp_long_lanes.cpp holds such arguments): then Hx = X2^2, and X2
/// lies in [sqrt(fx - x.r), sqrt(fx + x.r)], within h = f (w + 2^-51) of f. Every short value
/// of 2^k or more is a multiple of g = 2^(k - 23) (one in [2^j, 2^(j+1)), j >= k, lies below
/// 16^e with 4e > j and has 24 fraction bits of weight 2^(4e - 24) >= 2^(j - 23)). So with 2^k
/// the binade of f - 2 h (below f - h even after its rounding): when f's distance to the nearest
/// multiple of g exceeds 2 h, no X2 has X2^2 = Hx, the residual is not zero, and DSQRT counts no
/// event (none of its other steps can for arguments in this range). Otherwise the lane is open.
/// (An argument within a few units of the format of a square, such as the sum of squares of an
/// exactly unit vector under an orthogonal matrix, which may be 1 exactly, is open.)
DPCHECK_LANE E root(const E& x, bool as_coded, I& open) {
  const D f = lanes_sqrt(x.f);
  open |= ~(((x.f - x.r) > 0x1p-200) & ((x.f + x.r) < 0x1p200) & (x.r <= x.f * 0x1p-8));
  if (as_coded) {
    const D h = f * (x.r / x.f + 0x1p-51);
    const U exponent = U(f - 2 * h) & 0x7FF0000000000000ull;
    const D g = D(exponent - (std::uint64_t{23} << 52));
    const D q = f / g;                                 // exact: a power of two
    const D distance = mag(q - lanes_nearest(q)) * g;  // exact
    open |= ~(distance > h * 2);
  }
  const double eps = as_coded ? kDsqrtRelativeError : 0x1p-52;
  return {f, (eps * (1 + 0x1p-7) + 0x1p-50) * f + 2 * x.r / f};
}

/// The long reciprocal 1 / s (QDEDR, truncated) of a value known to be positive with s.r <=
/// 2^-20 s.f (else open): |1/Hs - 1/fs| <= (s.r / fs) (1/fs) (1 + 2^-19); the divide's 2^-52,
/// binary64's 2^-53 and the formula's roundings within 2^-50 of f.
DPCHECK_LANE E reciprocal(const E& s, I& open) {
  open |= ~((s.f > 0) & (s.r <= s.f * 0x1p-20));
  const D f = 1.0 / s.f;
  return {f, f * (s.r / s.f * (1 + 0x1p-17) + 0x1p-50)};
}

/// Lanes of a block of W elements from `at`: indices clamped to the last element, so a
/// partial block reads valid elements (stored only for the lanes below n).
struct Block {
  std::size_t at, n;
  std::size_t index(int l) const { return std::min(at + static_cast<std::size_t>(l), n - 1); }
  int lanes() const { return static_cast<int>(std::min<std::size_t>(W, n - at)); }
  bool whole() const { return at + W <= n; }
};

/// The x, y and z words of W vectors: a whole block as three loads of W words (x0 y0 z0 x1 ...)
/// shuffled into columns (lanes_columns); a partial one word by word.
DPCHECK_LANE void words(const Vec3d* v, const Block& b, U (&w)[3]) {
  if (b.whole()) {
    U a, c, d;
    const auto* p = reinterpret_cast<const unsigned char*>(v + b.at);
    std::memcpy(&a, p, sizeof a);
    std::memcpy(&c, p + sizeof a, sizeof a);
    std::memcpy(&d, p + 2 * sizeof a, sizeof a);
    lanes_columns(a, c, d, w);
    return;
  }
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < W; ++l) w[k][l] = v[b.index(l)](k).bits();
}
/// Entry (r, c) of W matrices (column-major: word 3 c + r of nine), gathered.
DPCHECK_LANE U entries(const Mat3d* m, const Block& b, int r, int c) {
  if (b.whole()) return lanes_gather9(reinterpret_cast<const long long*>(m + b.at) + (3 * c + r));
  U w;
  for (int l = 0; l < W; ++l) w[l] = m[b.index(l)](r, c).bits();
  return w;
}

DPCHECK_LANE D column(const double* p, const Block& b) {
  if (b.whole()) return loadw(p + b.at);
  D x;
  for (int l = 0; l < W; ++l) x[l] = p[b.index(l)];
  return x;
}
DPCHECK_LANE void put(double* p, const Block& b, D x) {
  if (b.whole()) return storew(p + b.at, x);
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

/// Where a row's running value comes from, for the range check the products reading it need:
/// every lane a known zero; an input word itself (1 v: in the window, or a true zero); a
/// product of two window words (in [2^-136, 2^128]: checked both ways); or a sum (held above
/// kLow by sum: checked above).
enum class Source { zero, input, product, sum };

/// A term m v of a row, by the entry's kind.
DPCHECK_LANE Source term(Kind k, const E& m, const E& v, E& out) {
  if (k == Kind::zero) {
    out = {splat(0), splat(0)};
    return Source::zero;
  }
  if (k == Kind::one) {
    out = v;
    return Source::input;
  }
  out = product(m, v);
  return Source::product;
}
DPCHECK_LANE Source accumulate(E& acc, Source sa, const E& t, Source st, I& events, I& open) {
  if (sa == Source::zero && st == Source::zero) {
    events -= I{} - 1;  // 0 + 0 in every lane
    return Source::zero;
  }
  if (st == Source::zero) {  // acc + 0: acc, but 0 + 0 in the lanes where acc is a known zero
    events -= known_zero(acc);
    return sa;
  }
  if (sa == Source::zero) {
    events -= known_zero(t);
    acc = t;
    return st;
  }
  acc = sum(acc, t, events, open);
  return Source::sum;
}

/// A row r = (m0 v0 + m1 v1) + m2 v2 by the identities where the entries allow, then held to
/// [kLow, kHigh] for the products that read it (as far as its source leaves that open).
DPCHECK_LANE E row(const E* m, const Kind* k, const E (&v)[3], I& events, I& open) {
  E acc, t;
  Source sa = term(k[0], m[0], v[0], acc);
#pragma GCC unroll 2
  for (int c = 1; c < 3; ++c) {
    const Source st = term(k[c], m[c], v[c], t);
    sa = accumulate(acc, sa, t, st, events, open);
  }
  if (sa == Source::product) in_range(acc, open);
  if (sa == Source::sum) open |= ~((mag(acc.f) + acc.r) < kHigh);
  return acc;
}

/// W lanes' events (small counts) and open marks added to the elements' bytes.
DPCHECK_LANE void mark(std::uint8_t* events, std::uint8_t* open, const Block& b, I ev, I op) {
  if (b.whole()) {
    // Each 64-bit lane narrowed to its byte (an element has at most a few events, and open
    // marks are 0 or 1).
    Bytes e, o;
    std::memcpy(&e, events + b.at, W);
    e += __builtin_convertvector(ev, Bytes);
    std::memcpy(events + b.at, &e, W);
    std::memcpy(&o, open + b.at, W);
    o |= __builtin_convertvector(op & 1, Bytes);
    std::memcpy(open + b.at, &o, W);
    return;
  }
  for (int l = 0; l < b.lanes(); ++l) {
    const std::size_t i = b.at + static_cast<std::size_t>(l);
    events[i] = static_cast<std::uint8_t>(events[i] + ev[l]);
    open[i] |= op[l] != 0 ? 1 : 0;
  }
}

template <bool each>
DPCHECK_KERNEL void matvec(const Mat3d* m, const Vec3d* in, std::size_t n, const Enclosures& out) {
  // One matrix: its entries enclosed once, with their kinds (row-major).
  E one[9];
  Kind kinds[9];
  I one_open = I{};
  for (int k = 0; k < 9; ++k) {
    const std::uint64_t w = m[0](k / 3, k % 3).bits();
    one[k] = from_words(U{} + w, one_open);
    kinds[k] = each ? Kind::general : kind_of(w);
  }
  for (std::size_t at = 0; at < n; at += W) {
    const Block b{at, n};
    I events = I{}, open = each ? I{} : one_open;
    U w[3];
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

DPCHECK_KERNEL void unit(const Enclosures& v, std::size_t n, bool as_coded) {
  for (std::size_t at = 0; at < n; at += W) {
    const Block b{at, n};
    I events = I{}, open = I{};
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
DPCHECK_LANE E dot(const E (&u)[3], const E (&v)[3], I& events, I& open) {
  const E s = sum(product(u[0], v[0]), product(u[1], v[1]), events, open);
  return sum(s, product(u[2], v[2]), events, open);
}

/// Lanes where H > t is known (above) and where H <= t is known (below), t a long word enclosed
/// as tt. The comparison's own roundings: the difference fh - ft errs by at most 2^-53 (|fh| +
/// |ft|), and the sum of radii by a few 2^-53 of itself; 2^-50 of each covers them.
DPCHECK_LANE void compare(const E& h, const E& tt, I& above, I& below) {
  const D diff = h.f - tt.f;
  const D slack = (h.r + tt.r) * (1 + 0x1p-50) + 0x1p-50 * (mag(h.f) + mag(tt.f));
  above = diff > slack;
  below = -diff > slack;
}

DPCHECK_LANE E splat_word(hfp64 t, I& open) {
  const std::uint64_t w = t.bits();
  return from_words(U{} + w, open);
}

/// Decisions of a block stored, with the lane counts.
/// A block's decisions stored (0 where open); returns how many of its lanes are open.
DPCHECK_LANE int decisions(std::uint8_t* out, const Block& b, I accept, I open) {
  if (b.whole()) {
    const Bytes d = __builtin_convertvector(accept & ~open & 1, Bytes);
    const Bytes o = __builtin_convertvector(open & 1, Bytes);
    std::memcpy(out + b.at, &d, W);
    std::uint64_t bits = 0;
    std::memcpy(&bits, &o, W);
    return std::popcount(bits);
  }
  int opened = 0;
  for (int l = 0; l < b.lanes(); ++l) {
    out[b.at + static_cast<std::size_t>(l)] = accept[l] != 0 && open[l] == 0 ? 1 : 0;
    opened += open[l] != 0 ? 1 : 0;
  }
  return opened;
}

/// The lanes' tally (Counts), once a call.
void count(std::size_t n, std::size_t opened) {
  counts().long_open += opened;
  counts().long_settled += n - opened;
}

DPCHECK_KERNEL void dot_test(const Enclosures& u, const Enclosures& v, hfp64 t, std::uint8_t* out,
                             std::size_t n, std::uint8_t* ev_out, std::uint8_t* open_out) {
  I t_open = I{};
  const E tt = splat_word(t, t_open);
  std::size_t opened = 0;
  for (std::size_t at = 0; at < n; at += W) {
    const Block b{at, n};
    I events = I{}, open = t_open;
    E a[3], c[3];
    load(u, b, a);
    load(v, b, c);
    const E d = dot(a, c, events, open);
    I above, below;
    compare(d, tt, above, below);
    open |= ~(above | below);
    opened += static_cast<std::size_t>(decisions(out, b, above, open));
    mark(ev_out, open_out, b, events, open);
  }
  count(n, opened);
}

DPCHECK_KERNEL void cross_test(const Enclosures& u, const Enclosures& v, hfp64 sin_tol,
                               std::uint8_t* out, std::size_t n, std::uint8_t* ev_out,
                               std::uint8_t* open_out, bool as_coded) {
  I t_open = I{};
  const E tt = splat_word(sin_tol, t_open);
  const E zero = {splat(0), splat(0)};
  std::size_t opened = 0;
  for (std::size_t at = 0; at < n; at += W) {
    const Block b{at, n};
    I events = I{}, open = t_open;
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
    I above, below;
    compare(sine, tt, above, below);  // sine < tol: below; sine >= tol: above
    open |= ~(above | below);
    // && : the dot product only where the sine passed, its events and open marks with it.
    I dot_events = I{}, dot_open = I{};
    const E d = dot(a, c, dot_events, dot_open);
    I positive, not_positive;
    compare(d, zero, positive, not_positive);
    dot_open |= ~(positive | not_positive);
    events += dot_events & below;
    open |= dot_open & below;
    opened += static_cast<std::size_t>(decisions(out, b, below & positive, open));
    mark(ev_out, open_out, b, events, open);
  }
  count(n, opened);
}

#undef DPCHECK_LANE
#undef DPCHECK_KERNEL
