#pragma once
// The state behind `hdstylized serve`: one stage in a render session, the page's view (free
// orbit camera or a stage camera, time), the artist's edits (controls, light drags, brush
// strokes) with undo and redo, and saving them as layers. Messages from the page (JSON, see
// docs/serve.md) are queued by the network thread and applied on the render thread, which owns
// the GL context: between frames it applies every message that came in, renders one frame at
// interactive resolution, and once nothing has come in for a moment, the supersampled one.

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>

#include "delegate/render_session.h"
#include "tools/paint_session.h"
#include "tools/serve/edit_history.h"
#include "tools/serve/orbit_camera.h"
#include "tools/serve/web_server.h"

namespace hds {

struct LookdevOptions {
  std::string stagePath;
  std::string editsPath;            // the paint layer saved; look and strokes files beside it
  glm::ivec2 resolution{960, 540};  // the viewport
  int idleSupersample = 2;          // N×N for the frame shown once the view rests
};

class LookdevSession {
 public:
  LookdevSession(LookdevOptions options, std::shared_ptr<Stage> stage,
                 std::unique_ptr<RenderDelegate> renderer, WebServer* server);
  ~LookdevSession();

  // Network thread: a client connected, sent a message, left.
  void Open(ClientId client);
  void Post(ClientId client, std::string text);
  void Close(ClientId client);

  // Render thread: applies messages and renders until a signal (SIGINT, SIGTERM).
  void Run();

  // The files Save writes.
  std::string lookPath() const;
  std::string strokesPath() const;

 private:
  struct Message {
    ClientId client = 0;
    std::string text;  // "" with open/close below
    bool opened = false, closed = false;
  };
  using Json = nlohmann::json;

  void Handle(const Message& message);
  // One message: false with `error` (sent back to the client) when refused; nothing changes then.
  bool Apply(ClientId client, const Json& message, std::string* error);
  bool ApplySet(const Json& message, std::string* error);
  bool ApplyLight(const Json& message, std::string* error);
  bool ApplyStroke(const Json& message, std::string* error);
  bool ApplyPick(ClientId client, const Json& message, std::string* error);
  bool ApplyView(const Json& message, std::string* error);
  bool Undo(bool redo, std::string* error);
  bool Save(ClientId client, std::string* error);
  bool SetAttributes(const std::vector<AttributeChange>& changes, bool after, std::string* error);
  void PushOffsets();
  // When a layer of the stage changed on disk (checked once a second): the stage opened
  // again, with the session's edits and strokes applied to it again.
  void ReloadIfChanged();
  std::map<std::string, std::filesystem::file_time_type> LayerTimes() const;

  Json SceneDescription() const;
  Json MaterialDescription(const std::string& primPath) const;
  void RenderAndSend(bool idle);
  void SendAll(const std::string& text);

  LookdevOptions options_;
  std::shared_ptr<Stage> stage_;
  std::unique_ptr<RenderDelegate> renderer_;
  std::unique_ptr<RenderSession> session_;
  PaintSession painting_;
  EditHistory history_;
  WebServer* server_;

  // The view.
  Orbit orbit_;
  std::string cameraPath_;  // "": the orbit
  double time_ = 0.0;
  int gesture_ = 0;
  long long lastSeq_ = 0;  // of the last message applied, echoed with frames (latency)
  std::string lastKind_;   // its type

  RenderResult pick_;      // AOVs of the last interactive frame: picking and strokes
  CameraData pickCamera_;  // the camera it was seen through
  bool dirty_ = true, refined_ = false;
  // The pick AOVs change only when what is seen moves (view, time, geometry edits): light
  // drags and strokes render color alone.
  bool pickStale_ = true;
  std::vector<ClientId> clients_;
  std::map<std::string, std::filesystem::file_time_type> layerTimes_;

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Message> inbox_;
};

}  // namespace hds
