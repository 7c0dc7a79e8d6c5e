# The shading model: shared GLSL/C++ formulas, reference evaluator, textures, materials.
hds_add_test(shading_tests
  SOURCES ramp_test.cpp straight_lighting_test.cpp edge_offsets_test.cpp lighting_test.cpp
          litsphere_test.cpp texture_test.cpp toon_material_test.cpp glsl_library_test.cpp
          reference_shader_test.cpp litsphere_maps_test.cpp opacity_test.cpp lines_test.cpp
  LIBS hds_shading OpenImageIO::OpenImageIO
  LABELS shading)

# The same .glsl text compiled by the GL driver (llvmpipe without a GPU) and compared with C++.
hds_add_test(shading_glsl_gpu_tests
  SOURCES glsl_gpu_test.cpp
  LIBS hds_delegate hds_shading PkgConfig::EPOXY
  LABELS shading gpu)

# Regenerates stages/maps/ (see stages/maps/README.md).
add_executable(hds_make_litsphere_maps make_litsphere_maps.cpp)
target_link_libraries(hds_make_litsphere_maps PRIVATE hds_shading)

# Without a context the GPU formula test fails (it must not pass without running): glvnd given
# no EGL vendor stands in for a machine without EGL. HDS_ALLOW_NO_EGL=1 is the only way to skip.
set(no_egl_vendor "__EGL_VENDOR_LIBRARY_FILENAMES=${CMAKE_CURRENT_BINARY_DIR}/no_such_vendor.json")
add_test(NAME shading_glsl_gpu_fails_without_egl
  COMMAND shading_glsl_gpu_tests --gtest_filter=GlslLibrary.GpuAndCpuEvaluateTheSameFormulas)
set_tests_properties(shading_glsl_gpu_fails_without_egl PROPERTIES
  ENVIRONMENT "${no_egl_vendor}" LABELS "shading;gpu"
  PASS_REGULAR_EXPRESSION "no EGL OpenGL 4.5 context on this machine.*\\[  FAILED  \\] GlslLibrary")
add_test(NAME shading_glsl_gpu_skips_only_when_allowed
  COMMAND shading_glsl_gpu_tests --gtest_filter=GlslLibrary.GpuAndCpuEvaluateTheSameFormulas)
set_tests_properties(shading_glsl_gpu_skips_only_when_allowed PROPERTIES
  ENVIRONMENT "${no_egl_vendor};HDS_ALLOW_NO_EGL=1" LABELS "shading;gpu"
  PASS_REGULAR_EXPRESSION "\\[  SKIPPED \\] GlslLibrary")
