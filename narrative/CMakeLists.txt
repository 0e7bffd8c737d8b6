# What the reader is told: the findings, the assumption register, the figures' series and
# captions, each a function of the run's data. A room of its own (its own namespace and line
# in the README's layout, which tests/readme/check_layout.py holds it to), compiled into
# dpcheck_verify's unity batch rather than as a library of its own: as one it put one more
# compilation on the build's critical path and parsed the variant headers once more, and the
# clean build grew (README, "Layout").
set(DPCHECK_NARRATIVE_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/assumptions.cpp ${CMAKE_CURRENT_SOURCE_DIR}/findings.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/memo_variants.cpp ${CMAKE_CURRENT_SOURCE_DIR}/robustness.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/figure_style.cpp ${CMAKE_CURRENT_SOURCE_DIR}/memo_figures.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/system_figures.cpp
    PARENT_SCOPE)
