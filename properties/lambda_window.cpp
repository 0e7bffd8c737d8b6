#include "properties/lambda_window.hpp"

#include <boost/math/constants/constants.hpp>

#include "properties/scalar_units.hpp"

namespace dpcheck::properties {

Mp half_unit_last_place(const std::string& sci) {
  const auto e = sci.find_first_of("eE");
  const auto point = sci.find('.');
  const int exponent = e == std::string::npos ? 0 : std::stoi(sci.substr(e + 1));
  const int after_point =
      point == std::string::npos
          ? 0
          : static_cast<int>((e == std::string::npos ? sci.size() : e) - point - 1);
  return Mp(5) * pow(Mp(10), Mp(exponent - after_point - 1));
}

Mp oracle_rel(const oracle::Certified& c) { return pow(Mp(10), Mp(1 - c.certified_digits)); }

namespace {

Mp deg_s_to_rad(const Mp& deg_s, const Mp& interval) {
  return deg_s * interval * boost::math::constants::pi<Mp>() / 180;
}

}  // namespace

template <class T>
std::optional<Window> window_for(variants::Design design, const std::string& delta_decimal,
                                 const oracle::MemoAnswer& a, const std::string& interval_s) {
  const Mp interval(interval_s), d(delta_decimal), t(a.tol12.decimal);
  constexpr bool hex = variants::is_hfp_v<T>;
  // IEEE: unit roundoff (the budgets count halves of it for values below 1). Hexadecimal:
  // the cosine budgets count U = 16^-D, the sine budget the per-operation bound.
  const Mp u = hex ? finest_relative_step<T>() : op_unit<T>();
  // The variants receive TOL12 as the oracle's decimal: correctly rounded to its digits.
  const Mp text = half_unit_last_place(a.tol12.decimal);
  const Mp rho = deg_s_to_rad(Mp(a.lambda_ideal_deg_s.decimal), interval);
  if (design == variants::Design::cross_product) {
    const Mp stretch = 1 + d * d;
    const Mp s = sin(rho) / stretch;
    // sin_tol = sqrt((1 − t)(1 + t)) in Mp from the text: dsin/dt = −t/sin, and Mp's own
    // rounding of t is amplified by the cancellation in 1 − t.
    const double k =
        hex ? hfp_sine_budget(static_cast<double>(abs(d) / s)) + hfp_sine_root_excess<T>()
            : sine_budget(static_cast<double>(abs(d) / s));
    const Mp e_rel = Mp(k) * (hex ? op_error_bound<T>() : u) + text * t / (1 - t * t) +
                     op_unit<Mp>() / (2 * (1 - t));
    return sine_window(rho, oracle_rel(a.lambda_ideal_deg_s), stretch, e_rel);
  }
  double k = hex ? hfp_cosine_budget(design) : cosine_budget(design);
  if (k < 0) return std::nullopt;
  if (design == variants::Design::unitized_endpoints) k += hfp_unitized_root_excess<T>();
  const Mp e = Mp(k) * u + text;
  if (design == variants::Design::approx_dp)
    return cosine_window(deg_s_to_rad(Mp(a.lambda_approx_deg_s.decimal), interval),
                         oracle_rel(a.lambda_approx_deg_s), 1 + d * d, e);
  return cosine_window(rho, oracle_rel(a.lambda_ideal_deg_s), Mp(1), e);
}

template std::optional<Window> window_for<float>(variants::Design, const std::string&,
                                                 const oracle::MemoAnswer&, const std::string&);
template std::optional<Window> window_for<double>(variants::Design, const std::string&,
                                                  const oracle::MemoAnswer&, const std::string&);
template std::optional<Window> window_for<long double>(variants::Design, const std::string&,
                                                       const oracle::MemoAnswer&,
                                                       const std::string&);
template std::optional<Window> window_for<Mp>(variants::Design, const std::string&,
                                              const oracle::MemoAnswer&, const std::string&);

template std::optional<Window> window_for<variants::hfp32>(variants::Design, const std::string&,
                                                           const oracle::MemoAnswer&,
                                                           const std::string&);
template std::optional<Window> window_for<variants::hfp64>(variants::Design, const std::string&,
                                                           const oracle::MemoAnswer&,
                                                           const std::string&);

}  // namespace dpcheck::properties
