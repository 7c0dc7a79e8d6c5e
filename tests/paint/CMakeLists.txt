hds_add_test(paint_tests
  SOURCES rbf_test.cpp brushes_test.cpp surface_distance_test.cpp light_poses_test.cpp stroke_test.cpp
  LIBS hds_shading
  LABELS paint)
