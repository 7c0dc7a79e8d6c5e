# Chapter 6 end-to-end: the light-space lit sphere rendered through the delegate.
hds_add_test(litsphere_render_tests
  SOURCES ${CMAKE_SOURCE_DIR}/tests/delegate/render_fixture.cpp litsphere_render_test.cpp
  LIBS hds_delegate hds_shading hds_schemas
  LABELS render)
