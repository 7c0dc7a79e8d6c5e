#pragma once
// One function per `hdstylized` subcommand; each returns the process exit code
// (0 success, 1 a user error reported on stderr, 2 a usage error).

namespace hds {
int RunRender(int argc, char** argv);         // tools/render_command.cpp
int RunInspect(int argc, char** argv);        // tools/inspect_command.cpp
int RunPaint(int argc, char** argv);          // tools/paint_command.cpp
int RunBench(int argc, char** argv);          // tools/bench_command.cpp
int RunConvert(int argc, char** argv);        // tools/convert_command.cpp
int RunBenchAccuracy(int argc, char** argv);  // tools/accuracy/accuracy_command.cpp
int RunSubmit(int argc, char** argv);         // tools/submit_command.cpp
int RunServe(int argc, char** argv);          // tools/serve/serve_command.cpp
// Reads render options as `render` does (argv[0] is "render"); false after printing a usage
// error. `submit` checks what it passes on before any task runs.
bool CheckRenderArgs(int argc, char** argv);  // tools/render_command.cpp
}  // namespace hds
