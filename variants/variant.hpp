#pragma once
// The one interface every variant is seen through: a table of function pointers per
// scalar type, so the CLI, properties and reports iterate over a registry instead of
// naming variants. make_entry<V>() instantiates a variant struct for every scalar.
#include <algorithm>
#include <cmath>
#include <string_view>
#include <tuple>

#include "variants/types.hpp"

namespace dpcheck::variants {

/// The memo's four roles (Entry::role). Code that treats a variant by what it is asks its
/// role, never its name: a test-only mutant carries the role of the production variant it
/// is a broken copy of, and a user-added variant has a role of its own that none of these
/// matches (properties/props_common.hpp states the rule for the properties).
namespace role {
inline constexpr std::string_view approx_dp = "approx_dp";
inline constexpr std::string_view exact_dp = "exact_dp";
inline constexpr std::string_view unitized = "unitized_endpoints";
inline constexpr std::string_view cross = "cross_product";
}  // namespace role

/// Everything a variant computes, in one scalar type T.
template <class T>
struct Ops {
  /// The DP matrix the variant uses for nonorthogonality angle delta.
  Mat3<T> (*dp)(const T& delta);
  /// A measured vector as the LOS test sees it after rotation through dp.
  Vec3<T> (*endpoint)(const Mat3<T>& dp, const Vec3<T>& v);
  /// The LOS-rate quantity from the end points: cos ρ or sin ρ (see Entry::kind).
  T (*los_value)(const Vec3<T>& u, const Vec3<T>& v);
  /// The flight-software accept decision for the end points.
  bool (*accepts)(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th);
  /// The unitized alignment vector (aberration correction), memo section 2.1.
  Vec3<T> (*alignment)(const Mat3<T>& dp, const Vec3<T>& v);
};

/// A registered variant: its identity and its instantiations in every scalar type.
struct Entry {
  std::string_view name;
  /// The production variant whose requirements this entry must meet: its own name, or,
  /// for a test-only mutant, the variant it is a broken copy of.
  std::string_view role;
  std::string_view summary;
  LosKind kind;
  int first_sample;  ///< 0-based index of U in the 21-sample pass
  int last_sample;   ///< 0-based index of V in the 21-sample pass
  /// The arithmetic plan it is judged in by default (verify/plan.hpp): the HAL/S
  /// precision its code declares. Production variants: "SCALAR" (assumption A-PLAN).
  std::string_view plan;
  std::tuple<Ops<float>, Ops<double>, Ops<long double>, Ops<Mp>, Ops<hfp32>, Ops<hfp64>>
      ops_by_scalar;

  template <class T>
  const Ops<T>& ops() const {
    return std::get<Ops<T>>(ops_by_scalar);
  }
};

template <class V, class T>
Ops<T> make_ops() {
  return Ops<T>{&V::template dp<T>, &V::template endpoint<T>, &V::template los_value<T>,
                &V::template accepts<T>, &V::template alignment<T>};
}

template <class V>
constexpr std::string_view plan_of() {
  if constexpr (requires { V::plan; })
    return V::plan;
  else
    return "SCALAR";
}

template <class V>
constexpr std::string_view role_of() {
  if constexpr (requires { V::role; })
    return V::role;
  else
    return V::name;
}

/// Instantiates variant struct V (static members name, summary, kind, dp, endpoint,
/// los_value, accepts, alignment, first_sample, last_sample; optional role and plan) for every
/// scalar type.
template <class V>
Entry make_entry() {
  return Entry{V::name,
               role_of<V>(),
               V::summary,
               V::kind,
               V::first_sample,
               V::last_sample,
               plan_of<V>(),
               {make_ops<V, float>(), make_ops<V, double>(), make_ops<V, long double>(),
                make_ops<V, Mp>(), make_ops<V, hfp32>(), make_ops<V, hfp64>()}};
}

/// One end-point pair run through a variant: what the LOS test saw and decided.
template <class T>
struct PairOutcome {
  Vec3<T> u;  ///< end point U after the variant's rotation (and unitization, if any)
  Vec3<T> v;
  T los_value;  ///< cos ρ or sin ρ as computed
  T angle;      ///< ρ the variant infers: acos or asin of los_value, clamped to [-1, 1]
  bool accepted;
};

/// Runs measured nav-base vectors u, v (before the DP matrix) through a variant.
template <class T>
PairOutcome<T> run_pair(const Entry& e, const T& delta, const Vec3<T>& u, const Vec3<T>& v,
                        const Thresholds<T>& th) {
  using std::acos;
  using std::asin;
  const Ops<T>& o = e.ops<T>();
  const Mat3<T> m = o.dp(delta);
  PairOutcome<T> r{o.endpoint(m, u), o.endpoint(m, v), T(0), T(0), false};
  r.los_value = o.los_value(r.u, r.v);
  // A cosine above 1 is the memo's anomaly; the angle it implies is clamped, not NaN.
  const T clamped = std::clamp(r.los_value, T(-1), T(1));
  r.angle = e.kind == LosKind::cosine ? T(acos(clamped)) : T(asin(clamped));
  r.accepted = o.accepts(r.u, r.v, th);
  return r;
}

}  // namespace dpcheck::variants
