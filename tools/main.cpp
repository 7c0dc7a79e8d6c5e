// hdstylized: render, inspect, paint and benchmark stylized USD stages.

#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>

#include "base/frame_heap.h"
#include "base/interrupt.h"
#include "tools/commands.h"

namespace {

const char* kUsage =
    "usage: hdstylized <command> [options]\n"
    "\n"
    "commands:\n"
    "  render STAGE -o OUT   render frames of a stage (EXR/PNG); --help for options\n"
    "  inspect STAGE         print the composed prim tree, materials, animation, warnings\n"
    "  paint STAGE ...       apply lighting-offset brush strokes, write an offsets layer\n"
    "  serve STAGE           the interactive lookdev and paint page (docs/serve.md); --help\n"
    "  submit STAGE -o OUT --frames SPEC --engine slurm|opencue|deadline\n"
    "                        render a sequence as farm tasks (docs/farm.md); --help\n"
    "  convert IN OUT        one layer as text (.usda/.usd) or crate (.usdc), by OUT's extension\n"
    "  bench [FLAGS]         run the benchmarks (Google Benchmark flags, e.g.\n"
    "                        --benchmark_filter=Render)\n"
    "  bench accuracy [...]  error vs time of every quality knob (docs/accuracy.md)\n";

}  // namespace

int main(int argc, char** argv) {
  // First of all, so that a SIGINT or SIGTERM from here on ends the run the documented way
  // (exit 130, a message). Before main, while the ~260 shared libraries load, no handler can
  // exist yet and a signal takes the default action.
  hds::InstallInterruptHandlers();
  hds::KeepHeapBetweenFrames();  // each frame reuses the last one's memory
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const char* command = argv[1];
  try {
    if (!std::strcmp(command, "render")) return hds::RunRender(argc - 1, argv + 1);
    if (!std::strcmp(command, "inspect")) return hds::RunInspect(argc - 1, argv + 1);
    if (!std::strcmp(command, "paint")) return hds::RunPaint(argc - 1, argv + 1);
    if (!std::strcmp(command, "bench")) return hds::RunBench(argc - 1, argv + 1);
    if (!std::strcmp(command, "convert")) return hds::RunConvert(argc - 1, argv + 1);
    if (!std::strcmp(command, "submit")) return hds::RunSubmit(argc - 1, argv + 1);
    if (!std::strcmp(command, "serve")) return hds::RunServe(argc - 1, argv + 1);
  } catch (const hds::Interrupted& i) {
    // Thrown from the long loops (parse, compose, sync, texture reads); outputs are written
    // whole or not at all, so whatever is on disk is complete.
    std::fprintf(stderr, "hdstylized %s: interrupted (%s); files written so far are complete\n",
                 command, i.signal == SIGTERM ? "SIGTERM" : "SIGINT");
    return 130;
  } catch (const std::exception& e) {
    // Library code reports through Diagnostics; this only catches what must never happen
    // (allocation failure), so the user still gets one line and exit 1, not an abort.
    std::fprintf(stderr, "hdstylized %s: error: %s\n", command, e.what());
    return 1;
  }
  std::fprintf(stderr, "hdstylized: unknown command '%s'\n\n%s", command, kUsage);
  return 2;
}
