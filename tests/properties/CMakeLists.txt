# Property suite (issue 3): every property x variant x scalar as one test, the generators'
# coverage and uniformity, and the regression corpus replayed line by line. One executable:
# each would otherwise compile and link the same property headers again.
dpcheck_add_test(test_properties
                 SOURCES test_properties.cpp test_generators.cpp test_domain.cpp
                         test_outcome_codec.cpp test_corpus.cpp
                         test_resolution.cpp test_truth.cpp
                 LIBS dpcheck::properties LABELS properties)
target_compile_definitions(test_properties
                           PRIVATE DPCHECK_CORPUS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/corpus.txt")
