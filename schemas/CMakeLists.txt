# Stage reading and composition: USD text and crate layers, usdz packages, glTF and MaterialX
# layers, schema definitions, typed access.
file(GLOB HDS_SCHEMAS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hds_schemas STATIC ${HDS_SCHEMAS_SOURCES})
target_link_libraries(hds_schemas PUBLIC hds_scene PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
  pugixml::pugixml PkgConfig::LZ4)

# Schema definitions (schemas/*.usda) embedded as strings, read by SchemaRegistry at startup.
file(GLOB HDS_SCHEMA_USDA_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.usda)
set(HDS_SCHEMA_EMBED ${CMAKE_CURRENT_BINARY_DIR}/schema_files_embedded.cpp)
add_custom_command(OUTPUT ${HDS_SCHEMA_EMBED}
  COMMAND ${CMAKE_COMMAND} -DOUT=${HDS_SCHEMA_EMBED} "-DFILES=${HDS_SCHEMA_USDA_FILES}"
          -DFUNCTION=EmbeddedSchemaFiles -P ${CMAKE_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${HDS_SCHEMA_USDA_FILES} ${CMAKE_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding schema definitions" VERBATIM)
target_sources(hds_schemas PRIVATE ${HDS_SCHEMA_EMBED})
