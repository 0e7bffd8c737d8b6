# Work split across processes on one machine (--jobs) and across machines (--shard).
add_library(dpcheck_distribute process_pool.cpp shard.cpp)
add_library(dpcheck::distribute ALIAS dpcheck_distribute)
target_link_libraries(dpcheck_distribute PUBLIC dpcheck::options)
