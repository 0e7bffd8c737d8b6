# The mutant catalogue (mutants/) under test: each mutant differs from its role, every one
# is caught, and the same rule catches no production variant. Every mutant runs through the
# property catalogue; the mutant x property table is written to mutant-table/ in this build
# directory.
add_library(dpcheck_mutant_probes STATIC probes.cpp)
target_link_libraries(dpcheck_mutant_probes PUBLIC dpcheck::mutants)
dpcheck_add_test(test_mutants SOURCES test_mutants_differ.cpp test_mutants_caught.cpp test_judge.cpp
                 LIBS dpcheck_mutant_probes dpcheck::verify LABELS mutants)
target_compile_definitions(test_mutants
                           PRIVATE DPCHECK_MUTANT_TABLE_DIR="${CMAKE_CURRENT_BINARY_DIR}/mutant-table")
