#pragma once
// One generated test input: the geometry of a star pass and the LOS test's limit. Inputs
// are doubles; a property running in float first rounds them to float (rounded_to), and
// the oracle is given those rounded values exactly, so truth and variant see one input.
#include <array>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

namespace dpcheck::properties {

struct PassCase {
  double delta = 0;           ///< roll/pitch nonorthogonality δ, rad
  double tol12 = 0;           ///< LOS rate test limit TOL12 (premission constant)
  std::array<double, 3> u{};  ///< end point U as measured (nav base, before the DP matrix)
  std::array<double, 3> v{};  ///< end point V as measured
  /// For a case in the flight geometry (issue 10): the gimbal angles, rad, outermost first
  /// (outer roll, pitch, inner roll, azimuth; geometry/conventions.hpp). u and v are then a
  /// tracker's measurement vectors in the navigation base, and the LOS test sees them
  /// through TNB_CL. Absent: u and v enter the DP matrix directly, as in the memo.
  std::optional<std::array<double, 4>> gimbals{};
  std::string region;  ///< the generator region it came from (a tag, not identity)
};

/// "delta=<hex> tol12=<hex> u=<hex>,<hex>,<hex> v=<hex>,<hex>,<hex>", then
/// " gimbals=<hex>,<hex>,<hex>,<hex>" for a flight-geometry case: hex floats, so the text is
/// the exact input. This is the counterexample line and the corpus record.
std::string to_fields(const PassCase& c);
/// The same layout with each number written by `number` (e.g. as an AP-101 hex word).
std::string to_fields(const PassCase& c, std::string (*number)(double));
/// Inverse of to_fields (region is not part of the text); nullopt when malformed.
std::optional<PassCase> parse_fields(std::string_view text);

/// rapidcheck prints counterexamples with this (found by ADL): round-trip, not 6 digits.
void showValue(const PassCase& c, std::ostream& os);

/// c with every number rounded to T and widened back (exact) to double.
template <class T>
PassCase rounded_to(const PassCase& c) {
  PassCase r = c;
  auto round = [](double x) { return static_cast<double>(static_cast<T>(x)); };
  r.delta = round(c.delta);
  r.tol12 = round(c.tol12);
  for (int i = 0; i < 3; ++i) {
    r.u[i] = round(c.u[i]);
    r.v[i] = round(c.v[i]);
  }
  if (c.gimbals)
    for (double& a : *r.gimbals) a = round(a);
  return r;
}

}  // namespace dpcheck::properties
