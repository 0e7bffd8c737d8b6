# README.md checked against the program: the usage blocks' flags against each command's
# --help, each flag accepted with a valid value and refused empty (test_readme); the CI
# snippets parsed as YAML and checked for their CI system's structure (readme_yaml); the
# figures the README quotes re-derived from the command it names (readme_figures); the
# layout drawing against the code's #include lines (readme_layout).
dpcheck_add_test(test_readme SOURCES test_readme_flags.cpp LIBS dpcheck::cli LABELS readme)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_readme "${PROJECT_SOURCE_DIR}/README.md")
add_test(NAME readme_yaml COMMAND ${Python3_EXECUTABLE}
                                  ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_yaml.py ${_readme})
add_test(NAME readme_yaml_negative_controls
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_yaml.py --self-test)
add_test(NAME readme_figures
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_figures.py
                 --dpcheck $<TARGET_FILE:dpcheck> --readme ${_readme}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/figures)
add_test(NAME readme_layout COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py
                                    --root ${PROJECT_SOURCE_DIR} --readme ${_readme})
add_test(NAME readme_layout_negative_controls
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.py --self-test)
# The Performance section's `./dev.sh bench-verify` (bench/verify_jobs.sh): one short round
# on the real binary (--cases 20, about 10 s of CPU), and its negative controls on a stand-in.
add_test(NAME readme_bench_verify
         COMMAND ${PROJECT_SOURCE_DIR}/bench/verify_jobs.sh --runs 1 --dpcheck $<TARGET_FILE:dpcheck>
                 -- --cases 20 --mc-trials 2000)
set_tests_properties(readme_bench_verify PROPERTIES
  PASS_REGULAR_EXPRESSION "median wall jobs 1 [0-9.]+ s, jobs 2 [0-9.]+ s, speed-up [0-9.]+x \\(1 run each\\)")
add_test(NAME readme_bench_verify_negative_controls
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_verify_jobs.sh ${PROJECT_SOURCE_DIR}/bench/verify_jobs.sh)
set_tests_properties(readme_yaml readme_yaml_negative_controls readme_figures readme_layout
                     readme_layout_negative_controls readme_bench_verify
                     readme_bench_verify_negative_controls PROPERTIES LABELS readme)

# The debris Monte Carlo paragraph's own command (10^6 trials, ~15 s of CPU more): not in
# the default suite. cmake --preset ci -DDPCHECK_README_EVIDENCE=ON, then
# ctest --preset ci -L readme-evidence.
option(DPCHECK_README_EVIDENCE "register the README's 10^6-trial evidence check" OFF)
if(DPCHECK_README_EVIDENCE)
  add_test(NAME readme_figures_evidence
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_figures.py
                   --dpcheck $<TARGET_FILE:dpcheck> --readme ${_readme}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/evidence --evidence)
  set_tests_properties(readme_figures_evidence PROPERTIES LABELS readme-evidence)
endif()
