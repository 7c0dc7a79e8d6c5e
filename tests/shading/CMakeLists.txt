# The shading model: shared GLSL/C++ formulas, reference evaluator, textures, materials.
hds_add_test(shading_tests
  SOURCES ramp_test.cpp straight_lighting_test.cpp edge_offsets_test.cpp lighting_test.cpp
          litsphere_test.cpp texture_test.cpp toon_material_test.cpp glsl_library_test.cpp
          reference_shader_test.cpp litsphere_maps_test.cpp
  LIBS hds_shading OpenImageIO::OpenImageIO
  LABELS shading)

# The same .glsl text compiled by the GL driver (llvmpipe without a GPU) and compared with C++.
hds_add_test(shading_glsl_gpu_tests
  SOURCES glsl_gpu_test.cpp
  LIBS hds_shading OpenGL::EGL PkgConfig::EPOXY
  LABELS shading gpu)

# Regenerates stages/maps/ (see stages/maps/README.md).
add_executable(hds_make_litsphere_maps make_litsphere_maps.cpp)
target_link_libraries(hds_make_litsphere_maps PRIVATE hds_shading)
