# The flight geometry around the DP matrix (issue 10): the TNB_CL chain, its nine elements
# in closed form, and the two star trackers. Header-only over the variants' types; the
# variants enter only through their registry entries.
add_library(dpcheck_geometry INTERFACE)
add_library(dpcheck::geometry ALIAS dpcheck_geometry)
target_link_libraries(dpcheck_geometry INTERFACE dpcheck::variants)
