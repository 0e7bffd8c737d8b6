#pragma once
// The one interface every variant is seen through: a table of function pointers per
// scalar type, so the CLI, properties and reports iterate over a registry instead of
// naming variants. make_entry<V>() instantiates a variant struct for every scalar.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string_view>
#include <tuple>

#include "variants/types.hpp"

namespace dpcheck::variants {

/// What a variant is, read from its type: the matrix form, the end-point treatment and the
/// LOS test it is assembled from (variants/building_blocks.hpp). Code that treats a variant
/// by what it is asks these, never its name: a test-only mutant declares the production
/// variant it impersonates and carries that variant's traits; a variant built from pieces
/// dpcheck does not know has MatrixForm::other or EndpointForm::other.
enum class MatrixForm { small_angle, exact, other };
enum class EndpointForm { raw, unitized, other };
struct Traits {
  MatrixForm matrix;
  EndpointForm endpoints;
  LosKind test;
  friend constexpr bool operator==(const Traits&, const Traits&) = default;
};

/// The memo's four designs, each one combination of traits, and generic for every other
/// combination (for example the exact matrix with unitized end points): the budgets derived
/// for the memo's designs are not claimed for it, and it gets the generic checks.
enum class Design { approx_dp, exact_dp, unitized_endpoints, cross_product, generic };

constexpr Design design_of(const Traits& t) {
  using M = MatrixForm;
  using E = EndpointForm;
  if (t == Traits{M::small_angle, E::raw, LosKind::cosine}) return Design::approx_dp;
  if (t == Traits{M::exact, E::raw, LosKind::cosine}) return Design::exact_dp;
  if (t == Traits{M::small_angle, E::unitized, LosKind::cosine}) return Design::unitized_endpoints;
  if (t == Traits{M::small_angle, E::raw, LosKind::sine}) return Design::cross_product;
  return Design::generic;
}

constexpr std::string_view to_string(Design d) {
  switch (d) {
    case Design::approx_dp:
      return "approx_dp";
    case Design::exact_dp:
      return "exact_dp";
    case Design::unitized_endpoints:
      return "unitized_endpoints";
    case Design::cross_product:
      return "cross_product";
    case Design::generic:
      break;
  }
  return "generic";
}

/// Everything a variant computes, in one scalar type T.
template <class T>
struct Ops {
  /// The DP matrix the variant uses for nonorthogonality angle delta.
  Mat3<T> (*dp)(const T& delta);
  /// A measured vector as the LOS test sees it after rotation through dp.
  Vec3<T> (*endpoint)(const Mat3<T>& dp, const Vec3<T>& v);
  /// The LOS-rate quantity from the end points: cos ρ or sin ρ (see Entry::kind()).
  T (*los_value)(const Vec3<T>& u, const Vec3<T>& v);
  /// The flight-software accept decision for the end points.
  bool (*accepts)(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th);
  /// The unitized alignment vector (aberration correction), memo section 2.1.
  Vec3<T> (*alignment)(const Mat3<T>& dp, const Vec3<T>& v);
  /// The accept decisions for measured pairs at once: out[i] = accepts(endpoint(m, u[i]),
  /// endpoint(m, v[i]), th) for i < out.size(), m the one matrix of dp for every pair, or
  /// dp[i] when dp holds one a pair (the Monte Carlo's chains, one a trial); with that loop's
  /// events and its program interrupt at the same pair (decisions before it stored). A
  /// variant assembled from pieces with batched forms gets them
  /// (variants/building_blocks.hpp); any other, the loop.
  void (*decide)(std::span<const Mat3<T>> dp, std::span<const Vec3<T>> u,
                 std::span<const Vec3<T>> v, const Thresholds<T>& th, std::span<std::uint8_t> out);
};

/// Ops::decide's arguments checked: pairs for every decision, and one matrix or one a pair.
template <class T>
void check_decide(std::span<const Mat3<T>> dp, std::size_t u, std::size_t v, std::size_t n) {
  if (u < n || v < n) throw std::invalid_argument("decide: fewer pairs than decisions asked for");
  if (dp.size() != 1 && dp.size() < n)
    throw std::invalid_argument("decide: give one matrix, or one for each pair");
}

/// Pair i's matrix in Ops::decide: the one matrix, or its own.
template <class T>
const Mat3<T>& matrix_of(std::span<const Mat3<T>> dp, std::size_t i) {
  return dp.size() == 1 ? dp[0] : dp[i];
}

/// Ops::decide as the loop over pairs: the definition every batched form is held to.
template <class V, class T>
void decide_pairs(std::span<const Mat3<T>> dp, std::span<const Vec3<T>> u,
                  std::span<const Vec3<T>> v, const Thresholds<T>& th,
                  std::span<std::uint8_t> out) {
  check_decide(dp, u.size(), v.size(), out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Mat3<T>& m = matrix_of(dp, i);
    out[i] = V::template accepts<T>(V::template endpoint<T>(m, u[i]),
                                    V::template endpoint<T>(m, v[i]), th)
                 ? 1
                 : 0;
  }
}

template <class L>
struct OpsTupleOf;
template <class... T>
struct OpsTupleOf<TypeList<T...>> {
  using type = std::tuple<Ops<T>...>;
};
/// One Ops per type of list L.
template <class L>
using OpsTuple = typename OpsTupleOf<L>::type;

/// A registered variant: its identity and its instantiations in every scalar type.
struct Entry {
  std::string_view name;
  /// The production variant whose requirements this entry must meet: its own name, or,
  /// for a test-only mutant, the variant it is a broken copy of. A label for readers and
  /// shard identity; what the entry is comes from traits.
  std::string_view role;
  std::string_view summary;
  Traits traits;
  int first_sample;  ///< 0-based index of U in the 21-sample pass
  int last_sample;   ///< 0-based index of V in the 21-sample pass
  /// The arithmetic plan it is judged in by default (verify/plan.hpp): the HAL/S
  /// precision its code declares. Production variants: "SCALAR" (assumption A-PLAN).
  std::string_view plan;
  OpsTuple<ScalarTypes> ops_by_scalar;

  /// The memo design its traits make it, or Design::generic.
  constexpr Design design() const { return design_of(traits); }
  /// The LOS test's quantity, cos ρ or sin ρ: a trait like the others.
  constexpr LosKind kind() const { return traits.test; }

  template <class T>
  const Ops<T>& ops() const {
    return std::get<Ops<T>>(ops_by_scalar);
  }
};

/// A variant's Ops::decide: its own (V::decide<V, T>, which an assembled variant has), else
/// the loop over pairs.
template <class V, class T>
constexpr auto decide_of() {
  if constexpr (requires { &V::template decide<V, T>; })
    return &V::template decide<V, T>;
  else
    return &decide_pairs<V, T>;
}

template <class V, class T>
Ops<T> make_ops() {
  return Ops<T>{&V::template dp<T>,      &V::template endpoint<T>,  &V::template los_value<T>,
                &V::template accepts<T>, &V::template alignment<T>, decide_of<V, T>()};
}

template <class V, class... T>
std::tuple<Ops<T>...> make_all_ops(TypeList<T...>) {
  return {make_ops<V, T>()...};
}

template <class V>
constexpr std::string_view plan_of() {
  if constexpr (requires { V::plan; })
    return V::plan;
  else
    return "SCALAR";
}

/// A variant's traits: those of the production variant it impersonates (a mutant), else
/// the ones its building blocks declare, else none known (MatrixForm/EndpointForm::other).
template <class V>
constexpr Traits traits_of() {
  if constexpr (requires { typename V::impersonates; }) {
    static_assert(V::impersonates::kind == V::kind, "a mutant keeps the LOS kind it copies");
    return traits_of<typename V::impersonates>();
  } else if constexpr (requires { V::traits; }) {
    return V::traits;
  } else {
    return Traits{MatrixForm::other, EndpointForm::other, V::kind};
  }
}

template <class V>
constexpr std::string_view role_of() {
  if constexpr (requires { typename V::impersonates; })
    return V::impersonates::name;
  else
    return V::name;
}

/// Instantiates variant struct V (static members name, summary, kind, dp, endpoint,
/// los_value, accepts, alignment, first_sample, last_sample; optional traits, plan and, for a
/// mutant, the type it impersonates) for every scalar type.
template <class V>
Entry make_entry() {
  static_assert(traits_of<V>().test == V::kind, "a variant's LOS trait is the test it runs");
  return Entry{V::name,         role_of<V>(),   V::summary,   traits_of<V>(),
               V::first_sample, V::last_sample, plan_of<V>(), make_all_ops<V>(ScalarTypes{})};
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
  r.angle = e.kind() == LosKind::cosine ? T(acos(clamped)) : T(asin(clamped));
  r.accepted = o.accepts(r.u, r.v, th);
  return r;
}

}  // namespace dpcheck::variants
