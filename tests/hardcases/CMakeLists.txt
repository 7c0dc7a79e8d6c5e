# Hard cases across areas; each area adds its own test binary here.
hds_add_test(shading_hardcases_tests SOURCES shading_hardcases_test.cpp LIBS hds_shading
             LABELS hardcases shading)
