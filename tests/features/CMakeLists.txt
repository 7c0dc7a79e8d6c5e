hds_add_test(feature5_tests
  SOURCES ${CMAKE_SOURCE_DIR}/tests/delegate/render_fixture.cpp feature5_test.cpp
  LIBS hds_delegate hds_shading hds_schemas
  LABELS render)
