// hdstylized serve: the interactive lookdev and paint page (docs/serve.md). The render thread
// is this one (it owns the GL context); the network runs on its own thread.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "base/interrupt.h"
#include "schemas/layer_file.h"
#include "schemas/stage_open.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/serve/lookdev_session.h"
#include "tools/serve/web_server.h"

namespace hds {

namespace {

const char* kServeUsage =
    "usage: hdstylized serve STAGE [--port N] [--bind ADDRESS] [--edits LAYER.usda]\n"
    "                        [--resolution WxH] [--idle-supersample N]\n"
    "\n"
    "Serves the lookdev and paint page for STAGE at http://ADDRESS:N/ (default 127.0.0.1:8470;\n"
    "--port 0 picks a free port, printed on the first line). Saving writes LAYER (default\n"
    "STAGE's name with .edits.usda, in the current folder): the painted offsets, over\n"
    "LAYER's name with .look.usda (the edited controls and lights) when there are look\n"
    "edits, and the strokes in LAYER's name with .strokes.json, which `hdstylized paint`\n"
    "re-paints into the same LAYER. The input is never written.\n"
    "--bind ADDRESS listens on another address than localhost (the page has no login).\n"
    "--resolution WxH is the viewport (default 960x540); --idle-supersample N the N×N\n"
    "supersampling of the frame shown once the view rests (default 2).\n";

bool ParseResolution(const std::string& text, glm::ivec2* out) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x') return false;
  if (w < 16 || h < 16 || w > 8192 || h > 8192) return false;
  *out = glm::ivec2(w, h);
  return true;
}

}  // namespace

int RunServe(int argc, char** argv) {
  namespace fs = std::filesystem;
  LookdevOptions options;
  std::string bind = "127.0.0.1", resolution;
  int port = 8470;
  ArgReader args(argc, argv, "serve");
  while (args.Next()) {
    const std::string& a = args.flag();
    bool ok = true;
    if (a == "--port")
      ok = args.IntValue(&port, 0, 65535);
    else if (a == "--bind")
      ok = args.Value(&bind);
    else if (a == "--edits")
      ok = args.Value(&options.editsPath);
    else if (a == "--resolution")
      ok = args.Value(&resolution) &&
           (ParseResolution(resolution, &options.resolution) ||
            args.Fail("--resolution '" + resolution + "' must be WxH, 16 to 8192 each"));
    else if (a == "--idle-supersample")
      ok = args.IntValue(&options.idleSupersample, 1, 8);
    else if (a == "-h" || a == "--help") {
      std::fputs(kServeUsage, stdout);
      return 0;
    } else if (!a.empty() && a[0] == '-')
      ok = args.Fail("unknown option '" + a + "'");
    else if (options.stagePath.empty())
      options.stagePath = a;
    else
      ok = args.Fail("unexpected argument '" + a + "'");
    if (!ok) {
      std::fputs(kServeUsage, stderr);
      return 2;
    }
  }
  if (options.stagePath.empty()) {
    std::fputs(kServeUsage, stderr);
    return 2;
  }
  if (options.editsPath.empty())
    options.editsPath = fs::path(options.stagePath).stem().string() + ".edits.usda";
  if (!IsWritableLayerPath(options.editsPath)) {
    std::fprintf(stderr, "hdstylized serve: --edits '%s' must end in .usda, .usd or .usdc\n",
                 options.editsPath.c_str());
    return 2;
  }

  Diagnostics diag;
  std::shared_ptr<Stage> stage = OpenStage(options.stagePath, diag, StageOpenOptions{});
  PrintDiagnostics(diag);
  if (!stage || diag.HasErrors()) return 1;
  std::string error;
  std::unique_ptr<RenderDelegate> renderer = RenderDelegate::Create(&error);
  if (!renderer) return ReportError("serve", "no GL context: " + error);

  std::unique_ptr<LookdevSession> session;
  WebServer server({[&](ClientId c) { session->Open(c); },
                    [&](ClientId c, std::string text) { session->Post(c, std::move(text)); },
                    [&](ClientId c) { session->Close(c); }});
  session = std::make_unique<LookdevSession>(options, stage, std::move(renderer), &server);
  std::error_code ec;
  for (const std::string& written :
       {options.editsPath, session->lookPath(), session->strokesPath()})
    for (const std::shared_ptr<const Layer>& layer : stage->usedLayers())
      if (fs::equivalent(layer->identifier, written, ec))
        return ReportError("serve", "saving would write '" + written +
                                        "', a file of the input stage; choose another --edits");
  if (!server.Listen(bind, port, &error)) return ReportError("serve", error);
  server.Start();
  std::printf("serving http://%s:%d/ (edits: %s)\n", bind.c_str(), server.port(),
              options.editsPath.c_str());
  std::fflush(stdout);
  session->Run();
  server.Stop();
  if (InterruptSignal() != 0) std::fprintf(stderr, "hdstylized serve: stopped\n");
  return 0;
}

}  // namespace hds
