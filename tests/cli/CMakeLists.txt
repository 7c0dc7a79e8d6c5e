# The one way the CLI tests run the binary (tests/cli/run_hds.h), shared by every CLI suite.
add_library(hds_cli_runner STATIC run_hds.cpp)
target_link_libraries(hds_cli_runner PUBLIC GTest::gtest)
target_compile_definitions(hds_cli_runner PRIVATE HDS_BINARY_DIR="${CMAKE_BINARY_DIR}")

# Runs build/bin/hdstylized as a child process: the malformed-stage corpus and the options.
hds_add_test(cli_tests
  SOURCES cli_test.cpp
  LIBS hds_cli_runner hds_output hds_delegate nlohmann_json::nlohmann_json
  LABELS cli)
add_dependencies(cli_tests hdstylized)

# render --quality presets (docs/accuracy/presets.json) against RenderSettings and flags.
hds_add_test(cli_quality_tests
  SOURCES quality_test.cpp
  LIBS hds_cli_runner nlohmann_json::nlohmann_json
  LABELS cli)
add_dependencies(cli_quality_tests hdstylized)

# render --strict: what stops a pipeline's render, and when.
hds_add_test(cli_strict_tests
  SOURCES strict_test.cpp
  LIBS hds_cli_runner hds_output hds_delegate
  LABELS cli)
add_dependencies(cli_strict_tests hdstylized)

# Hostile inputs (issue 25): crashes, hangs, over-reads and silent wrong results, each now a
# clear message; stages in tests/cli/hostile/.
hds_add_test(hostile_input_tests
  SOURCES hostile_input_test.cpp
  LIBS hds_cli_runner hds_output hds_delegate
  LABELS cli)
add_dependencies(hostile_input_tests hdstylized)

# Outputs: full disks, outputs that are inputs, checks before rendering, interrupts, the writer
# thread and compression options.
hds_add_test(cli_output_tests
  SOURCES full_disk_test.cpp output_checks_test.cpp interrupt_test.cpp async_output_test.cpp
  LIBS hds_cli_runner hds_output hds_delegate nlohmann_json::nlohmann_json
  LABELS cli)
add_dependencies(cli_output_tests hdstylized)

# Instancing: bad PointInstancer input, --stats and the id AOV's instance names.
hds_add_test(cli_instancing_tests
  SOURCES instancing_input_test.cpp
  LIBS hds_cli_runner hds_output hds_delegate nlohmann_json::nlohmann_json
  LABELS cli)
add_dependencies(cli_instancing_tests hdstylized)

# `hdstylized serve`'s start-up refusals (the page itself: tests/serve/, in a browser).
hds_add_test(cli_serve_tests
  SOURCES serve_cli_test.cpp
  LIBS hds_cli_runner
  LABELS cli serve)
add_dependencies(cli_serve_tests hdstylized)
