# Hard cases across areas; each area adds its own test binary here.
hds_add_test(shading_hardcases_tests SOURCES shading_hardcases_test.cpp LIBS hds_shading
             LABELS hardcases shading)
hds_add_test(render_hardcases_tests
  SOURCES render_hardcases_test.cpp ${CMAKE_SOURCE_DIR}/tests/delegate/render_fixture.cpp
  LIBS hds_delegate hds_shading hds_schemas LABELS hardcases render)
