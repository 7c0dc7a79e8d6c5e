# Stage reading and composition: USD text layers, glTF layers, schema definitions, typed access.
file(GLOB HDS_SCHEMAS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hds_schemas STATIC ${HDS_SCHEMAS_SOURCES})
target_link_libraries(hds_schemas PUBLIC glm::glm PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
