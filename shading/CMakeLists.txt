# The shading model: formulas shared by GLSL and C++ (glsl/), the RBF offset solver, brushes,
# textures. The .glsl files are embedded into the library so the renderer needs no data path.
file(GLOB HDS_SHADING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB HDS_GLSL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.glsl)

# glsl_embedded.cpp: one string per .glsl file, looked up by file name (glsl_library.h).
set(HDS_GLSL_EMBED ${CMAKE_CURRENT_BINARY_DIR}/glsl_embedded.cpp)
# The file list reaches the script as one argument: a plain ';' would split it into several.
string(REPLACE ";" "$<SEMICOLON>" HDS_GLSL_FILES_ARG "${HDS_GLSL_FILES}")
add_custom_command(OUTPUT ${HDS_GLSL_EMBED}
  COMMAND ${CMAKE_COMMAND} -DOUT=${HDS_GLSL_EMBED} "-DFILES=${HDS_GLSL_FILES_ARG}"
          -DFUNCTION=EmbeddedGlslFiles -P ${CMAKE_SOURCE_DIR}/cmake/EmbedFiles.cmake
  VERBATIM
  DEPENDS ${HDS_GLSL_FILES} ${CMAKE_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding GLSL sources")

add_library(hds_shading STATIC ${HDS_SHADING_SOURCES} ${HDS_GLSL_EMBED})
target_link_libraries(hds_shading PUBLIC hds_scene PRIVATE OpenImageIO::OpenImageIO)
