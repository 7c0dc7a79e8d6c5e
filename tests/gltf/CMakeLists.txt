hds_add_test(gltf_tests
  SOURCES gltf_samples_test.cpp gltf_authored_test.cpp gltf_bad_input_test.cpp gltf_stage_test.cpp
  LIBS hds_schemas TinyGLTF::TinyGLTF
  LABELS gltf)
