# Every third-party dependency, found once, as imported targets.
# Pitfalls worked around here are described in docs/toolchain.md.

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(pugixml REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)  # 8-bit PNG frames without OpenImageIO (tools/png_writer.h)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)    # crate (.usdc) sections and arrays
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip) # .usdz packages

# OpenImageIO: Debian's exported targets fail without openimageio-tools (they check that
# /usr/bin/iconvert exists) and name /usr/include/opencv4; make the library target by hand.
find_path(OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
find_package(Imath REQUIRED)
add_library(OpenImageIO::OpenImageIO SHARED IMPORTED)
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
  IMPORTED_LOCATION ${OIIO_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${OIIO_INCLUDE_DIR}
  INTERFACE_LINK_LIBRARIES "${OIIO_UTIL_LIBRARY};Imath::Imath")

# Debian's OpenSubdivConfig.cmake names static archives the package does not ship.
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(OSD_CPU_LIBRARY osdCPU REQUIRED)
add_library(OpenSubdiv::osdCPU SHARED IMPORTED)
set_target_properties(OpenSubdiv::osdCPU PROPERTIES
  IMPORTED_LOCATION ${OSD_CPU_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${OSD_INCLUDE_DIR})
