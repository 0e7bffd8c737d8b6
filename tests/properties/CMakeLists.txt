# Property suite (issue 3): every property x variant x scalar as one test, the generators'
# coverage and uniformity, and the regression corpus replayed line by line.
dpcheck_add_test(test_properties SOURCES test_properties.cpp
                 LIBS dpcheck::properties LABELS properties)
dpcheck_add_test(test_property_generators SOURCES test_generators.cpp
                 LIBS dpcheck::properties LABELS properties)
dpcheck_add_test(test_property_domain SOURCES test_domain.cpp test_outcome_codec.cpp
                 LIBS dpcheck::properties LABELS properties)
dpcheck_add_test(test_property_corpus SOURCES test_corpus.cpp
                 LIBS dpcheck::properties LABELS properties)
target_compile_definitions(test_property_corpus
                           PRIVATE DPCHECK_CORPUS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/corpus.txt")
