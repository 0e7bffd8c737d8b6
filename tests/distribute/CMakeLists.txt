dpcheck_add_test(test_distribute SOURCES test_process_pool.cpp LIBS dpcheck::distribute LABELS distribute)
