cmake_minimum_required(VERSION 3.25)
project(hdStylized VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The static libraries also link into the Python extension module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(HDS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HDS_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(HDS_BUILD_TESTS "Build the test suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(Dependencies)

# Third-party USD and glTF scenes the tests and benchmarks read (copies, with their licenses
# and checksums): part of the repository, so a clone alone builds and passes.
set(HDS_EXTERNAL_DIR "${CMAKE_SOURCE_DIR}/tests/data/external")

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(HDS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Source folders reach each other as <base/...>, <scene/...>, <schemas/...>, <shading/...>,
# <delegate/...>.
include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(base)
add_subdirectory(scene)
add_subdirectory(schemas)
add_subdirectory(shading)
add_subdirectory(delegate)
add_subdirectory(tools)

if(HDS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The Python module links the libraries above into a shared object that the system Python
# loads (its pytest suite registers after enable_testing); a sanitizer build's module would need
# the sanitizer runtime preloaded into Python.
if(NOT HDS_SANITIZE)
  add_subdirectory(python)
endif()
