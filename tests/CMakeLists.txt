# One folder per area; each registers its executables with dpcheck_add_test().
add_subdirectory(variants)
add_subdirectory(oracle)
add_subdirectory(cli)
add_subdirectory(memo)
add_subdirectory(mutants)
add_subdirectory(verify)
add_subdirectory(reports)
add_subdirectory(properties)
