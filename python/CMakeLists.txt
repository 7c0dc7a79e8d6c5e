# The `hdstylized` Python module (pybind11): importable from this build folder
# (PYTHONPATH=build/python), installed by `cmake --install` into the system Python's
# site-packages with its type stubs. docs/python.md.

# Debian's python3-numpy, -pytest and -openimageio belong to the system Python; a pyenv or
# virtualenv python3 earlier in PATH has none of them, so /usr/bin/python3 is preferred.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(hds_python MODULE module.cpp errors.cpp values.cpp stage_bindings.cpp
                    session_bindings.cpp paint_bindings.cpp)
set_target_properties(hds_python PROPERTIES OUTPUT_NAME hdstylized
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(hds_python PRIVATE hds_paint hds_output hds_quality hds_delegate
                      hds_shading hds_schemas)
# The stubs beside the module, so editors completing against the build folder find them.
configure_file(hdstylized.pyi ${CMAKE_CURRENT_BINARY_DIR}/hdstylized.pyi COPYONLY)

# sysconfig's platlib: on Debian /usr/local/lib/python3.X/dist-packages, on the system Python's
# path and outside what dpkg manages (FindPython's Python3_SITEARCH is Debian's /usr/lib one).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE HDS_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE)
set(HDS_PYTHON_INSTALL_DIR "${HDS_PYTHON_PLATLIB}" CACHE PATH
    "Where cmake --install puts the hdstylized module (default: the Python's platlib)")
install(TARGETS hds_python LIBRARY DESTINATION ${HDS_PYTHON_INSTALL_DIR})
install(FILES hdstylized.pyi DESTINATION ${HDS_PYTHON_INSTALL_DIR})

if(HDS_BUILD_TESTS)
  # The pytest suite drives the module and compares with the hdstylized binary's outputs.
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES LABELS "python" TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};HDS_BINARY_DIR=${CMAKE_BINARY_DIR}")
endif()
