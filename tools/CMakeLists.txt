# The hdstylized executable: main.cpp dispatches to one file per subcommand; bench/ holds the
# Google Benchmark cases that `hdstylized bench` runs, accuracy/ the `bench accuracy` report.
file(GLOB HDS_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/accuracy/*.cpp)
add_executable(hdstylized ${HDS_TOOL_SOURCES})
target_compile_definitions(hdstylized PRIVATE HDS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(hdstylized PRIVATE hds_delegate hds_shading hds_schemas benchmark::benchmark nlohmann_json::nlohmann_json)
