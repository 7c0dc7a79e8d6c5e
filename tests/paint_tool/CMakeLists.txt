# `hdstylized paint` end to end: runs the built binary on small stages and renders its output
# through the real delegate (llvmpipe in CI).
hds_add_test(paint_tool_tests
  SOURCES paint_tool_test.cpp paint_tool_fixture.cpp ${CMAKE_SOURCE_DIR}/tests/delegate/render_fixture.cpp
  LIBS hds_delegate hds_shading hds_schemas
  LABELS paint)
add_dependencies(paint_tool_tests hdstylized)  # the tests run the binary
