# Properties measured from the variants' own behaviour. Each measurement keeps its own
# files; add new sources to this library.
add_library(dpcheck_properties sensitivity.cpp)
add_library(dpcheck::properties ALIAS dpcheck_properties)
target_link_libraries(dpcheck_properties PUBLIC dpcheck::variants)

# The property framework: one generic driver over (property, variant, scalar).
target_sources(dpcheck_properties PRIVATE driver.cpp hexfloat.cpp lambda_window.cpp pass_case.cpp scalar.cpp)
target_link_libraries(dpcheck_properties PUBLIC dpcheck::oracle rapidcheck)
