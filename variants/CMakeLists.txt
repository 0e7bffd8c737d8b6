add_library(dpcheck_variants registry.cpp production.cpp building_blocks.cpp)
add_library(dpcheck::variants ALIAS dpcheck_variants)
target_link_libraries(dpcheck_variants PUBLIC dpcheck::options dpcheck::flight Eigen3::Eigen Boost::headers)
