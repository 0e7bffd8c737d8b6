#include "properties/generators.hpp"

#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/trackers.hpp"

namespace dpcheck::properties::gen {

namespace {

// Geometry is computed in long double and rounded once to double: the case is whatever
// double it lands on (the oracle judges those exact values), so the generator needs only
// enough precision to land near the intended geometry (straddle offsets go down to 1e-12
// relative, far above long double's 5e-20).
using L = long double;
constexpr L kPi = std::numbers::pi_v<L>;
constexpr std::uint64_t kFractionSteps = std::uint64_t{1} << 52;

/// Uniform in [0, 1] on a 2^-52 grid; shrinks toward 0.
L fraction() { return static_cast<L>(*uniform_index(kFractionSteps + 1)) / kFractionSteps; }

/// Log-uniform in [lo, hi]; shrinks toward hi.
L log_uniform(L lo, L hi) { return hi * std::pow(lo / hi, fraction()); }

/// false/true with equal odds; shrinks toward false.
bool coin() { return *uniform_index(2) == 1; }

L sign() { return coin() ? L(-1) : L(1); }

/// A class index drawn with the given weights; shrinks toward the first class with weight.
template <std::size_t N>
int pick(const std::array<int, N>& weights) {
  const int total = std::accumulate(weights.begin(), weights.end(), 0);
  if (total <= 0) throw std::invalid_argument("generator weights must not all be zero");
  auto k = static_cast<int>(*uniform_index(static_cast<std::uint64_t>(total)));
  for (std::size_t i = 0; i < N; ++i) {
    if (k < weights[i]) return static_cast<int>(i);
    k -= weights[i];
  }
  return static_cast<int>(N - 1);
}

struct V3 {
  L x, y, z;
};

V3 scale(const V3& a, L s) { return {a.x * s, a.y * s, a.z * s}; }
V3 add(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 unit(const V3& a) { return scale(a, 1 / std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z)); }

V3 from_elevation(L elevation, L azimuth) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

L azimuth() { return 2 * kPi * fraction(); }

V3 vector_in(VectorRegion r) {
  switch (r) {
    case VectorRegion::axis: {
      const auto k = *uniform_index(6);
      V3 v{0, 0, 0};
      const L s = (k % 2 == 0) ? L(1) : L(-1);
      (k / 2 == 0 ? v.x : k / 2 == 1 ? v.y : v.z) = s;
      return v;
    }
    case VectorRegion::plane: {
      const L a = azimuth();
      return {std::cos(a), std::sin(a), 0};
    }
    case VectorRegion::pole: {
      const L colatitude = log_uniform(1e-9L, 1e-1L);
      const L s = sign();
      return from_elevation(s * (kPi / 2 - colatitude), azimuth());
    }
    case VectorRegion::ring45: {
      const L jitter = sign() * log_uniform(1e-9L, 1e-1L);
      const L s = sign();
      return from_elevation(s * (kPi / 4 + jitter), azimuth());
    }
    case VectorRegion::near_plane: {
      const L elevation = sign() * log_uniform(1e-12L, 1e-1L);
      return from_elevation(elevation, azimuth());
    }
    case VectorRegion::uniform:
      break;
  }
  const L z = sign() * fraction();
  const L a = azimuth();
  const L rxy = std::sqrt((1 - z) * (1 + z));
  return {rxy * std::cos(a), rxy * std::sin(a), z};
}

std::array<double, 3> rounded(const V3& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}

/// acos(t) from the complement 1 − t, which the subtraction keeps exact near t = 1.
L acos_from_complement(L one_minus_t) { return 2 * std::asin(std::sqrt(one_minus_t / 2)); }

/// The separation angle; δ and t (TOL12, as double) set the straddled limits.
L separation_angle(Separation s, double delta, double t, const Domain& domain) {
  const L d = delta, d2 = d * d, one_minus_t = L(1) - L(t);
  auto straddle = [&](L centre) {
    const L offset = std::pow(L(10), -(L(0.5) + L(11.5) * fraction()));
    return centre * (1 + sign() * offset);
  };
  switch (s) {
    case Separation::zero:
      return 0;
    case Separation::near_parallel:
      return log_uniform(1e-9L, 1e-1L);
    case Separation::straddle_tol:
      return straddle(acos_from_complement(one_minus_t));
    case Separation::straddle_eq5:
      return straddle(acos_from_complement((one_minus_t + d2) / (1 + d2)));
    case Separation::straddle_eq3:
      return straddle(std::atan(std::fabs(d) * std::sqrt(2 + d2)));
    case Separation::antiparallel: {
      if (*uniform_index(8) == 0) return kPi;
      return kPi - log_uniform(1e-9L, 1e-1L);
    }
    case Separation::straddle_domain_edge: {
      const double edge = domain.tol12_min > -1 && domain.tol12_min < 1 ? domain.tol12_min : t;
      return straddle(acos_from_complement(L(1) - L(edge)));
    }
    case Separation::wide:
      break;
  }
  // acos of a uniform z: the angle to a uniformly random direction.
  return std::acos(sign() * fraction());
}

/// U and V at angle alpha in the given orientation; region gets the orientation's tag.
std::pair<V3, V3> pair_at(Orientation o, L alpha, std::string& region) {
  region = std::string(name(o));
  switch (o) {
    case Orientation::in_plane: {
      const L a = azimuth(), turn = sign() * alpha;
      return {{std::cos(a), std::sin(a), 0}, {std::cos(a + turn), std::sin(a + turn), 0}};
    }
    case Orientation::mirror: {
      const L a = azimuth(), half = alpha / 2;
      const V3 u = from_elevation(half, a);
      return {u, {u.x, u.y, -u.z}};
    }
    case Orientation::pole_straddle: {
      const L a = azimuth(), half = alpha / 2, pole = sign();
      const V3 u{std::sin(half) * std::cos(a), std::sin(half) * std::sin(a), pole * std::cos(half)};
      return {u, {-u.x, -u.y, u.z}};
    }
    case Orientation::sphere:
      break;
  }
  return {};  // sphere pairs are built by the caller, which knows U's region
}

}  // namespace

std::string_view name(Separation s) {
  switch (s) {
    case Separation::zero:
      return "zero";
    case Separation::near_parallel:
      return "near-parallel";
    case Separation::straddle_tol:
      return "straddle-tol12";
    case Separation::straddle_eq5:
      return "straddle-eq5";
    case Separation::straddle_eq3:
      return "straddle-eq3";
    case Separation::antiparallel:
      return "antiparallel";
    case Separation::wide:
      return "wide";
    case Separation::straddle_domain_edge:
      return "straddle-domain-edge";
  }
  return "?";
}

std::string_view name(Orientation o) {
  switch (o) {
    case Orientation::in_plane:
      return "in-plane";
    case Orientation::mirror:
      return "mirror";
    case Orientation::pole_straddle:
      return "pole-straddle";
    case Orientation::sphere:
      return "sphere";
  }
  return "?";
}

std::string_view name(VectorRegion r) {
  switch (r) {
    case VectorRegion::axis:
      return "axis";
    case VectorRegion::plane:
      return "plane";
    case VectorRegion::pole:
      return "pole";
    case VectorRegion::ring45:
      return "ring45";
    case VectorRegion::near_plane:
      return "near-plane";
    case VectorRegion::uniform:
      return "uniform";
  }
  return "?";
}

std::string_view name(DeltaClass d) {
  switch (d) {
    case DeltaClass::max:
      return "delta-max";
    case DeltaClass::zero:
      return "delta-zero";
    case DeltaClass::log_uniform:
      return "delta-log";
  }
  return "?";
}

double tol12_from_lambda(double lambda_deg_s) {
  const L theta = L(lambda_deg_s) * L(kIntervalS) * kPi / 180;
  return static_cast<double>(std::cos(theta));
}

rc::Gen<std::uint64_t> uniform_index(std::uint64_t n) {
  return rc::Gen<std::uint64_t>([n](const rc::Random& random, int) {
    const std::uint64_t x = rc::Random(random).next() % n;
    return rc::shrinkable::shrinkRecur(
        x, [](std::uint64_t v) { return rc::shrink::towards<std::uint64_t>(v, 0); });
  });
}

rc::Gen<std::array<double, 3>> uniform_unit_vector() { return unit_vector(VectorRegion::uniform); }

rc::Gen<std::array<double, 3>> unit_vector(VectorRegion r) {
  return rc::gen::exec([r] { return rounded(vector_in(r)); });
}

rc::Gen<PassCase> pass_case(const Weights& w, const Domain& domain) {
  return rc::gen::exec([w, domain] {
    PassCase c;
    const auto dclass = static_cast<DeltaClass>(pick(w.delta));
    switch (dclass) {
      case DeltaClass::max:
        c.delta = static_cast<double>(sign() * L(kDeltaMax));
        break;
      case DeltaClass::zero:
        c.delta = 0;
        break;
      case DeltaClass::log_uniform:
        c.delta = static_cast<double>(sign() * log_uniform(L(kDeltaMax) * 1e-9L, L(kDeltaMax)));
        break;
    }
    switch (static_cast<TolClass>(pick(w.tol))) {
      case TolClass::sts1:
        c.tol12 = tol12_from_lambda(kSts1LambdaDegS);
        break;
      case TolClass::edge:
        c.tol12 = tol12_from_lambda(coin() ? 0.5 : 0.005);
        break;
      case TolClass::log_uniform:
        c.tol12 = tol12_from_lambda(static_cast<double>(log_uniform(0.005L, 0.5L)));
        break;
    }
    const auto sep = static_cast<Separation>(pick(w.separation));
    const L alpha = separation_angle(sep, c.delta, c.tol12, domain);
    const auto orient = static_cast<Orientation>(pick(w.orientation));
    std::string where;
    std::pair<V3, V3> uv;
    if (orient == Orientation::sphere) {
      const auto r = static_cast<VectorRegion>(pick(w.vector_region));
      const V3 u = vector_in(r);
      // An orthonormal tangent basis at U from the axis least aligned with it.
      const V3 axis = std::fabs(u.x) <= std::fabs(u.y) && std::fabs(u.x) <= std::fabs(u.z)
                          ? V3{1, 0, 0}
                          : (std::fabs(u.y) <= std::fabs(u.z) ? V3{0, 1, 0} : V3{0, 0, 1});
      const V3 e1 = unit(cross(axis, u));
      const V3 e2 = cross(u, e1);
      const L psi = azimuth();
      const V3 t = add(scale(e1, std::cos(psi)), scale(e2, std::sin(psi)));
      uv = {u, add(scale(u, std::cos(alpha)), scale(t, std::sin(alpha)))};
      where = std::string(name(orient)) + ":" + std::string(name(r));
    } else {
      uv = pair_at(orient, alpha, where);
    }
    c.u = rounded(uv.first);
    c.v = rounded(uv.second);
    // V = U exactly for a zero separation, whatever rounding did to the formula.
    if (sep == Separation::zero) c.v = c.u;
    c.region = std::string(name(sep)) + "/" + where + "/" + std::string(name(dclass));
    return c;
  });
}

std::string_view name(GimbalClass g) {
  switch (g) {
    case GimbalClass::null:
      return "gimbals-null";
    case GimbalClass::uniform:
      return "gimbals-uniform";
    case GimbalClass::lock_pitch:
      return "lock-pitch";
    case GimbalClass::lock_inner:
      return "lock-inner-roll";
    case GimbalClass::quadrant:
      return "outer-roll-quadrant";
    case GimbalClass::wrapped:
      return "wrapped";
  }
  return "?";
}

namespace {

L uniform_angle() { return kPi * (2 * fraction() - 1); }

/// Near null as flight holds it: exactly 0 or +- log-uniform [1e-9, 1e-2] rad.
L inner_roll_near_null() { return coin() ? sign() * log_uniform(1e-9L, 1e-2L) : L(0); }

/// +-pi/2 +- a log-uniform offset: a gimbal-lock neighbourhood.
L near_lock() { return sign() * (kPi / 2 + sign() * log_uniform(1e-9L, 1e-1L)); }

std::array<double, 4> gimbals_in(GimbalClass g) {
  std::array<L, 4> a{0, 0, 0, 0};
  switch (g) {
    case GimbalClass::null:
      break;
    case GimbalClass::uniform:
      a = {uniform_angle(), uniform_angle(), inner_roll_near_null(), uniform_angle()};
      break;
    case GimbalClass::lock_pitch:
      a = {uniform_angle(), near_lock(), inner_roll_near_null(), uniform_angle()};
      break;
    case GimbalClass::lock_inner:
      a = {uniform_angle(), uniform_angle(), near_lock(), uniform_angle()};
      break;
    case GimbalClass::quadrant:
      a = {kPi / 2 * static_cast<L>(*uniform_index(4)), uniform_angle(), inner_roll_near_null(),
           uniform_angle()};
      break;
    case GimbalClass::wrapped: {
      auto wrap = [] { return 2 * kPi * (static_cast<L>(*uniform_index(2001)) - 1000); };
      a = {uniform_angle() + wrap(), uniform_angle() + wrap(), inner_roll_near_null() + wrap(),
           uniform_angle() + wrap()};
      break;
    }
  }
  return {static_cast<double>(a[0]), static_cast<double>(a[1]), static_cast<double>(a[2]),
          static_cast<double>(a[3])};
}

}  // namespace

rc::Gen<PassCase> flight_case(const FlightWeights& w, const Domain& domain) {
  return rc::gen::exec([w, domain] {
    // δ and TOL12 exactly as pass_case draws them (same classes, same weights).
    PassCase c = *pass_case(w.pass, domain);
    const auto gclass = static_cast<GimbalClass>(pick(w.gimbals));
    c.gimbals = gimbals_in(gclass);
    const geometry::Tracker tracker =
        coin() ? geometry::Tracker::minus_z : geometry::Tracker::minus_y;
    const geometry::TrackerFrame f = geometry::frame(tracker);
    const V3 b{f.boresight[0], f.boresight[1], f.boresight[2]};
    const V3 h{f.h[0], f.h[1], f.h[2]}, v{f.v[0], f.v[1], f.v[2]};
    // U anywhere in the field (tangent-plane coordinates), or on the boresight.
    const bool centre = *uniform_index(4) == 0;
    const L fh = centre ? 0 : geometry::kHalfFieldRad * (2 * fraction() - 1);
    const L fv = centre ? 0 : geometry::kHalfFieldRad * (2 * fraction() - 1);
    const V3 u = unit(add(b, add(scale(h, std::tan(fh)), scale(v, std::tan(fv)))));
    const auto sep = static_cast<Separation>(pick(w.pass.separation));
    const L alpha = separation_angle(sep, c.delta, c.tol12, domain);
    // V at angle alpha from U along a random direction of the tangent plane at U.
    const V3 e1 = unit(cross(v, u));
    const V3 e2 = cross(u, e1);
    const L psi = azimuth();
    const V3 t = add(scale(e1, std::cos(psi)), scale(e2, std::sin(psi)));
    c.u = rounded(u);
    c.v = rounded(add(scale(u, std::cos(alpha)), scale(t, std::sin(alpha))));
    if (sep == Separation::zero) c.v = c.u;
    const std::string dclass = c.region.substr(c.region.rfind('/') + 1);
    c.region = std::string(name(sep)) + "/" + std::string(geometry::name(tracker)) + ":" +
               std::string(name(gclass)) + "/" + dclass;
    return c;
  });
}

}  // namespace dpcheck::properties::gen
