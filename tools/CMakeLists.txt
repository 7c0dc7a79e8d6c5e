# The hdstylized executable: main.cpp dispatches to one file per subcommand; bench/ holds the
# Google Benchmark cases that `hdstylized bench` runs, accuracy/ the `bench accuracy` report.
file(GLOB HDS_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/accuracy/*.cpp)

# --quality presets: the accuracy report's picks (docs/accuracy/presets.json, written by
# tools/plot_accuracy.py) embedded, so the presets are the report's table.
set(HDS_PRESETS_JSON ${CMAKE_SOURCE_DIR}/docs/accuracy/presets.json)
set(HDS_PRESETS_EMBED ${CMAKE_CURRENT_BINARY_DIR}/quality_embedded.cpp)
add_custom_command(OUTPUT ${HDS_PRESETS_EMBED}
  COMMAND ${CMAKE_COMMAND} -DOUT=${HDS_PRESETS_EMBED} -DFILES=${HDS_PRESETS_JSON}
          -DFUNCTION=EmbeddedQualityPresetFiles -P ${CMAKE_SOURCE_DIR}/cmake/EmbedFiles.cmake
  VERBATIM
  DEPENDS ${HDS_PRESETS_JSON} ${CMAKE_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the quality presets")
add_library(hds_quality STATIC ${CMAKE_CURRENT_SOURCE_DIR}/quality/quality_preset.cpp
            ${HDS_PRESETS_EMBED})
target_link_libraries(hds_quality PUBLIC hds_delegate PRIVATE nlohmann_json::nlohmann_json)

# Frame output shared with the tests and the Python module: image files (OIIO and libpng,
# atomic), the writer thread, frame specs/patterns, a frame's AOVs as image layers and its stats
# as JSON, the outputs-are-not-inputs check.
set(HDS_OUTPUT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/image_writer.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/png_writer.cpp ${CMAKE_CURRENT_SOURCE_DIR}/eight_bit.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/frame_writer.cpp ${CMAKE_CURRENT_SOURCE_DIR}/frame_spec.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/frame_images.cpp ${CMAKE_CURRENT_SOURCE_DIR}/frame_stats_json.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/output_targets.cpp)
list(REMOVE_ITEM HDS_TOOL_SOURCES ${HDS_OUTPUT_SOURCES})
add_library(hds_output STATIC ${HDS_OUTPUT_SOURCES})
target_link_libraries(hds_output PUBLIC hds_base hds_delegate nlohmann_json::nlohmann_json
                      PRIVATE OpenImageIO::OpenImageIO PNG::PNG)

# Painting strokes onto a stage's offsets: `paint`, `serve` and the Python module.
set(HDS_PAINT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/paint_session.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/paint_picking.cpp)
list(REMOVE_ITEM HDS_TOOL_SOURCES ${HDS_PAINT_SOURCES})
add_library(hds_paint STATIC ${HDS_PAINT_SOURCES})
target_link_libraries(hds_paint PUBLIC hds_delegate hds_shading hds_schemas)

# `hdstylized serve`: Boost.Beast (header-only) and the page, embedded (tools/serve/page).
file(GLOB HDS_SERVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/serve/*.cpp)
file(GLOB HDS_PAGE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/serve/page/*)
set(HDS_PAGE_EMBED ${CMAKE_CURRENT_BINARY_DIR}/page_embedded.cpp)
string(REPLACE ";" "|" HDS_PAGE_LIST "${HDS_PAGE_FILES}")
add_custom_command(OUTPUT ${HDS_PAGE_EMBED}
  COMMAND ${CMAKE_COMMAND} -DOUT=${HDS_PAGE_EMBED} -DFILES=${HDS_PAGE_LIST}
          -DFUNCTION=EmbeddedPageFiles -P ${CMAKE_SOURCE_DIR}/cmake/EmbedFiles.cmake
  VERBATIM
  DEPENDS ${HDS_PAGE_FILES} ${CMAKE_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the serve page")
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
list(APPEND HDS_TOOL_SOURCES ${HDS_SERVE_SOURCES} ${HDS_PAGE_EMBED})

add_executable(hdstylized ${HDS_TOOL_SOURCES})
target_compile_definitions(hdstylized PRIVATE HDS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(hdstylized PRIVATE Boost::headers Threads::Threads hds_paint hds_output hds_quality hds_delegate hds_shading hds_schemas benchmark::benchmark nlohmann_json::nlohmann_json)
