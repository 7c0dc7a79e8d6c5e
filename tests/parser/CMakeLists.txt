# USD text layer parser and writer.
hds_add_test(test_parser SOURCES test_parser.cpp test_parser_errors.cpp layer_compare.cpp
  LIBS hds_schemas LABELS parser)
hds_add_test(test_usda_roundtrip SOURCES test_usda_roundtrip.cpp layer_compare.cpp
  LIBS hds_schemas LABELS parser)

# The parser's sources alone, for measuring and fuzzing it before the rest of hds_schemas links.
set(HDS_USDA_SOURCES
  ${CMAKE_SOURCE_DIR}/schemas/usda_parser.cpp ${CMAKE_SOURCE_DIR}/schemas/usda_writer.cpp
  ${CMAKE_SOURCE_DIR}/base/usda_types.cpp ${CMAKE_SOURCE_DIR}/base/value.cpp
  ${CMAKE_SOURCE_DIR}/schemas/layer.cpp ${CMAKE_SOURCE_DIR}/base/diagnostics.cpp)
add_library(hds_usda_local STATIC EXCLUDE_FROM_ALL ${HDS_USDA_SOURCES})
target_link_libraries(hds_usda_local PUBLIC glm::glm)

# Temporary stand-in for `hdstylized bench` (tools/bench/bench_parse.cpp) until hdstylized links.
add_executable(bench_parse_local EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/tools/bench/bench_parse.cpp)
target_link_libraries(bench_parse_local PRIVATE hds_usda_local benchmark::benchmark_main)
target_compile_definitions(bench_parse_local PRIVATE HDS_EXTERNAL_DIR="${HDS_EXTERNAL_DIR}")
