#include "verify/figures.hpp"

#include "narrative/memo_figures.hpp"
#include "variants/registry.hpp"

namespace dpcheck::verify {

namespace {

/// The oracle at each δ of grid for case tc.
std::vector<oracle::MemoAnswer> answers_at(const Config& c, const TolCaseConfig& tc,
                                           const std::vector<std::string>& grid) {
  std::vector<oracle::MemoAnswer> out;
  out.reserve(grid.size());
  for (const std::string& d : grid) out.push_back(memo_at(d, tc, c.interval_s));
  return out;
}

/// The TOL12 cases of c as Figure 3 measures them, with the oracle at each δ of grid.
std::vector<analysis::Figure3Case> figure3_cases(const Config& c,
                                                 const std::vector<std::string>& grid) {
  std::vector<analysis::Figure3Case> out;
  for (const TolCaseConfig& tc : c.tol_cases) {
    analysis::Figure3Case fc;
    fc.name = tc.name;
    fc.assumption = tc.assumption;
    fc.test = tc.test;
    fc.note = tc.note;
    fc.lambda_ideal_deg_s = tc.lambda_ideal_deg_s;
    fc.tol12_decimal = tol12_decimal(tc, c.interval_s);
    fc.answers = answers_at(c, tc, grid);
    out.push_back(std::move(fc));
  }
  return out;
}

}  // namespace

Figure1Result figure1(const Config& c, const AnalysisProgress& progress) {
  const auto grid = log_delta_grid(c.delta_max_rad, c.delta_points);
  Figure1Result r;
  static_cast<analysis::Figure1Data&>(r) = analysis::measure_figure1(
      as_built(), grid, answers_at(c, c.tol_cases.front(), grid), progress);
  r.figure = narrative::figure1(r, grid, kOracleDigits);
  return r;
}

Figure2Result figure2(const Config& c, const AnalysisProgress& progress) {
  const auto grid = log_delta_grid(c.delta_max_rad, c.delta_points);
  Figure2Result r;
  const Mp rho_ref = simulation_rho_ref(c);
  auto simulation = simulate_los_error(c, grid, progress);
  static_cast<analysis::Figure2Data&>(r) =
      analysis::measure_figure2(as_built(), grid, answers_at(c, c.tol_cases.front(), grid),
                                std::move(simulation), static_cast<double>(rho_ref), progress);
  r.figure = narrative::figure2(r, grid, simulation_setup(c));
  return r;
}

Figure3Result figure3(const Config& c, const AnalysisProgress& progress) {
  const auto grid = linear_delta_grid(c.delta_max_rad, c.delta_points);
  const auto cases = figure3_cases(c, grid);
  Figure3Result r;
  static_cast<analysis::Figure3Data&>(r) =
      analysis::measure_figure3(variants::registry(), grid, cases, c.interval_s, progress);
  r.figure = narrative::figure3(r, grid, cases, c.interval_s,
                                narrative::memo_variants(variants::registry()));
  return r;
}

std::vector<reports::Figure> make_figures(const Config& c, FigureExtras* extras,
                                          const AnalysisProgress& progress) {
  FigureExtras local;
  FigureExtras& x = extras != nullptr ? *extras : local;
  x.figure1 = figure1(c, progress);
  x.figure2 = figure2(c, progress);
  x.figure3 = figure3(c, progress);
  x.simulation_at_delta = simulate_los_error(c, {c.delta_rad}).front();
  x.eq3_at_delta = analysis::measure_eq3_construction(as_built(), c.delta_rad);
  return {x.figure1.figure, x.figure2.figure, x.figure3.figure};
}

}  // namespace dpcheck::verify
