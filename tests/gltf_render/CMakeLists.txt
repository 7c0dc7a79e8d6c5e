# glTF samples rendered in-process through the delegate (llvmpipe).
hds_add_test(gltf_render_tests
  SOURCES gltf_render_test.cpp gltf_light_units_test.cpp
          ${CMAKE_SOURCE_DIR}/tests/delegate/render_fixture.cpp
  LIBS hds_output hds_delegate hds_shading hds_schemas
  LABELS render)
