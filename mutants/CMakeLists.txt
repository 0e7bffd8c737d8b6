# The mutant catalogue: deliberately broken copies of the production variants, in a
# registry of their own that no production path iterates. `dpcheck verify` runs them as
# its self-check (every mutant must be caught) and tests/mutants asserts the same.
add_library(dpcheck_mutants STATIC registry.cpp catalogue.cpp judge.cpp)
add_library(dpcheck::mutants ALIAS dpcheck_mutants)
target_link_libraries(dpcheck_mutants PUBLIC dpcheck::variants dpcheck::properties)
