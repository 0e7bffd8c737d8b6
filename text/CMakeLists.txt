# Text read and written by every room: UTF-8 decoding and validation, printable excerpts for
# one-line errors, and the line-numbered JSON reader of configuration and baseline files.
add_library(dpcheck_text utf8.cpp json_text.cpp)
add_library(dpcheck::text ALIAS dpcheck_text)
target_link_libraries(dpcheck_text PUBLIC dpcheck::options)
