# Scene data: what the scene delegate hands the renderer (mesh topology and primvars, lights,
# cameras, material networks, render settings) as plain data, with no knowledge of the stage.
file(GLOB HDS_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hds_scene STATIC ${HDS_SCENE_SOURCES})
target_link_libraries(hds_scene PUBLIC hds_base)
