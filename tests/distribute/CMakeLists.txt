dpcheck_add_test(test_distribute SOURCES test_process_pool.cpp LIBS dpcheck::distribute LABELS distribute)
# The real binary under faults from outside (SIGTERM, a stopped or killed worker).
dpcheck_add_test(test_worker_signals SOURCES test_worker_signals.cpp LABELS distribute)
target_compile_definitions(test_worker_signals PRIVATE DPCHECK_EXE="$<TARGET_FILE:dpcheck>")
add_dependencies(test_worker_signals dpcheck)
