#include "properties/truth.hpp"

#include <arb.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <ios>
#include <mutex>
#include <unordered_map>

#include "oracle/ball.hpp"
#include "oracle/memo_equations.hpp"
#include "variants/decimal.hpp"

namespace dpcheck::properties::truth {

namespace {

namespace eq = oracle::eq;

template <std::size_t N>
using Key = std::array<std::uint64_t, N>;

template <std::size_t N>
struct KeyHash {
  std::size_t operator()(const Key<N>& k) const {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (std::uint64_t x : k) {
      h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      h *= 0x100000001b3ULL;
    }
    return static_cast<std::size_t>(h);
  }
};

/// A memo table of immutable truths, keyed by input bits.
template <std::size_t N, class V>
class Cache {
 public:
  template <class Make>
  std::shared_ptr<const V> get(const Key<N>& k, Make&& make) {
    {
      std::lock_guard lock(mutex_);
      if (auto it = map_.find(k); it != map_.end()) return it->second;
    }
    auto value = std::make_shared<const V>(make());
    std::lock_guard lock(mutex_);
    if (map_.size() >= kCacheLimit) map_.clear();
    return map_.emplace(k, std::move(value)).first->second;
  }

 private:
  std::mutex mutex_;
  std::unordered_map<Key<N>, std::shared_ptr<const V>, KeyHash<N>> map_;
};

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

/// Reads one quantity's enclosure: its midpoint rounded to nearest into Hi, and the first
/// quantity whose ball is not finite or wider than kProofRadius is recorded (the truth is
/// then not certified). A certified Hi is within radius + half an ulp of Hi (2^-269
/// relative, below 1e-80 for quantities of magnitude at most 4) of the exact value.
class Enclosure {
 public:
  explicit Enclosure(long bits) : bits_(bits) {}
  Hi operator()(const char* what, const oracle::Ball& b) {
    Hi h;
    arf_get_mpfr(h.backend().data(), arb_midref(b.get()), MPFR_RNDN);
    if (!note_.empty()) return h;
    if (!arb_is_finite(b.get())) {
      note_ = std::string(what) + ": no finite enclosure at " + std::to_string(bits_) + " bits";
      return h;
    }
    arf_t r, bound;
    arf_init(r);
    arf_init(bound);
    arf_set_mag(r, arb_radref(b.get()));
    arf_set_d(bound, kProofRadius);
    if (arf_cmp(r, bound) > 0)
      note_ = std::string(what) + ": enclosure radius " + ball_radius_text(r) + " at " +
              std::to_string(bits_) + " bits (needed <= 1e-60)";
    arf_clear(r);
    arf_clear(bound);
    return h;
  }
  bool ok() const { return note_.empty(); }
  const std::string& note() const { return note_; }

 private:
  static std::string ball_radius_text(const arf_t r) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", arf_get_d(r, ARF_RND_UP));
    return buf;
  }
  long bits_;
  std::string note_;
};

/// Evaluates a truth on balls at kProofBits, and once more at four times that when an
/// enclosure is too wide (a cancellation the first precision could not absorb); the
/// result of the last evaluation is kept, certified or not.
/// A truth of type Truth filled by fill(enclosure, truth) from balls at `bits`, certified
/// when every enclosure it read proves kProofRadius.
template <class Truth, class Fill>
Truth enclosed(long bits, Fill&& fill) {
  const oracle::BallPrecision working(bits);
  Enclosure e(bits);
  Truth t;
  fill(e, t);
  t.certified = e.ok();
  t.note = e.note();
  return t;
}

template <class Make>
auto proven(Make&& make) {
  auto t = make(kProofBits);
  if (!t.certified) t = make(4 * kProofBits);
  return t;
}

template <class R>
oracle::RVec3<R> vec(const std::array<double, 3>& a) {
  return {R(a[0]), R(a[1]), R(a[2])};
}

/// Every pair quantity in real type R.
template <class R>
struct PairIn {
  R delta, d2, t, one_minus_t, nu, nv, dot, xy, theta, cos_theta, sin_theta, theta_tol, sin_tol,
      theta_eq5, theta_max5;
};

template <class R>
PairIn<R> pair_in(const PassCase& c) {
  using std::sqrt;
  PairIn<R> p;
  const auto u = vec<R>(c.u), v = vec<R>(c.v);
  p.delta = R(c.delta);
  p.d2 = p.delta * p.delta;
  p.t = R(c.tol12);
  p.one_minus_t = R(1) - p.t;
  p.nu = oracle::norm(u);
  p.nv = oracle::norm(v);
  p.dot = oracle::dot(u, v);
  p.xy = u.x * v.x + u.y * v.y;
  p.theta = oracle::angle_between(u, v);
  p.cos_theta = p.dot / (p.nu * p.nv);
  p.sin_theta = oracle::norm(oracle::cross(u, v)) / (p.nu * p.nv);
  p.theta_tol = eq::acos_from_complement(p.one_minus_t);
  p.sin_tol = sqrt(p.one_minus_t * (R(1) + p.t));
  // 1 − t/(1+δ²) = (1 − t + δ²)/(1 + δ²); 1 − (t − δ²/2)/(1 + δ²/2) = (1 − t + δ²)/(1 + δ²/2).
  p.theta_eq5 = eq::acos_from_complement((p.one_minus_t + p.d2) / (R(1) + p.d2));
  p.theta_max5 = eq::acos_from_complement((p.one_minus_t + p.d2) / (R(1) + p.d2 / R(2)));
  return p;
}

template <class R>
struct DeltaIn {
  R delta, eq1, sphere_max, eq3, los_max;
};

template <class R>
DeltaIn<R> delta_in(double d) {
  using std::abs;
  using std::atan;
  using std::sqrt;
  DeltaIn<R> q;
  q.delta = R(d);
  q.eq1 = eq::eq1(q.delta);
  q.sphere_max = eq::direction_error_sphere_max(q.delta);
  q.eq3 = eq::eq3(q.delta);
  q.los_max = R(2) * atan(abs(q.delta) / sqrt(R(2)));
  return q;
}

template <class R>
struct VectorIn {
  oracle::RVec3<R> v, exact;
  R norm, approx_norm, direction_error;
};

template <class R>
VectorIn<R> vector_in(double d, const std::array<double, 3>& a) {
  using std::sqrt;
  VectorIn<R> q;
  const R delta(d);
  q.v = vec<R>(a);
  q.exact = eq::exact_dp(delta, q.v);
  q.norm = oracle::norm(q.v);
  q.approx_norm = sqrt(oracle::dot(q.v, q.v) + delta * delta * (q.v.x * q.v.x + q.v.y * q.v.y));
  q.direction_error = eq::direction_error(delta, q.v);
  return q;
}

Cache<8, PairTruth>& pair_cache() {
  static Cache<8, PairTruth> c;
  return c;
}
Cache<1, DeltaTruth>& delta_cache() {
  static Cache<1, DeltaTruth> c;
  return c;
}
Cache<4, VectorTruth>& vector_cache() {
  static Cache<4, VectorTruth> c;
  return c;
}

}  // namespace

PairTruth pair_at(const PassCase& c, long bits) {
  return enclosed<PairTruth>(bits, [&](Enclosure& e, PairTruth& t) {
    const auto a = pair_in<oracle::Ball>(c);
    t.theta = e("theta", a.theta);
    t.cos_theta = e("cos theta", a.cos_theta);
    t.sin_theta = e("sin theta", a.sin_theta);
    t.dot = e("U.V", a.dot);
    t.xy = e("U1V1+U2V2", a.xy);
    t.nu = e("|U|", a.nu);
    t.nv = e("|V|", a.nv);
    t.theta_tol = e("acos TOL12", a.theta_tol);
    t.sin_tol = e("sin acos TOL12", a.sin_tol);
    t.theta_eq5 = e("eq5 angle", a.theta_eq5);
    t.theta_max5 = e("max5 angle", a.theta_max5);
    t.delta = e("delta", a.delta);
    t.d2 = e("delta^2", a.d2);
    t.t = e("TOL12", a.t);
    t.one_minus_t = e("1 - TOL12", a.one_minus_t);
  });
}

std::shared_ptr<const PairTruth> pair(const PassCase& c) {
  const Key<8> k{bits(c.delta), bits(c.tol12), bits(c.u[0]), bits(c.u[1]),
                 bits(c.u[2]),  bits(c.v[0]),  bits(c.v[1]), bits(c.v[2])};
  return pair_cache().get(k, [&] { return proven([&](long b) { return pair_at(c, b); }); });
}

DeltaTruth delta_at(double d, long bits) {
  return enclosed<DeltaTruth>(bits, [&](Enclosure& e, DeltaTruth& t) {
    const auto a = delta_in<oracle::Ball>(d);
    t.eq1 = e("eq1", a.eq1);
    t.sphere_max = e("sphere max", a.sphere_max);
    t.eq3 = e("eq3", a.eq3);
    t.los_max = e("LOS max", a.los_max);
    t.delta = e("delta", a.delta);
  });
}

std::shared_ptr<const DeltaTruth> delta(double d) {
  return delta_cache().get(Key<1>{bits(d)},
                           [&] { return proven([&](long b) { return delta_at(d, b); }); });
}

VectorTruth vector_at(double d, const std::array<double, 3>& v, long bits) {
  return enclosed<VectorTruth>(bits, [&](Enclosure& e, VectorTruth& t) {
    const auto a = vector_in<oracle::Ball>(d, v);
    t.exact = {e("exact x", a.exact.x), e("exact y", a.exact.y), e("exact z", a.exact.z)};
    t.norm = e("|v|", a.norm);
    t.approx_norm = e("|approx v|", a.approx_norm);
    t.direction_error = e("direction error", a.direction_error);
    t.v = {e("v x", a.v.x), e("v y", a.v.y), e("v z", a.v.z)};
  });
}

std::shared_ptr<const VectorTruth> vector(double d, const std::array<double, 3>& v) {
  const Key<4> k{bits(d), bits(v[0]), bits(v[1]), bits(v[2])};
  return vector_cache().get(k, [&] { return proven([&](long b) { return vector_at(d, v, b); }); });
}

template <class T>
Hi widen(const T& x) {
  if constexpr (variants::is_hfp_v<T>) {
    const Hi f(static_cast<unsigned long long>(x.fraction()));  // <= 56 bits: exact
    return ldexp(x.negative() ? Hi(-f) : f, x.exp2());
  } else if constexpr (std::is_same_v<T, variants::Mp>) {
    // Mp carries ~168 bits: four doubles of 53 bits each hold it exactly (each step takes
    // the nearest double of the remainder, and the subtraction is exact in Mp).
    Hi sum(0);
    variants::Mp rest = x;
    for (int i = 0; i < 4 && rest != 0; ++i) {
      const double part = static_cast<double>(rest);
      if (!std::isfinite(part) || part == 0) break;
      sum += Hi(part);
      rest -= variants::Mp(part);
    }
    if (rest == 0) return sum;
    return Hi(x.str(0, std::ios_base::scientific));  // outside double's range: exact text
  } else {
    return Hi(x);
  }
}

template Hi widen<float>(const float&);
template Hi widen<double>(const double&);
template Hi widen<long double>(const long double&);
template Hi widen<variants::Mp>(const variants::Mp&);
template Hi widen<variants::hfp32>(const variants::hfp32&);
template Hi widen<variants::hfp64>(const variants::hfp64&);

HiVec widen(const std::array<double, 3>& v) { return {Hi(v[0]), Hi(v[1]), Hi(v[2])}; }

std::string str(const Hi& x, int digits) { return x.str(digits, std::ios_base::scientific); }

}  // namespace dpcheck::properties::truth
