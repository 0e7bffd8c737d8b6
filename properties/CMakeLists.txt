# Properties measured from the variants' own behaviour. Each measurement keeps its own
# files; add new sources to this library.
add_library(dpcheck_properties sensitivity.cpp)
add_library(dpcheck::properties ALIAS dpcheck_properties)
target_link_libraries(dpcheck_properties PUBLIC dpcheck::variants)

# The property framework: one generic driver over (property, variant, scalar).
target_sources(dpcheck_properties PRIVATE domain.cpp driver.cpp outcome_codec.cpp hexfloat.cpp lambda_window.cpp pass_case.cpp scalar.cpp)
target_link_libraries(dpcheck_properties PUBLIC dpcheck::oracle rapidcheck)

# The property catalogue (issue 3): generators, oracle truth, one file per memo theme, corpus.
target_sources(dpcheck_properties PRIVATE generators.cpp truth.cpp pass_inputs.cpp catalogue.cpp corpus.cpp replay.cpp props_norms.cpp props_anomaly.cpp props_direction.cpp props_identity.cpp props_los_error.cpp props_alignment.cpp props_decisions.cpp props_degradation.cpp)
target_link_libraries(dpcheck_properties PRIVATE nlohmann_json::nlohmann_json)

# The flight geometry (issue 10): the memo's claims through TNB_CL and the two trackers.
target_sources(dpcheck_properties PRIVATE props_geometry.cpp)
target_link_libraries(dpcheck_properties PUBLIC dpcheck::geometry)
