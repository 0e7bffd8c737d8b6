# The oracle links no dpcheck library but the options target: it must share no code with
# the variants it judges.
add_library(dpcheck_oracle exact.cpp agreement.cpp ball.cpp proven_decimal.cpp oracle.cpp chain.cpp)
add_library(dpcheck::oracle ALIAS dpcheck_oracle)
target_link_libraries(dpcheck_oracle PUBLIC dpcheck::options Boost::headers MPFR::MPFR Arb::Arb)
