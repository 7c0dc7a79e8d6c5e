#include "tools/serve/lookdev_session.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "base/interrupt.h"
#include "base/json_depth.h"
#include "schemas/layer_file.h"
#include "schemas/light.h"
#include "schemas/material.h"
#include "schemas/schema_registry.h"
#include "schemas/stage_open.h"
#include "schemas/xformable.h"
#include "shading/stroke.h"
#include "tools/cli_util.h"
#include "tools/serve/frame_image.h"

namespace hds {

namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

// How long the view must rest before the supersampled frame replaces the interactive one.
constexpr auto kIdleDelay = std::chrono::milliseconds(250);
constexpr size_t kMaxValueNumbers = size_t(1) << 20;  // an edited array's size

Json ToJson(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

bool ReadVec3(const Json& j, glm::dvec3* out) {
  if (!j.is_array() || j.size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    if (!j[i].is_number() || !std::isfinite(j[i].get<double>())) return false;
    (*out)[i] = j[i].get<double>();
  }
  return true;
}

bool ReadNumber(const Json& message, const char* key, double* out) {
  auto it = message.find(key);
  if (it == message.end() || !it->is_number() || !std::isfinite(it->get<double>())) return false;
  *out = it->get<double>();
  return true;
}

std::string ReadString(const Json& message, const char* key) {
  auto it = message.find(key);
  return it != message.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// A stage value for the page: {"type", "array", "numbers" or "strings"}.
Json ValueToJson(const Value& v) {
  Json j = {{"type", v.typeName()}, {"array", v.isArray()}};
  if (v.IsNumeric())
    j["numbers"] = v.numbers();
  else if (v.IsText())
    j["strings"] = v.strings();
  return j;
}

// The page's value for an attribute of `shape`'s type: the same element type, numbers
// (finite) or strings.
bool ValueFromJson(const Json& j, const Attribute& shape, Value* out, std::string* error) {
  const std::string& type = shape.typeName;
  const bool array = type.size() > 2 && type.compare(type.size() - 2, 2, "[]") == 0;
  const std::string element = array ? type.substr(0, type.size() - 2) : type;
  if (j.is_object() && j.contains("numbers") && j["numbers"].is_array()) {
    const Json& list = j["numbers"];
    if (list.size() > kMaxValueNumbers) return *error = "too many numbers", false;
    std::vector<double> numbers;
    for (const Json& n : list) {
      if (!n.is_number() || !std::isfinite(n.get<double>()))
        return *error = "every number must be finite", false;
      numbers.push_back(n.get<double>());
    }
    *out = Value::Numbers(element, std::move(numbers), array);
    return true;
  }
  if (j.is_object() && j.contains("strings") && j["strings"].is_array()) {
    std::vector<std::string> strings;
    for (const Json& s : j["strings"]) {
      if (!s.is_string()) return *error = "\"strings\" must hold strings", false;
      strings.push_back(s.get<std::string>());
    }
    if (!array && strings.size() != 1) return *error = "one string expected", false;
    *out = array ? Value::Texts(element, std::move(strings), true)
                 : Value::Text(element, std::move(strings[0]));
    return true;
  }
  *error = "\"value\" must be {\"numbers\": [...]} or {\"strings\": [...]}";
  return false;
}

Value MatrixValue(const glm::dmat4& m) {
  std::vector<double> n;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) n.push_back(m[row][col]);
  return Value::Numbers("matrix4d", std::move(n), false);
}

// What the brushes' radius in pixels is in world units at a surface `depth` in front of the
// camera seen in an image `height` pixels high.
double WorldPerPixel(const CameraData& camera, double depth, int height) {
  const double aperture = camera.verticalAperture / 10.0;  // tenths of a unit, as USD
  return (camera.orthographic ? aperture : depth * camera.verticalAperture / camera.focalLength) /
         double(height);
}

}  // namespace

LookdevSession::LookdevSession(LookdevOptions options, std::shared_ptr<Stage> stage,
                               std::unique_ptr<RenderDelegate> renderer, WebServer* server)
    : options_(std::move(options)),
      stage_(std::move(stage)),
      renderer_(std::move(renderer)),
      painting_(stage_),
      server_(server) {
  session_ = std::make_unique<RenderSession>(stage_, *renderer_);
  time_ = stage_->timeRange().startTimeCode;
  FrameStats stats;
  session_->Sync(time_, stats);
  glm::dvec3 lo(-1.0), hi(1.0);
  session_->index().ComputeBounds(&lo, &hi);
  orbit_ = FrameBox(lo, hi);
  layerTimes_ = LayerTimes();
}

LookdevSession::~LookdevSession() = default;

std::string LookdevSession::lookPath() const {
  std::filesystem::path p(options_.editsPath);
  return (p.parent_path() / (p.stem().string() + ".look" + p.extension().string())).string();
}

std::string LookdevSession::strokesPath() const {
  std::filesystem::path p(options_.editsPath);
  return (p.parent_path() / (p.stem().string() + ".strokes.json")).string();
}

void LookdevSession::Open(ClientId client) {
  std::lock_guard<std::mutex> lock(mutex_);
  inbox_.push_back({client, "", true, false});
  wake_.notify_one();
}

void LookdevSession::Post(ClientId client, std::string text) {
  std::lock_guard<std::mutex> lock(mutex_);
  inbox_.push_back({client, std::move(text), false, false});
  wake_.notify_one();
}

void LookdevSession::Close(ClientId client) {
  std::lock_guard<std::mutex> lock(mutex_);
  inbox_.push_back({client, "", false, true});
  wake_.notify_one();
}

void LookdevSession::Run() {
  auto lastChange = Clock::now(), lastCheck = Clock::now();
  while (true) {
    std::deque<Message> batch;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      const bool refinePending = !refined_ && !clients_.empty();
      // The wait ends at least every 200 ms, so a signal stops the loop promptly.
      auto ready = [&] { return !inbox_.empty() || InterruptSignal() != 0; };
      if (refinePending)
        wake_.wait_until(lock, lastChange + kIdleDelay, ready);
      else
        wake_.wait_for(lock, std::chrono::milliseconds(200), ready);
      if (InterruptSignal() != 0) return;
      batch.swap(inbox_);
    }
    for (const Message& m : batch) Handle(m);
    if (Clock::now() - lastCheck >= std::chrono::seconds(1)) {
      ReloadIfChanged();
      lastCheck = Clock::now();
    }
    if (clients_.empty()) continue;
    if (dirty_) {
      RenderAndSend(false);
      lastChange = Clock::now();
    } else if (!refined_ && Clock::now() - lastChange >= kIdleDelay) {
      RenderAndSend(true);
    }
  }
}

void LookdevSession::SendAll(const std::string& text) {
  for (ClientId c : clients_) server_->SendText(c, text);
}

void LookdevSession::Handle(const Message& message) {
  if (message.opened) {
    clients_.push_back(message.client);
    server_->SendText(message.client, SceneDescription().dump());
    dirty_ = true;
    return;
  }
  if (message.closed) {
    // A stroke is one message: a client that leaves mid-stroke never sent it, so the
    // session and the edits stay as they were.
    clients_.erase(std::remove(clients_.begin(), clients_.end(), message.client), clients_.end());
    return;
  }
  // Depth first: the parser recurses per level (base/json_depth.h).
  const bool tooDeep = JsonNestingDepth(message.text) > kMaxJsonDepth;
  Json json = tooDeep ? Json() : Json::parse(message.text, nullptr, false);
  std::string error;
  long long seq = 0;
  if (tooDeep) {
    error = "the message nests deeper than " + std::to_string(kMaxJsonDepth) + " levels";
  } else if (json.is_discarded() || !json.is_object() || !json.contains("type") ||
             !json["type"].is_string()) {
    error = "a message is a JSON object with a \"type\"";
  } else {
    if (json.contains("seq") && json["seq"].is_number_integer()) seq = json["seq"].get<long long>();
    if (Apply(message.client, json, &error)) {
      lastSeq_ = seq;
      lastKind_ = json["type"].get<std::string>();
      return;
    }
  }
  Json reply = {{"type", "error"}, {"seq", seq}, {"message", error}};
  server_->SendText(message.client, reply.dump());
}

bool LookdevSession::Apply(ClientId client, const Json& m, std::string* error) {
  const std::string type = m["type"].get<std::string>();
  if (type == "hello") {
    server_->SendText(client, SceneDescription().dump());
    return true;
  }
  if (type == "view") return ApplyView(m, error);
  if (type == "time") {
    double t;
    const StageTimeRange& range = stage_->timeRange();
    if (!ReadNumber(m, "time", &t)) return *error = "\"time\" must be a finite number", false;
    if (range.authored && (t < range.startTimeCode || t > range.endTimeCode))
      return *error = "time " + NumberText(t) + " is outside the stage's range " +
                      NumberText(range.startTimeCode) + "-" + NumberText(range.endTimeCode),
             false;
    time_ = t;
    dirty_ = pickStale_ = true;
    return true;
  }
  if (type == "set") return ApplySet(m, error);
  if (type == "light") return ApplyLight(m, error);
  if (type == "pick" || type == "select") return ApplyPick(client, m, error);
  if (type == "stroke") return ApplyStroke(m, error);
  if (type == "undo" || type == "redo") return Undo(type == "redo", error);
  if (type == "save") return Save(client, error);
  *error = "unknown message type '" + type.substr(0, 40) + "'";
  return false;
}

bool LookdevSession::ApplyView(const Json& m, std::string* error) {
  const std::string camera = ReadString(m, "camera");
  if (!camera.empty()) {
    const Prim* prim = stage_->GetPrim(camera);
    if (!prim || !prim->IsA("Camera"))
      return *error = "'" + camera.substr(0, 200) + "' is not a camera of the stage", false;
    cameraPath_ = camera;
    dirty_ = pickStale_ = true;
    return true;
  }
  Orbit o = orbit_;
  if (m.contains("target") && !ReadVec3(m["target"], &o.target))
    return *error = "\"target\" must be three finite numbers", false;
  for (auto [key, field] :
       {std::pair{"yaw", &o.yaw}, {"pitch", &o.pitch}, {"distance", &o.distance}})
    if (m.contains(key) && !ReadNumber(m, key, field))
      return *error = std::string("\"") + key + "\" must be a finite number", false;
  if (!o.IsValid())
    return *error = "the view needs a positive distance and a pitch inside (-90, 90)", false;
  orbit_ = o;
  cameraPath_.clear();
  dirty_ = pickStale_ = true;
  return true;
}

bool LookdevSession::SetAttributes(const std::vector<AttributeChange>& changes, bool after,
                                   std::string* error) {
  for (const AttributeChange& c : changes)
    if (!session_->SetAttribute(c.prim, after ? c.after : c.before, error)) return false;
  for (const AttributeChange& c : changes) {
    const Prim* prim = stage_->GetPrim(c.prim);
    if (!prim || !IsLight(*prim)) pickStale_ = true;  // a light moves no surface
  }
  dirty_ = true;
  return true;
}

bool LookdevSession::ApplySet(const Json& m, std::string* error) {
  const std::string primPath = ReadString(m, "prim"), name = ReadString(m, "attribute");
  const Prim* prim = stage_->GetPrim(primPath);
  if (!prim) return *error = "no prim <" + primPath.substr(0, 200) + ">", false;
  const Attribute* current = prim->GetAttribute(name);
  if (!current)
    return *error = "<" + primPath + "> has no attribute '" + name.substr(0, 100) + "'", false;
  if (!m.contains("value")) return *error = "\"value\" is missing", false;
  Value value;
  if (!ValueFromJson(m["value"], *current, &value, error)) return false;
  AttributeChange change{primPath, *current, *current};
  if (!session_->SetValue(primPath, name, value, error)) return false;
  change.after = *stage_->GetPrim(primPath)->GetAttribute(name);
  const int gesture =
      m.contains("gesture") && m["gesture"].is_number_integer() ? m["gesture"].get<int>() : 0;
  history_.Record({{change}, false, gesture});
  dirty_ = pickStale_ = true;
  return true;
}

bool LookdevSession::ApplyLight(const Json& m, std::string* error) {
  const std::string primPath = ReadString(m, "prim");
  const Prim* light = stage_->GetPrim(primPath);
  if (!light || !IsLight(*light))
    return *error = "'" + primPath.substr(0, 200) + "' is not a light of the stage", false;
  glm::dvec3 toward;
  if (!m.contains("direction") || !ReadVec3(m["direction"], &toward) || glm::length(toward) < 1e-9)
    return *error = "\"direction\" must be three finite numbers, not all zero", false;
  // A distant light turns so that its -Z shines along -direction; a light with a position
  // (sphere, rect, disk, spot) also moves there, at its distance from the view's target, so
  // that it lights the model from that side. Authored as one matrix, whatever ops it had.
  const glm::dmat4 world = ComputeWorldTransform(*light, time_);
  const glm::dmat4 parent =
      light->parent() ? ComputeWorldTransform(*light->parent(), time_) : glm::dmat4(1.0);
  glm::dmat4 aimed = LightRotationToward(toward);
  aimed[3] = world[3];
  if (ReadLight(*light, time_).type != LightType::Distant) {
    const double reach = std::max(glm::length(glm::dvec3(world[3]) - orbit_.target), 1e-6);
    aimed[3] = glm::dvec4(orbit_.target + glm::normalize(toward) * reach, 1.0);
  }
  const glm::dmat4 local = glm::inverse(parent) * aimed;
  std::vector<AttributeChange> changes;
  auto change = [&](const std::string& name, const std::string& type, const Value& v) {
    const Attribute* a = light->GetAttribute(name);
    AttributeChange c{primPath, a ? *a : Attribute{}, Attribute{}};
    if (!a) c.before.name = name, c.before.typeName = type;
    c.after = c.before;
    c.after.isFallback = false;
    c.after.timeSamples.clear();
    c.after.defaultValue = v;
    changes.push_back(std::move(c));
  };
  change("xformOp:transform", "matrix4d", MatrixValue(local));
  change("xformOpOrder", "token[]", Value::Texts("token", {"xformOp:transform"}, true));
  if (!SetAttributes(changes, true, error)) return false;
  const int gesture =
      m.contains("gesture") && m["gesture"].is_number_integer() ? m["gesture"].get<int>() : 0;
  history_.Record({changes, false, gesture});
  return true;
}

bool LookdevSession::ApplyPick(ClientId client, const Json& m, std::string* error) {
  if (m["type"] == "select") {
    const std::string path = ReadString(m, "prim");
    if (!stage_->GetPrim(path)) return *error = "no prim <" + path.substr(0, 200) + ">", false;
    server_->SendText(client, Json({{"type", "picked"},
                                    {"prim", path},
                                    {"seq", m.value("seq", 0)},
                                    {"material", MaterialDescription(path)}})
                                  .dump());
    return true;
  }
  double x, y;
  if (!ReadNumber(m, "x", &x) || !ReadNumber(m, "y", &y))
    return *error = "\"x\" and \"y\" must be finite numbers", false;
  if (pick_.width == 0 || x < 0 || y < 0 || x >= pick_.width || y >= pick_.height)
    return *error = "the pixel is outside the frame", false;
  const size_t pixel = size_t(y) * size_t(pick_.width) + size_t(x);
  const int id = int(pick_.id[pixel] + 0.5f);
  Json reply = {{"type", "picked"}, {"prim", ""}, {"seq", m.value("seq", 0)}};
  if (id >= 1 && id <= int(pick_.primPaths.size())) {
    const std::string& path = pick_.primPaths[size_t(id - 1)];
    reply["prim"] = path;
    reply["material"] = MaterialDescription(path);
  }
  server_->SendText(client, reply.dump());
  return true;
}

bool LookdevSession::ApplyStroke(const Json& m, std::string* error) {
  if (!m.contains("stroke") || !m["stroke"].is_object() || !m.contains("points") ||
      !m["points"].is_array() || m["points"].empty())
    return *error = "a stroke message has \"stroke\" (the brush) and \"points\" (pixels)", false;
  if (pick_.width == 0) return *error = "no frame to paint on yet", false;
  double radiusPixels;
  if (!ReadNumber(m, "radiusPixels", &radiusPixels) || radiusPixels <= 0 || radiusPixels > 4096)
    return *error = "\"radiusPixels\" must be a number in (0, 4096]", false;
  // The mesh under the first point the stroke lays on one; the points on it become the
  // object-space centerline the paint tool reads.
  std::string mesh;
  glm::dmat4 toObject(1.0);
  double objectRadius = 0.0;
  Json centerline = Json::array();
  for (const Json& p : m["points"]) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      return *error = "\"points\" must be [x, y] pixels", false;
    const double x = p[0].get<double>(), y = p[1].get<double>();
    if (!(x >= 0 && y >= 0 && x < pick_.width && y < pick_.height)) continue;
    const size_t pixel = size_t(y) * size_t(pick_.width) + size_t(x);
    const int id = int(pick_.id[pixel] + 0.5f);
    if (id < 1 || id > int(pick_.primPaths.size())) continue;
    const std::string& hit = pick_.primPaths[size_t(id - 1)];
    const Prim* prim = stage_->GetPrim(hit);
    if (!prim || !prim->IsA("Mesh")) continue;
    if (mesh.empty()) {
      mesh = hit;
      toObject = glm::inverse(ComputeWorldTransform(*prim, time_));
      const double world =
          radiusPixels * WorldPerPixel(pickCamera_, pick_.depth[pixel], pick_.height);
      objectRadius = glm::length(glm::dvec3(toObject * glm::dvec4(world, 0, 0, 0)));
    }
    if (hit != mesh) continue;
    const glm::dvec4 world(pick_.position[3 * pixel], pick_.position[3 * pixel + 1],
                           pick_.position[3 * pixel + 2], 1.0);
    centerline.push_back(ToJson(glm::dvec3(toObject * world)));
  }
  if (mesh.empty()) return *error = "the stroke does not touch a mesh", false;
  // The record the stroke file keeps, checked by the stroke file's own reader.
  Json record = m["stroke"];
  record["mesh"] = mesh;
  record["frame"] = time_;
  record["radius"] = objectRadius;
  record["centerline"] = {{"object", centerline}};
  Diagnostics diag;
  std::vector<Stroke> parsed = ParseStrokes(Json::array({record}).dump(), "stroke", diag);
  if (parsed.size() != 1 || diag.HasErrors())
    return *error = diag.Errors().empty() ? "invalid stroke" : diag.Errors()[0].message, false;
  PaintReport report;
  if (!painting_.Apply(parsed[0], &report, error)) return false;
  PushOffsets();
  history_.Record({{}, true, 0});
  Json reply = {{"type", "painted"},
                {"mesh", mesh},
                {"changedVertices", report.changedVertices},
                {"strokes", painting_.strokes().size()}};
  SendAll(reply.dump());
  return true;
}

// The paint session's offsets into the render session, for every primvar a stroke touched.
void LookdevSession::PushOffsets() {
  for (const auto& [mesh, primvar] : painting_.TouchedPrimvars()) {
    Attribute a = *painting_.Offsets(mesh, primvar);
    a.typeName = "float[]";
    a.isFallback = false;
    a.metadata["interpolation"] = Value::Text("token", "vertex");
    std::string ignored;  // the mesh and the type were checked when the stroke was applied
    session_->SetAttribute(mesh, a, &ignored);
  }
  dirty_ = true;
}

bool LookdevSession::Undo(bool redo, std::string* error) {
  std::optional<EditStep> step = redo ? history_.Redo() : history_.Undo();
  if (!step) return *error = redo ? "nothing to redo" : "nothing to undo", false;
  if (step->stroke) {
    if (redo ? !painting_.Redo() : !painting_.Undo())
      return *error = "the paint history is out of step", false;
    PushOffsets();
    return true;
  }
  return SetAttributes(step->changes, redo, error);
}

bool LookdevSession::Save(ClientId client, std::string* error) {
  // The look edits (controls, lights) are a layer over the input; the painted offsets a layer
  // over that, exactly as `hdstylized paint LOOK --strokes STROKES --out EDITS` writes it.
  Diagnostics diag;
  std::string base = options_.stagePath;
  const bool looks = !history_.EditedAttributes().empty();
  if (looks) {
    if (!WriteLayerFile(BuildLookLayer(*stage_, history_, lookPath(), base), lookPath(), diag))
      return *error =
                 diag.Errors().empty() ? "cannot write " + lookPath() : diag.Errors()[0].message,
             false;
    base = lookPath();
  }
  if (!WriteTextFileAtomic(strokesPath(), FormatStrokeFile(painting_.strokes()), error))
    return false;
  if (!WriteLayerFile(painting_.BuildLayer(options_.editsPath, base), options_.editsPath, diag))
    return *error = diag.Errors().empty() ? "cannot write " + options_.editsPath
                                          : diag.Errors()[0].message,
           false;
  Json reply = {{"type", "saved"},
                {"layer", options_.editsPath},
                {"strokes", strokesPath()},
                {"look", looks ? lookPath() : ""},
                {"paintBase", base}};
  server_->SendText(client, reply.dump());
  return true;
}

std::map<std::string, std::filesystem::file_time_type> LookdevSession::LayerTimes() const {
  std::map<std::string, std::filesystem::file_time_type> times;
  for (const std::shared_ptr<const Layer>& layer : stage_->usedLayers()) {
    std::error_code ec;
    const auto t = std::filesystem::last_write_time(layer->identifier, ec);
    if (!ec) times[layer->identifier] = t;
  }
  return times;
}

void LookdevSession::ReloadIfChanged() {
  if (LayerTimes() == layerTimes_) return;
  Diagnostics diag;
  std::shared_ptr<Stage> fresh = OpenStage(options_.stagePath, diag, StageOpenOptions{});
  if (!fresh || diag.HasErrors()) {
    layerTimes_ = LayerTimes();  // not again until the next change
    SendAll(Json({{"type", "error"},
                  {"message",
                   "the stage changed on disk and does not open; the session keeps "
                   "the last one: " +
                       (diag.Errors().empty() ? std::string("unreadable")
                                              : diag.Errors()[0].Format())}})
                .dump());
    return;
  }
  // The edits as they are now, carried over to the new stage: the look edits as one step,
  // the strokes painted again from the new offsets.
  std::vector<AttributeChange> looks;
  for (const auto& [prim, name] : history_.EditedAttributes())
    if (const Prim* p = stage_->GetPrim(prim))
      if (const Attribute* a = p->GetAttribute(name)) looks.push_back({prim, Attribute{}, *a});
  const std::vector<Stroke> strokes = painting_.strokes();
  stage_ = std::move(fresh);
  session_ = std::make_unique<RenderSession>(stage_, *renderer_);
  painting_ = PaintSession(stage_);
  history_ = EditHistory();
  layerTimes_ = LayerTimes();
  std::vector<std::string> problems;
  std::vector<AttributeChange> carried;
  for (AttributeChange& c : looks) {
    const Prim* p = stage_->GetPrim(c.prim);
    const Attribute* now = p ? p->GetAttribute(c.after.name) : nullptr;
    c.before = now ? *now : Attribute{c.after.name, c.after.typeName};
    std::string error;
    if (session_->SetAttribute(c.prim, c.after, &error))
      carried.push_back(std::move(c));
    else
      problems.push_back(error);
  }
  if (!carried.empty()) history_.Record({carried, false, 0});
  for (const Stroke& stroke : strokes) {
    PaintReport report;
    std::string error;
    if (!painting_.Apply(stroke, &report, &error)) {
      problems.push_back(error);
      continue;
    }
    history_.Record({{}, true, 0});
  }
  PushOffsets();
  pick_ = RenderResult();
  pickStale_ = true;
  SendAll(SceneDescription().dump());
  SendAll(Json({{"type", "reloaded"}, {"problems", problems}}).dump());
  dirty_ = true;
  refined_ = false;
}

nlohmann::json LookdevSession::SceneDescription() const {
  Json prims = Json::array(), cameras = Json::array(), lights = Json::array();
  for (const Prim* p : stage_->Traverse()) {
    prims.push_back({{"path", p->path()}, {"type", p->typeName()}});
    if (p->IsA("Camera")) cameras.push_back(p->path());
    if (IsLight(*p)) {
      const LightData light = ReadLight(*p, time_);
      lights.push_back({{"path", p->path()},
                        {"type", p->typeName()},
                        {"direction", ToJson(-light.Direction())}});
    }
  }
  const StageTimeRange& range = stage_->timeRange();
  return {{"type", "scene"},
          {"stage", options_.stagePath},
          {"edits", options_.editsPath},
          {"prims", prims},
          {"cameras", cameras},
          {"lights", lights},
          {"upAxis", std::string(1, stage_->upAxis())},
          {"time", {{"start", range.startTimeCode}, {"end", range.endTimeCode}, {"now", time_}}},
          {"resolution", {options_.resolution.x, options_.resolution.y}},
          {"orbit",
           {{"target", ToJson(orbit_.target)},
            {"yaw", orbit_.yaw},
            {"pitch", orbit_.pitch},
            {"distance", orbit_.distance}}}};
}

nlohmann::json LookdevSession::MaterialDescription(const std::string& primPath) const {
  const Prim* prim = stage_->GetPrim(primPath);
  const std::string materialPath = prim ? ComputeBoundMaterial(*stage_, *prim) : "";
  const Prim* material = materialPath.empty() ? nullptr : stage_->GetPrim(materialPath);
  Json shaders = Json::array();
  std::vector<const Prim*> stack = material ? material->children() : std::vector<const Prim*>();
  while (!stack.empty()) {
    const Prim* p = stack.back();
    stack.pop_back();
    for (const Prim* c : p->children()) stack.push_back(c);
    if (p->typeName() != "Shader") continue;
    const std::string id = p->Get("info:id", time_).AsString();
    std::set<std::string> names;
    for (const auto& [name, a] : p->attributes())
      if (name.rfind("inputs:", 0) == 0) names.insert(name);
    if (const SchemaDefinition* def = SchemaRegistry::Get().FindShader(id))
      for (const auto& [name, a] : def->fallbacks)
        if (name.rfind("inputs:", 0) == 0) names.insert(name);
    Json inputs = Json::array();
    for (const std::string& name : names) {
      const Attribute* a = p->GetAttribute(name);
      if (!a) continue;
      Json input = {{"name", name},
                    {"typeName", a->typeName},
                    {"value", ValueToJson(a->Get(time_))},
                    {"connected", !a->connections.empty()}};
      if (auto doc = a->metadata.find("doc"); doc != a->metadata.end())
        input["doc"] = doc->second.AsString();
      inputs.push_back(std::move(input));
    }
    shaders.push_back({{"path", p->path()}, {"id", id}, {"inputs", inputs}});
  }
  return {{"path", materialPath}, {"shaders", shaders}};
}

void LookdevSession::RenderAndSend(bool idle) {
  RenderRequest request;
  request.resolution = options_.resolution;
  request.supersample = idle ? options_.idleSupersample : 1;
  request.expectLightEdits = true;
  const bool pick = !idle && pickStale_;
  if (pick) {
    request.SetAov("id");
    request.SetAov("position");
    request.SetAov("depth");
  }
  if (cameraPath_.empty())
    request.freeCamera = orbit_.Camera(stage_->upAxis());
  else
    request.cameraPath = cameraPath_;
  FrameStats stats;
  RenderResult result;
  const auto start = Clock::now();
  session_->diagnostics() = Diagnostics();
  const bool ok = session_->Render(time_, request, stats, &result);
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  dirty_ = false;
  refined_ = idle || !ok;
  if (!ok) {
    const Diagnostics& d = session_->diagnostics();
    SendAll(Json({{"type", "error"},
                  {"seq", lastSeq_},
                  {"message", d.Errors().empty() ? "the frame failed" : d.Errors()[0].Format()}})
                .dump());
    return;
  }
  if (pick) {
    pickCamera_ = request.freeCamera ? *request.freeCamera
                                     : session_->index().cameras().at(cameraPath_).data();
    pick_ = result;
    pickStale_ = false;
  }
  Json passes = stats.passes;
  Json info = {{"type", "frame"},
               {"seq", lastSeq_},
               {"kind", lastKind_},
               {"width", result.width},
               {"height", result.height},
               {"supersample", request.supersample},
               {"time", time_},
               {"ms", ms},
               {"passes", passes},
               {"relit", std::find(stats.passes.begin(), stats.passes.end(), "relight") !=
                             stats.passes.end()},
               {"syncedPrims", stats.syncedPrims.size()},
               {"strokes", painting_.strokes().size()}};
  auto image = std::make_shared<const std::vector<uint8_t>>(
      DisplayImage(result.color, result.width, result.height));
  for (ClientId c : clients_) server_->SendFrame(c, info.dump(), image);
}

}  // namespace hds
