# libFuzzer targets, built only with -DHDS_FUZZ=ON and clang:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 -DHDS_FUZZ=ON
#   cmake --build build-fuzz --target fuzz_usda
#   build-fuzz/bin/fuzz_usda -max_total_time=60 tests/fuzz/corpus_usda
# tools/fuzz.sh SECONDS does all of it for every target (CI runs it for a minute each).
if(HDS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HDS_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  set(HDS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                     -fno-omit-frame-pointer)
  # What every target needs from base/ and schemas/ besides its own format: diagnostics, values, the
  # layer, and the guards every reader goes through (interrupts, memory budget, regular files,
  # atomic writes). Each target compiles its sources itself, with the fuzzer's flags.
  set(HDS_FUZZ_SUPPORT_SOURCES
    ${CMAKE_SOURCE_DIR}/base/diagnostics.cpp ${CMAKE_SOURCE_DIR}/base/value.cpp
    ${CMAKE_SOURCE_DIR}/schemas/layer.cpp ${CMAKE_SOURCE_DIR}/base/usda_types.cpp
    ${CMAKE_SOURCE_DIR}/base/interrupt.cpp ${CMAKE_SOURCE_DIR}/base/memory_budget.cpp
    ${CMAKE_SOURCE_DIR}/base/regular_file.cpp ${CMAKE_SOURCE_DIR}/base/atomic_file.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_memory_budget.cpp)
  set(HDS_USDA_SOURCES
    ${CMAKE_SOURCE_DIR}/schemas/usda_parser.cpp ${CMAKE_SOURCE_DIR}/schemas/usda_writer.cpp)
  file(GLOB HDS_GLTF_SOURCES ${CMAKE_SOURCE_DIR}/schemas/gltf_*.cpp)
  list(APPEND HDS_GLTF_SOURCES
    ${CMAKE_SOURCE_DIR}/base/json_depth.cpp ${CMAKE_SOURCE_DIR}/schemas/asset_folders.cpp)
  # Binary USD: the crate reader (and writer), and usdz opening (which reads every format).
  set(HDS_CRATE_SOURCES
    ${CMAKE_SOURCE_DIR}/schemas/crate_file.cpp ${CMAKE_SOURCE_DIR}/schemas/crate_values.cpp
    ${CMAKE_SOURCE_DIR}/schemas/crate_reader.cpp ${CMAKE_SOURCE_DIR}/schemas/crate_writer.cpp
    ${CMAKE_SOURCE_DIR}/schemas/fast_compression.cpp ${CMAKE_SOURCE_DIR}/schemas/integer_coding.cpp
    ${CMAKE_SOURCE_DIR}/base/mapped_file.cpp)

  add_executable(fuzz_usda fuzz_usda.cpp ${CMAKE_SOURCE_DIR}/tests/parser/layer_compare.cpp
    ${HDS_USDA_SOURCES} ${HDS_FUZZ_SUPPORT_SOURCES})
  target_link_libraries(fuzz_usda PRIVATE glm::glm)

  add_executable(fuzz_gltf fuzz_gltf.cpp ${HDS_GLTF_SOURCES} ${HDS_FUZZ_SUPPORT_SOURCES})
  target_link_libraries(fuzz_gltf PRIVATE glm::glm TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)

  add_executable(fuzz_crate fuzz_crate.cpp ${HDS_CRATE_SOURCES} ${HDS_FUZZ_SUPPORT_SOURCES})
  target_link_libraries(fuzz_crate PRIVATE glm::glm PkgConfig::LZ4)

  add_executable(fuzz_usdz fuzz_usdz.cpp ${HDS_CRATE_SOURCES} ${HDS_GLTF_SOURCES}
    ${HDS_USDA_SOURCES} ${HDS_FUZZ_SUPPORT_SOURCES}
    ${CMAKE_SOURCE_DIR}/base/usdz_package.cpp ${CMAKE_SOURCE_DIR}/schemas/layer_file.cpp
    ${CMAKE_SOURCE_DIR}/schemas/mtlx_layer.cpp)
  target_link_libraries(fuzz_usdz PRIVATE glm::glm TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
    PkgConfig::LZ4 PkgConfig::LIBZIP pugixml::pugixml)

  foreach(target fuzz_usda fuzz_gltf fuzz_crate fuzz_usdz)
    target_compile_options(${target} PRIVATE ${HDS_FUZZ_FLAGS})
    target_link_options(${target} PRIVATE ${HDS_FUZZ_FLAGS})
  endforeach()
endif()
