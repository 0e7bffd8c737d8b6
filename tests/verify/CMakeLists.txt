dpcheck_add_test(test_verify_config SOURCES test_config.cpp test_provenance.cpp test_requirements.cpp LIBS dpcheck::verify LABELS verify)
dpcheck_add_test(test_verify_analyses SOURCES test_figures.cpp test_accuracy.cpp test_simulation.cpp LIBS dpcheck::verify LABELS verify)
dpcheck_add_test(test_verify_system SOURCES test_system.cpp LIBS dpcheck::verify LABELS verify)
dpcheck_add_test(test_verify_run SOURCES test_verify_run.cpp LIBS dpcheck::cli dpcheck::reports LABELS verify)
# The candidate gate on mutants/' two lists: benign candidates pass, mutants fail.
dpcheck_add_test(test_candidate_gate SOURCES test_candidate_gate.cpp LIBS dpcheck::cli dpcheck::verify LABELS verify)
dpcheck_add_test(test_shard_merge SOURCES test_shard_merge.cpp LIBS dpcheck::cli dpcheck::verify LABELS verify)
