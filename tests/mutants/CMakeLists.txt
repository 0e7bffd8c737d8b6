# Test-only mutants: deliberately broken variants that the property suite must catch.
# They live in their own registry and library, linked by these tests only.
add_library(dpcheck_mutants STATIC registry.cpp probes.cpp)
target_link_libraries(dpcheck_mutants PUBLIC dpcheck::variants)

dpcheck_add_test(test_mutants_differ SOURCES test_mutants_differ.cpp LIBS dpcheck_mutants
                 LABELS mutants)

# Every mutant through the property catalogue; the mutant x property table is written to
# mutant-table/ in this build directory.
add_library(dpcheck_mutant_judge STATIC judge.cpp)
target_link_libraries(dpcheck_mutant_judge PUBLIC dpcheck_mutants dpcheck::properties)
dpcheck_add_test(test_mutants_caught SOURCES test_mutants_caught.cpp test_judge.cpp
                 LIBS dpcheck_mutant_judge LABELS mutants)
target_compile_definitions(test_mutants_caught
                           PRIVATE DPCHECK_MUTANT_TABLE_DIR="${CMAKE_CURRENT_BINARY_DIR}/mutant-table")
