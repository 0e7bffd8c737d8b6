# Test-only mutants: deliberately broken variants that the property suite must catch.
# They live in their own registry and library, linked by these tests only.
add_library(dpcheck_mutants STATIC registry.cpp probes.cpp)
target_link_libraries(dpcheck_mutants PUBLIC dpcheck::variants)

dpcheck_add_test(test_mutants_differ SOURCES test_mutants_differ.cpp LIBS dpcheck_mutants
                 LABELS mutants)
