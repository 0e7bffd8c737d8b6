# What the reader is told: the findings, the assumption register, the figures' series and
# captions, each a function of the run's data.
add_library(dpcheck_narrative assumptions.cpp findings.cpp memo_variants.cpp robustness.cpp figure_style.cpp
                              memo_figures.cpp system_figures.cpp)
add_library(dpcheck::narrative ALIAS dpcheck_narrative)
target_link_libraries(dpcheck_narrative PUBLIC dpcheck::options dpcheck::analysis dpcheck::reports
                                               dpcheck::variants fmt::fmt)
