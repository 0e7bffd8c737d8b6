# Configuration, provenance, requirements, the analyses, the flight geometry, whole runs
# through the CLI, the candidate gate on mutants/' two lists (benign candidates pass, mutants
# fail), and sharded runs merged. One executable: each would otherwise compile and link the
# verify headers again.
dpcheck_add_test(test_verify
                 SOURCES test_config.cpp test_provenance.cpp test_requirements.cpp test_figures.cpp
                         test_accuracy.cpp test_simulation.cpp test_system.cpp test_verify_run.cpp
                         test_candidate_gate.cpp test_shard_merge.cpp test_findings.cpp test_sensitivity.cpp
                         test_output_disk.cpp test_new_kind.cpp
                 LIBS dpcheck::cli dpcheck::verify dpcheck::reports dpcheck_reports_testing
                 LABELS verify)
