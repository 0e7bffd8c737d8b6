# System analyses in the flight geometry (issue 10): lambda versus outer roll per tracker and
# variant, and the debris-acceptance Monte Carlo (mergeable counts for shards and threads).
add_library(dpcheck_analysis comparison.cpp lambda_attitude.cpp los_simulation.cpp memo_figures.cpp memo_searches.cpp monte_carlo.cpp pair_sampler.cpp tol12_design.cpp)
add_library(dpcheck::analysis ALIAS dpcheck_analysis)
target_link_libraries(dpcheck_analysis PUBLIC dpcheck::geometry dpcheck::properties dpcheck::oracle)
