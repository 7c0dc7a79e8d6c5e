hds_add_test(delegate_tests
  SOURCES render_fixture.cpp terminator_test.cpp change_tracking_test.cpp subdivision_render_test.cpp
          external_scenes_test.cpp robustness_test.cpp offset_poses_test.cpp
          shader_variant_test.cpp relight_test.cpp aov_test.cpp fidelity_test.cpp
          default_lights_test.cpp surface_look_test.cpp mtlx_look_test.cpp
          instancing_test.cpp session_edit_test.cpp opacity_test.cpp lines_test.cpp
  LIBS hds_output hds_delegate hds_shading hds_schemas
  LABELS render)
