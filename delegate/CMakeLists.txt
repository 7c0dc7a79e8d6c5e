# The Hydra-shaped render delegate: render index, change tracking, prims, EGL/GL passes.
file(GLOB HDS_DELEGATE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hds_delegate STATIC ${HDS_DELEGATE_SOURCES})
target_link_libraries(hds_delegate PUBLIC hds_schemas hds_shading glm::glm
  OpenSubdiv::osdCPU PkgConfig::EPOXY OpenGL::EGL OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json Threads::Threads)
