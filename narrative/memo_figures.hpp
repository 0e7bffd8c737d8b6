#pragma once
// The memo's Figures 1-3 as the reader sees them: series, axes and captions drawn from what
// analysis/memo_figures.hpp measured. Pure functions of that data and the run's setting; every
// sentence of the three captions is written here and nowhere else.
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/memo_figures.hpp"
#include "narrative/memo_variants.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::narrative {

/// Figure 1 (id figure-1): direction error over the δ grid, log-log, in arcsec. oracle_digits:
/// the digits the oracle certified its values to.
reports::Figure figure1(const analysis::Figure1Data& d, const std::vector<std::string>& grid,
                        int oracle_digits);

/// What Figure 2's caption says of its simulation.
struct SimulationSetup {
  std::string variant;         ///< the variant it runs (the flight software as built)
  int pairs = 0;               ///< star pairs per δ
  std::string reference_case;  ///< the TOL12 case whose ρ_ref it draws below
  std::uint64_t run_seed = 0;  ///< the run's seed (the pairs' own is derived from it)
};
/// The simulation's definition in words, with its parameters (ρ_ref in rad).
std::string simulation_definition(const SimulationSetup& s, double rho_ref_rad);

/// Figure 2 (id figure-2): LOS-rate test error over the δ grid, log-log, in arcsec.
reports::Figure figure2(const analysis::Figure2Data& d, const std::vector<std::string>& grid,
                        const SimulationSetup& s);

/// Figure 3 (id figure-3): λ over the linear δ grid, one curve per case and variant measured,
/// the AP-101's curves after every case's IEEE ones; n names the designs the caption describes.
reports::Figure figure3(const analysis::Figure3Data& d, const std::vector<std::string>& grid,
                        const std::vector<analysis::Figure3Case>& cases,
                        const std::string& interval_s, const MemoVariants& n);

}  // namespace dpcheck::narrative
