#pragma once
// Shared pieces of the property themes (props_*.cpp).
//
// Applicability rule. Properties key on the variant's traits (Entry::traits, read from its
// type), never on its name: a test-only mutant carries the traits of the production variant
// it impersonates and is judged exactly like it. The memo's four designs are the trait
// combinations approx_dp, exact_dp, unitized_endpoints and cross_product (variants::Design).
// Any other combination, or a variant built from pieces dpcheck does not know, is
// Design::generic: dpcheck has derived no formulas for it, and it gets the generic
// properties only (P-NORM-UNIT on its alignment vectors, P-COS-LE-1 if its LOS test is a
// cosine, P-DIR-SPHERE, P-DECIDE-ORACLE, P-DECIDE-RULE, P-DEGRADATION, and in the flight
// geometry P-GEO-DECIDE-ORACLE), judged against the memo's goal for a fixed variant with the
// widest allowance any of the memo's fixes of its LOS kind needs.
#include <string>
#include <string_view>
#include <vector>

#include "properties/budgets.hpp"
#include "properties/property.hpp"
#include "properties/truth.hpp"

namespace dpcheck::properties::detail {

using variants::Design;

/// One of the memo's four designs (not Design::generic).
inline bool memo_design(const variants::Entry& e) { return e.design() != Design::generic; }
/// The memo's designs whose DP matrix is the small-angle form (all but exact_dp).
inline bool small_angle_design(const variants::Entry& e) {
  return memo_design(e) && e.traits.matrix == variants::MatrixForm::small_angle;
}
/// The memo's designs whose LOS test takes the end points un-unitized through the small-angle
/// form (approx_dp, cross_product).
inline bool raw_small_angle_design(const variants::Entry& e) {
  return small_angle_design(e) && e.traits.endpoints == variants::EndpointForm::raw;
}

inline const std::vector<Scalar> kEveryScalar{kAllScalars.begin(), kAllScalars.end()};

using truth::Hi;
using truth::HiVec;

/// Bound on a certified truth's own error: each quantity lies within its enclosure's radius
/// (at most kProofRadius) and half an ulp of Hi (below 1e-80 at magnitude 4) of the exact
/// value, and a comparison combines at most four of them.
inline Hi truth_error() { return (Hi(truth::kProofRadius) + Hi(1e-80)) * 4; }

template <class T>
variants::Vec3<T> vec(const std::array<double, 3>& a) {
  return variants::Vec3<T>(static_cast<T>(a[0]), static_cast<T>(a[1]), static_cast<T>(a[2]));
}

inline std::string s(const Hi& x) { return truth::str(x, 10); }

inline Hi clamp1(const Hi& x) {
  if (x > 1) return Hi(1);
  if (x < -1) return Hi(-1);
  return x;
}

/// Wraps a check templated on the scalar into the driver's runtime-scalar form.
template <class F>
auto by_scalar(F f) {
  return [f](const variants::Entry& e, Scalar sc, const PassCase& c) {
    return dispatch(sc, [&](auto t) { return f(t, e, c); });
  };
}

/// As by_scalar, for a check that also takes the domain it is judged on.
template <class F>
auto by_scalar_in(F f) {
  return [f](const variants::Entry& e, Scalar sc, const PassCase& c, const Domain& d) {
    return dispatch(sc, [&](auto t) { return f(t, e, c, d); });
  };
}

// One function per theme appends its properties to the catalogue.
void add_norm_properties(std::vector<PropertyDef>& out);
void add_anomaly_properties(std::vector<PropertyDef>& out);
void add_direction_properties(std::vector<PropertyDef>& out);
void add_identity_properties(std::vector<PropertyDef>& out);
void add_los_error_properties(std::vector<PropertyDef>& out);
void add_alignment_properties(std::vector<PropertyDef>& out);
void add_decision_properties(std::vector<PropertyDef>& out);
void add_degradation_properties(std::vector<PropertyDef>& out);
void add_geometry_properties(std::vector<PropertyDef>& out);

}  // namespace dpcheck::properties::detail
