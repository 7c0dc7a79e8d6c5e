# The base layer under everything: diagnostics, values, prim and asset paths, file access
# (regular, mapped, atomic and temporary files, usdz package members), the memory budget and
# interrupts. Knows no stage.
file(GLOB HDS_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hds_base STATIC ${HDS_BASE_SOURCES})
target_link_libraries(hds_base PUBLIC glm::glm PRIVATE PkgConfig::LIBZIP)
