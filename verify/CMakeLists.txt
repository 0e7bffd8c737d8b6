add_library(dpcheck_verify json_text.cpp config.cpp sha256.cpp)
add_library(dpcheck::verify ALIAS dpcheck_verify)
target_link_libraries(dpcheck_verify PUBLIC dpcheck::options dpcheck::oracle nlohmann_json::nlohmann_json)
