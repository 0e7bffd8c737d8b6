#include "analysis/tol12_design.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "flight/hfp.hpp"
#include "variants/decimal.hpp"

namespace dpcheck::analysis {

template <class T>
Tol12Design closest_tol12(const variants::Entry& e, const std::string& delta,
                          const std::string& tol12, const std::string& interval,
                          const properties::Mp& lambda_ideal_deg_s) {
  using Word = decltype(T().bits());
  Tol12Design d;
  // Only the bisection's boundary matters here: no monotonicity scan.
  const properties::ScanOptions no_scan{0.0, 0, 0};
  const T ref = variants::from_decimal<T>(tol12);
  const Word w0 = ref.bits();
  // Words of one characteristic are consecutive values; the search stays inside
  // the reference's (TOL12 in [1/16, 1) keeps far from its edges at any useful lambda).
  const Word frac_mask = (Word(1) << (sizeof(Word) * 8 - 8)) - 1;
  const Word lowest = (w0 & ~frac_mask) | ((frac_mask + 1) >> 4);
  const Word highest = w0 | frac_mask;
  // f(w) = lambda(w) - lambda_ideal, falling in w; nullopt where lambda is not measurable.
  auto f = [&](Word w) -> std::optional<properties::Mp> {
    ++d.measurements;
    const auto m = properties::measure_lambda<T>(e, delta, flight::exact_decimal(T::from_bits(w)),
                                                 interval, no_scan);
    if (!m.ok) return std::nullopt;
    return m.lambda_deg_s - lambda_ideal_deg_s;
  };
  const auto f0 = f(w0);
  if (!f0) {
    d.note = "lambda is not measurable at the reference TOL12";
    return d;
  }
  // Bracket [above, below] with f(above) > 0 >= f(below), doubling the step from w0.
  Word above = w0, below = w0;
  std::optional<properties::Mp> fa = f0, fb = f0;
  const bool rising = *f0 > 0;  // lambda too high: raise TOL12
  for (Word step = 1;; step *= 2) {
    const Word from = rising ? above : below;
    const Word room = rising ? highest - from : from - lowest;
    if (room == 0) {
      d.note =
          rising
              ? "lambda stays above lambda_ideal up to " + flight::hex_word(T::from_bits(highest)) +
                    ", the largest word below 1: no TOL12 below 1 corrects it"
              : "lambda stays below lambda_ideal down to " + flight::hex_word(T::from_bits(lowest));
      return d;
    }
    step = std::min(step, room);
    const Word w = rising ? from + step : from - step;
    const auto fw = f(w);
    if (!fw) {
      d.note = "lambda is not measurable at " + flight::hex_word(T::from_bits(w));
      return d;
    }
    (*fw > 0 ? above : below) = w;
    (*fw > 0 ? fa : fb) = fw;
    if ((*fw > 0) != rising) break;  // crossed lambda_ideal
  }
  // Now f(above) > 0 >= f(below) with above < below: bisect to adjacent words.
  while (below - above > 1) {
    const Word mid = above + (below - above) / 2;
    const auto fm = f(mid);
    if (!fm) {
      d.note = "lambda is not measurable at " + flight::hex_word(T::from_bits(mid));
      return d;
    }
    (*fm > 0 ? above : below) = mid;
    (*fm > 0 ? fa : fb) = fm;
  }
  const bool take_above = abs(*fa) < abs(*fb);
  const Word w = take_above ? above : below;
  const properties::Mp fw = take_above ? *fa : *fb;
  d.found = true;
  d.word = flight::hex_word(T::from_bits(w));
  d.decimal = flight::exact_decimal(T::from_bits(w));
  d.lambda_deg_s = static_cast<double>(fw + lambda_ideal_deg_s);
  d.excess = static_cast<double>(fw / lambda_ideal_deg_s);
  d.steps = static_cast<long long>(w) - static_cast<long long>(w0);
  return d;
}

template Tol12Design closest_tol12<variants::hfp32>(const variants::Entry&, const std::string&,
                                                    const std::string&, const std::string&,
                                                    const properties::Mp&);
template Tol12Design closest_tol12<variants::hfp64>(const variants::Entry&, const std::string&,
                                                    const std::string&, const std::string&,
                                                    const properties::Mp&);

}  // namespace dpcheck::analysis
