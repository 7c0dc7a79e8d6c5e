// hdstylized bench: the Google Benchmark cases of tools/bench/ (parsing, composition,
// subdivision, rendering, RBF, glTF), with Google Benchmark's own flags
// (--benchmark_filter=REGEX, --benchmark_repetitions=N, --benchmark_format=json, ...), and
// `bench accuracy`, the measured accuracy report (tools/accuracy/accuracy_command.cpp).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "tools/commands.h"

namespace hds {

int RunBench(int argc, char** argv) {
  // `bench accuracy`: the accuracy/speed report (tools/accuracy/), not a Google Benchmark run.
  if (argc >= 2 && !std::strcmp(argv[1], "accuracy")) return RunBenchAccuracy(argc - 1, argv + 1);
  // argv[0] is "bench"; Google Benchmark takes it as the program name.
  std::vector<char*> args(argv, argv + argc);
  int count = int(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace hds
