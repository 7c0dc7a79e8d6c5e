# The mesh refinement engine (OpenSubdiv Far). Built from its own source so the tests do not
# wait on the rest of hds_delegate.
hds_add_test(test_subdiv
  SOURCES test_refiner_basics.cpp test_refiner_hard_cases.cpp test_refiner_convergence.cpp
          test_refiner_face_varying.cpp test_refiner_limit.cpp
          ${CMAKE_SOURCE_DIR}/delegate/mesh_refiner.cpp ${CMAKE_SOURCE_DIR}/delegate/limit_tessellator.cpp
  LIBS OpenSubdiv::osdCPU glm::glm
  LABELS subdiv hard_case)
