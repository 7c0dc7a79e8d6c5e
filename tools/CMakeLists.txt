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

# Frame output shared with the tests and the Python module: image files (OIIO, atomic), frame
# specs/patterns, a frame's AOVs as image layers and its stats as JSON, the outputs-are-not-inputs
# check.
set(HDS_OUTPUT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/image_writer.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/frame_spec.cpp ${CMAKE_CURRENT_SOURCE_DIR}/frame_images.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/frame_stats_json.cpp ${CMAKE_CURRENT_SOURCE_DIR}/output_targets.cpp)
list(REMOVE_ITEM HDS_TOOL_SOURCES ${HDS_OUTPUT_SOURCES})
add_library(hds_output STATIC ${HDS_OUTPUT_SOURCES})
target_link_libraries(hds_output PUBLIC hds_base hds_delegate nlohmann_json::nlohmann_json
                      PRIVATE OpenImageIO::OpenImageIO)

# Painting strokes onto a stage's offsets: `paint`, `serve` and the Python module.
set(HDS_PAINT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/paint_session.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/paint_picking.cpp)
list(REMOVE_ITEM HDS_TOOL_SOURCES ${HDS_PAINT_SOURCES})
add_library(hds_paint STATIC ${HDS_PAINT_SOURCES})
target_link_libraries(hds_paint PUBLIC hds_delegate hds_shading hds_schemas)

add_executable(hdstylized ${HDS_TOOL_SOURCES})
target_compile_definitions(hdstylized PRIVATE HDS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(hdstylized PRIVATE hds_paint hds_output hds_quality hds_delegate hds_shading hds_schemas benchmark::benchmark nlohmann_json::nlohmann_json)
