#include "shading/stroke.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "base/json_depth.h"
#include "base/regular_file.h"

namespace hds {
namespace {

using Json = nlohmann::json;

constexpr size_t kMaxQuoted = 40;  // characters of the input a message may quote

// At most kMaxQuoted characters of `text`: a message never echoes unbounded input.
std::string Bounded(const std::string& text) {
  return text.size() > kMaxQuoted ? text.substr(0, kMaxQuoted - 3) + "..." : text;
}

// A value for a message, without printing containers (they may be huge or deep).
std::string Describe(const Json& value) {
  std::string text;
  if (value.is_array())
    text = "an array of " + std::to_string(value.size()) + " elements";
  else if (value.is_object())
    text = "an object of " + std::to_string(value.size()) + " members";
  else if (value.is_string())
    text = "\"" + Bounded(value.get_ref<const std::string&>()) + "\"";
  else
    text = Bounded(value.dump());
  return text + " (" + value.type_name() + ")";
}

// Reads the fields of one stroke; every error names the stroke index and the field path.
class StrokeReader {
 public:
  StrokeReader(size_t index, const std::string& file, Diagnostics& diags)
      : index_(index), file_(file), diags_(diags) {}

  bool Failed() const { return failed_; }

  void Fail(const std::string& field, const std::string& expected, const Json* got) {
    std::string message =
        "stroke " + std::to_string(index_) + ": field \"" + field + "\": expected " + expected;
    message += got ? ", got " + Describe(*got) : ", but it is missing";
    diags_.Error({file_, 0, 0, ""}, message);
    failed_ = true;
  }

  void Warn(const std::string& message) {
    diags_.Warning({file_, 0, 0, ""}, "stroke " + std::to_string(index_) + ": " + message);
  }

  static const Json* Find(const Json& object, const std::string& key) {
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  std::string String(const Json& object, const std::string& path, const std::string& key) {
    const Json* value = Find(object, key);
    if (value && value->is_string() && !value->get<std::string>().empty())
      return value->get<std::string>();
    Fail(path + key, "a non-empty string", value);
    return "";
  }

  // One of `choices`: returns its index, -1 after an error.
  int Choice(const Json& object, const std::string& key, const std::vector<std::string>& choices) {
    const Json* value = Find(object, key);
    if (value && value->is_string())
      for (size_t i = 0; i < choices.size(); ++i)
        if (value->get<std::string>() == choices[i]) return static_cast<int>(i);
    std::string expected = "one of";
    for (size_t i = 0; i < choices.size(); ++i)
      expected += std::string(i ? ", " : " ") + "\"" + choices[i] + "\"";
    Fail(key, expected, value);
    return -1;
  }

  enum class Range { Any, Positive, NonNegative };
  double Number(const Json& object, const std::string& key, Range range) {
    const Json* value = Find(object, key);
    const char* expected = range == Range::Positive      ? "a number > 0"
                           : range == Range::NonNegative ? "a number >= 0"
                                                         : "a number";
    if (value && value->is_number()) {
      const double number = value->get<double>();
      if (std::isfinite(number) && (range != Range::Positive || number > 0.0) &&
          (range != Range::NonNegative || number >= 0.0))
        return number;
    }
    Fail(key, expected, value);
    return 0.0;
  }

  // A non-empty array of `dimension`-number arrays, flattened.
  bool Points(const Json& object, const std::string& path, const std::string& key, size_t dimension,
              std::vector<double>& flat) {
    const Json* value = Find(object, key);
    bool valid = value && value->is_array() && !value->empty();
    for (size_t i = 0; valid && i < value->size(); ++i) {
      const Json& point = (*value)[i];
      valid = point.is_array() && point.size() == dimension;
      for (size_t c = 0; valid && c < dimension; ++c)
        valid = point[c].is_number() && std::isfinite(point[c].get<double>());
      for (size_t c = 0; valid && c < dimension; ++c) flat.push_back(point[c].get<double>());
    }
    if (!valid) {
      Fail(
          path + key,
          "a non-empty array of [" + std::string(dimension == 2 ? "x, y" : "x, y, z") + "] numbers",
          value);
      flat.clear();
    }
    return valid;
  }

 private:
  size_t index_;
  const std::string& file_;
  Diagnostics& diags_;
  bool failed_ = false;
};

void ReadCenterline(StrokeReader& reader, const Json& object, Stroke& stroke) {
  const Json* centerline = StrokeReader::Find(object, "centerline");
  if (!centerline || !centerline->is_object() ||
      centerline->contains("screen") == centerline->contains("object")) {
    reader.Fail("centerline", "an object with exactly one of \"screen\" or \"object\"", centerline);
    return;
  }
  std::vector<double> flat;
  if (centerline->contains("object")) {
    if (reader.Points(*centerline, "centerline.", "object", 3, flat))
      for (size_t i = 0; i < flat.size(); i += 3)
        stroke.objectPoints.push_back({flat[i], flat[i + 1], flat[i + 2]});
    return;
  }
  stroke.inScreenSpace = true;
  const Json& screen = (*centerline)["screen"];
  if (!screen.is_object()) {
    reader.Fail("centerline.screen", "an object with \"camera\", \"resolution\", \"points\"",
                &screen);
    return;
  }
  stroke.screen.camera = reader.String(screen, "centerline.screen.", "camera");
  const Json* resolution = StrokeReader::Find(screen, "resolution");
  const bool resolutionValid =
      resolution && resolution->is_array() && resolution->size() == 2 &&
      (*resolution)[0].is_number_integer() && (*resolution)[1].is_number_integer() &&
      (*resolution)[0].get<long long>() > 0 && (*resolution)[1].get<long long>() > 0;
  if (!resolutionValid) {
    reader.Fail("centerline.screen.resolution", "[width, height], two positive integers",
                resolution);
  } else {
    stroke.screen.width = static_cast<int>((*resolution)[0].get<long long>());
    stroke.screen.height = static_cast<int>((*resolution)[1].get<long long>());
  }
  if (reader.Points(screen, "centerline.screen.", "points", 2, flat))
    for (size_t i = 0; i < flat.size(); i += 2)
      stroke.screen.points.push_back({flat[i], flat[i + 1]});
}

bool ReadStroke(const Json& object, size_t index, const std::string& file, Diagnostics& diags,
                Stroke& stroke) {
  StrokeReader reader(index, file, diags);
  if (!object.is_object()) {
    reader.Fail("(stroke)", "an object", &object);
    return false;
  }
  static const std::set<std::string> known = {"mesh",       "frame",  "brush",     "mode",
                                              "target",     "radius", "bandWidth", "magnitude",
                                              "centerline", "light",  "threshold"};
  for (auto it = object.begin(); it != object.end(); ++it)
    if (!known.count(it.key())) reader.Warn("unknown field \"" + it.key() + "\" ignored");

  stroke.mesh = reader.String(object, "", "mesh");
  const Json* frame = StrokeReader::Find(object, "frame");
  if (frame && frame->is_number() && std::isfinite(frame->get<double>())) {
    stroke.frame = frame->get<double>();
  } else if (!(frame && frame->is_string() && frame->get<std::string>() == "default")) {
    reader.Fail("frame", "a time code (number) or \"default\"", frame);
  }
  const int brush = reader.Choice(object, "brush", {"boundary", "intensity", "smooth"});
  if (brush >= 0) stroke.brush = static_cast<BrushKind>(brush);
  if (stroke.brush != BrushKind::Smooth || object.contains("mode")) {
    const int mode = reader.Choice(object, "mode", {"light", "dark"});
    if (mode >= 0) stroke.mode = static_cast<PaintMode>(mode);
  }
  const int target = reader.Choice(object, "target", {"diffuse", "specular"});
  if (target >= 0) stroke.target = static_cast<OffsetTarget>(target);
  stroke.radius = reader.Number(object, "radius", StrokeReader::Range::Positive);
  if (brush == static_cast<int>(BrushKind::Boundary) || object.contains("bandWidth"))
    stroke.bandWidth = reader.Number(object, "bandWidth", StrokeReader::Range::NonNegative);
  if (brush == static_cast<int>(BrushKind::Intensity) ||
      brush == static_cast<int>(BrushKind::Smooth) || object.contains("magnitude"))
    stroke.magnitude = reader.Number(object, "magnitude", StrokeReader::Range::NonNegative);
  if (object.contains("light")) stroke.light = reader.String(object, "", "light");
  if (object.contains("threshold"))
    stroke.threshold = reader.Number(object, "threshold", StrokeReader::Range::Any);
  ReadCenterline(reader, object, stroke);
  return !reader.Failed();
}

// 1-based line and column of a byte offset.
SourceLocation LocationOf(const std::string& text, size_t byte, const std::string& file) {
  SourceLocation where{file, 1, 1, ""};
  for (size_t i = 0; i < text.size() && i + 1 < byte; ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else {
      ++where.column;
    }
  }
  return where;
}

}  // namespace

std::vector<Stroke> ParseStrokes(const std::string& text, const std::string& file,
                                 Diagnostics& diags) {
  std::vector<Stroke> strokes;
  if (const size_t depth = JsonNestingDepth(text); depth > kMaxJsonDepth) {
    diags.Error({file, 0, 0, ""}, "stroke file nests arrays and objects more than " +
                                      std::to_string(kMaxJsonDepth) + " deep; not read");
    return strokes;
  }
  Json document;
  try {
    document = Json::parse(text);
  } catch (const Json::parse_error& error) {
    // nlohmann quotes the last token read, which may be the whole (huge) input.
    std::string what = error.what();
    const size_t quote = what.find("last read: '");
    if (quote != std::string::npos) {
      std::string token = what.substr(quote + 12);
      if (!token.empty() && token.back() == '\'') token.pop_back();
      what = what.substr(0, quote + 12) + Bounded(token) + "'";
    }
    diags.Error(LocationOf(text, error.byte, file), "stroke file is not valid JSON: " + what);
    return strokes;
  }
  const Json* list = &document;
  if (document.is_object()) {
    auto it = document.find("strokes");
    list = it == document.end() ? nullptr : &*it;
  }
  if (!list || !list->is_array()) {
    diags.Error({file, 0, 0, ""},
                "expected an array of strokes or an object with a \"strokes\" array, got " +
                    Describe(list ? *list : document));
    return strokes;
  }
  for (size_t i = 0; i < list->size(); ++i) {
    Stroke stroke;
    if (ReadStroke((*list)[i], i, file, diags, stroke)) strokes.push_back(std::move(stroke));
  }
  return strokes;
}

std::vector<Stroke> ReadStrokeFile(const std::string& path, Diagnostics& diags) {
  std::string text, error;
  if (!ReadRegularFile(path, kMaxStrokeFileBytes, &text, &error)) {
    diags.Error({path, 0, 0, ""}, "cannot open the stroke file: " + error);
    return {};
  }
  return ParseStrokes(text, path, diags);
}

std::string FormatStrokeFile(const std::vector<Stroke>& strokes) {
  static const char* kBrush[] = {"boundary", "intensity", "smooth"};
  Json list = Json::array();
  for (const Stroke& s : strokes) {
    Json o = {{"mesh", s.mesh},
              {"brush", kBrush[int(s.brush)]},
              {"mode", s.mode == PaintMode::Light ? "light" : "dark"},
              {"target", s.target == OffsetTarget::Diffuse ? "diffuse" : "specular"},
              {"radius", s.radius},
              {"bandWidth", s.bandWidth},
              {"magnitude", s.magnitude}};
    o["frame"] = s.frame ? Json(*s.frame) : Json("default");
    if (!s.light.empty()) o["light"] = s.light;
    if (s.threshold) o["threshold"] = *s.threshold;
    Json points = Json::array();
    if (s.inScreenSpace) {
      for (const glm::dvec2& p : s.screen.points) points.push_back({p.x, p.y});
      o["centerline"] = {{"screen",
                          {{"camera", s.screen.camera},
                           {"resolution", {s.screen.width, s.screen.height}},
                           {"points", points}}}};
    } else {
      for (const glm::dvec3& p : s.objectPoints) points.push_back({p.x, p.y, p.z});
      o["centerline"] = {{"object", points}};
    }
    list.push_back(std::move(o));
  }
  return Json{{"strokes", list}}.dump(1) + "\n";
}

BrushSettings SettingsFor(const Stroke& stroke) {
  BrushSettings settings;
  settings.brush = stroke.brush;
  settings.mode = stroke.mode;
  settings.radius = stroke.radius;
  settings.bandWidth = stroke.bandWidth;
  settings.magnitude = stroke.magnitude;
  return settings;
}

}  // namespace hds
