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
set_tests_properties(readme_yaml readme_yaml_negative_controls readme_figures readme_layout
                     readme_layout_negative_controls PROPERTIES LABELS readme)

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
