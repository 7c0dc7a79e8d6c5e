#include "shading/surface_look.h"

#include <algorithm>

namespace hds {
namespace {

const Value* Input(const ShaderNode& node, const std::string& name) {
  auto it = node.inputs.find(name);
  return it == node.inputs.end() || !it->second.HasValue() ? nullptr : &it->second;
}

float FloatInput(const ShaderNode& node, const std::string& name, float fallback) {
  const Value* v = Input(node, name);
  return v && v->IsNumeric() ? float(v->AsDouble(fallback)) : fallback;
}

glm::vec3 ColorInput(const ShaderNode& node, const std::string& name, glm::vec3 fallback) {
  const Value* v = Input(node, name);
  return v && v->IsNumeric() ? glm::vec3(v->AsVec3(glm::dvec3(fallback))) : fallback;
}

std::string TextInput(const ShaderNode& node, const std::string& name) {
  const Value* v = Input(node, name);
  return v && v->IsText() ? v->AsString("") : "";
}

std::string AssetInput(const ShaderNode& node, const std::string& name) {
  auto it = node.resolvedAssets.find(name);
  return it != node.resolvedAssets.end() ? it->second : TextInput(node, name);
}

// Input names of one surface model: base colour (and the weight multiplying it), roughness,
// metalness.
struct SurfaceModel {
  const char* baseColor;
  glm::vec3 baseColorFallback;
  const char* baseWeight;  // nullptr: none
  const char* roughness;
  float roughnessFallback;
  const char* metallic;
  const char* opacity;           // a float input, or a color3 one whose average is read
  const char* opacityThreshold;  // nullptr: none (always blended)
  // Nothing authored (or white) for the colour shows the prim's displayColor: Hydra's fallback
  // for a preview surface, and glTF's COLOR_0 under a baseColorFactor of 1.
  bool displayColorWhenUnauthored;
};

// By info:id. MaterialX ids are the node definitions usdMtlx authors (ND_<node>_surfaceshader);
// the bare node names are accepted too. Fallbacks are the models' own.
const SurfaceModel* ModelFor(const std::string& id) {
  static const SurfaceModel kPreview{
      "diffuseColor", glm::vec3(0.18f),   nullptr, "roughness", 0.5f, "metallic",
      "opacity",      "opacityThreshold", true};
  static const SurfaceModel kMtlxPreview{
      "diffuseColor", glm::vec3(0.18f),   nullptr, "roughness", 0.5f, "metallic",
      "opacity",      "opacityThreshold", false};
  static const SurfaceModel kStandard{
      "base_color", glm::vec3(0.8f), "base", "specular_roughness", 0.2f, "metalness",
      "opacity",    nullptr,         false};
  static const SurfaceModel kOpenPbr{
      "base_color", glm::vec3(0.8f),  "base_weight",      "specular_roughness",
      0.3f,         "base_metalness", "geometry_opacity", nullptr,
      false};
  if (id == "UsdPreviewSurface") return &kPreview;
  if (id == "ND_UsdPreviewSurface_surfaceshader") return &kMtlxPreview;
  if (id == "ND_standard_surface_surfaceshader" || id == "standard_surface") return &kStandard;
  if (id == "ND_open_pbr_surface_surfaceshader" || id == "open_pbr_surface") return &kOpenPbr;
  return nullptr;
}

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool IsImageNode(const std::string& id) {
  return id == "UsdUVTexture" || StartsWith(id, "ND_image_") || StartsWith(id, "ND_tiledimage_");
}

bool IsPrimvarReader(const std::string& id) {
  return StartsWith(id, "UsdPrimvarReader_") || StartsWith(id, "ND_geompropvalue_");
}

glm::vec2 Vec2Input(const ShaderNode& node, const char* name, glm::vec2 fallback) {
  const Value* v = Input(node, name);
  return v && v->IsNumeric() ? glm::vec2(v->AsVec2(glm::dvec2(fallback))) : fallback;
}

// MaterialX's NG_tiledimage: the image is read at
// ((texcoord × uvtiling − uvoffset) / realworldimagesize) × realworldtilesize, repeating.
void TiledImagePlacement(const ShaderNode& image, glm::vec2* stScale, glm::vec2* stOffset) {
  const glm::vec2 tiling = Vec2Input(image, "uvtiling", glm::vec2(1.0f));
  const glm::vec2 offset = Vec2Input(image, "uvoffset", glm::vec2(0.0f));
  const glm::vec2 imageSize = Vec2Input(image, "realworldimagesize", glm::vec2(1.0f));
  const glm::vec2 tileSize = Vec2Input(image, "realworldtilesize", glm::vec2(1.0f));
  const glm::vec2 size = glm::vec2(imageSize.x != 0.0f ? tileSize.x / imageSize.x : 1.0f,
                                   imageSize.y != 0.0f ? tileSize.y / imageSize.y : 1.0f);
  *stScale = tiling * size;
  *stOffset = -offset * size;
}

// The node a connection "/path/Node.outputs:name" comes from (null when not in the network), and
// the output's name in `*output` (when not null).
const ShaderNode* SourceNode(const std::string& connection, const MaterialNetwork* network,
                             std::string* output = nullptr) {
  const size_t dot = connection.find(".outputs:");
  if (output) *output = dot == std::string::npos ? "" : connection.substr(dot + 9);
  if (!network) return nullptr;
  auto it = network->nodes.find(connection.substr(0, dot));
  return it == network->nodes.end() ? nullptr : &it->second;
}

// The channel weights of an image output: UsdUVTexture's r, g, b, a (rgb: their average);
// MaterialX images by type: a float image's only channel, a colour's average, a color4's alpha.
glm::vec4 ChannelOf(const ShaderNode& image, const std::string& output) {
  const glm::vec4 average(1.0f / 3.0f, 1.0f / 3.0f, 1.0f / 3.0f, 0.0f);
  if (image.id == "UsdUVTexture") {
    if (output == "r") return glm::vec4(1, 0, 0, 0);
    if (output == "g") return glm::vec4(0, 1, 0, 0);
    if (output == "b") return glm::vec4(0, 0, 1, 0);
    return output == "rgb" ? average : glm::vec4(0, 0, 0, 1);
  }
  const std::string type = image.id.substr(image.id.rfind('_') + 1);
  if (type == "float") return glm::vec4(1, 0, 0, 0);
  return type == "color4" || type == "vector4" ? glm::vec4(0, 0, 0, 1) : average;
}

// The opacity of a surface of `model` (shading/opacity.h). `baseFromDisplayColor`: with no
// opacity authored, the prim's displayOpacity is the opacity, as its displayColor is the colour.
SurfaceOpacity ReadOpacity(const ShaderNode& node, const SurfaceModel& model,
                           const MaterialNetwork* network, bool baseFromDisplayColor,
                           Diagnostics& diag) {
  SurfaceOpacity o;
  o.constant = ReadUnitInput(node, model.opacity, 1.0f, diag);
  if (model.opacityThreshold) o.threshold = ReadUnitInput(node, model.opacityThreshold, 0.0f, diag);
  const SourceLocation where{"", 0, 0, node.path};
  auto conn = node.connections.find(model.opacity);
  if (conn == node.connections.end()) {
    o.fromDisplayOpacity = baseFromDisplayColor && (!Input(node, model.opacity) ||
                                                    node.fallbackInputs.count(model.opacity));
    return o;
  }
  std::string output;
  const ShaderNode* from = SourceNode(conn->second, network, &output);
  if (from && IsImageNode(from->id)) {
    o.texture = AssetInput(*from, "file");
    o.channel = ChannelOf(*from, output);
    // UsdUVTexture's scale of the channel read (glTF's baseColorFactor alpha) multiplies it.
    o.constant = 1.0f;
    if (const Value* scale = Input(*from, "scale"); scale && scale->IsNumeric())
      o.constant =
          std::clamp(glm::dot(glm::vec4(scale->AsVec4(glm::dvec4(1.0))), o.channel), 0.0f, 1.0f);
    if (o.texture.empty())
      diag.Warning(where, "opacity image " + from->path + " has no file; rendering opaque");
    if (StartsWith(from->id, "ND_tiledimage_")) TiledImagePlacement(*from, &o.stScale, &o.stOffset);
  } else if (from && IsPrimvarReader(from->id)) {
    const std::string name =
        from->id.rfind("ND_", 0) == 0 ? TextInput(*from, "geomprop") : TextInput(*from, "varname");
    o.constant = 1.0f;
    if (name == "displayOpacity")
      o.fromDisplayOpacity = true;
    else
      diag.Warning(where, "opacity reads primvar '" + name + "' (" + from->path +
                              "); only displayOpacity is read as an opacity; rendering opaque");
  } else {
    o.constant = 1.0f;
    diag.Warning(where, "opacity is connected to " + conn->second + " (" +
                            (from ? "a " + from->id + " node" : "not in the network") +
                            "), which the toon look does not read; rendering opaque");
  }
  return o;
}

}  // namespace

ToonMaterial ToonLookOf(const SurfaceLookInputs& s) {
  ToonMaterial m;
  m.fromPreviewSurface = true;
  m.diffuseRamp.positions = {-1.0f, kLookMidThreshold, kLookLitThreshold};
  m.diffuseRamp.colors = {glm::vec3(kLookShadowTone), glm::vec3(kLookMidTone),
                          glm::vec3(kLookLitTone)};
  m.diffuseRamp.interpolation = RampInterpolation::Constant;
  // The base colour multiplies the ramp; a texture or displayColor multiplies it per pixel.
  m.diffuseColor = s.baseColor;
  m.diffuseTexture = s.baseTexture;
  m.diffuseStScale = s.baseStScale;
  m.diffuseStOffset = s.baseStOffset;
  m.useDisplayColor = s.baseFromDisplayColor;
  m.opacity = s.opacity;
  // The specular band: narrower and brighter the smoother the surface, none when fully rough;
  // a metal's highlight takes its base colour. At roughness 0.25 this is the peer scene's band
  // (N·H above 0.975 at 0.9).
  const float roughness = std::clamp(s.roughness, 0.0f, 1.0f);
  const float strength = std::min(1.0f, 1.2f * (1.0f - roughness));
  if (strength > 0.0f) {
    const glm::vec3 tint =
        glm::mix(glm::vec3(1.0f), s.baseColor, std::clamp(s.metallic, 0.0f, 1.0f));
    m.specularModel = SpecularModel::Blinn;
    m.specularRamp.positions = {-1.0f, 1.0f - 0.1f * roughness};
    m.specularRamp.colors = {glm::vec3(0.0f), tint * strength};
    m.specularRamp.interpolation = RampInterpolation::Constant;
  } else {
    m.specularModel = SpecularModel::None;
  }
  return m;
}

std::optional<SurfaceLookInputs> ReadSurfaceLookInputs(const ShaderNode& node,
                                                       const MaterialNetwork* network,
                                                       Diagnostics& diag) {
  const SurfaceModel* model = ModelFor(node.id);
  if (!model) return std::nullopt;
  SurfaceLookInputs s;
  s.baseColor = ColorInput(node, model->baseColor, model->baseColorFallback);
  if (model->baseWeight) s.baseColor *= FloatInput(node, model->baseWeight, 1.0f);
  s.roughness = FloatInput(node, model->roughness, model->roughnessFallback);
  s.metallic = FloatInput(node, model->metallic, 0.0f);
  const SourceLocation where{"", 0, 0, node.path};

  auto conn = node.connections.find(model->baseColor);
  if (conn == node.connections.end()) {
    s.baseFromDisplayColor =
        model->displayColorWhenUnauthored &&
        (!Input(node, model->baseColor) || node.fallbackInputs.count(model->baseColor) ||
         s.baseColor == glm::vec3(1.0f));
    if (s.baseFromDisplayColor) s.baseColor = glm::vec3(1.0f);
    s.opacity = ReadOpacity(node, *model, network, s.baseFromDisplayColor, diag);
    return s;
  }
  const std::string source = conn->second.substr(0, conn->second.find(".outputs:"));
  const ShaderNode* from = SourceNode(conn->second, network);
  if (from && IsImageNode(from->id)) {
    s.baseTexture = AssetInput(*from, "file");
    // The texture replaces the constant; UsdUVTexture's scale (glTF's baseColorFactor) and a
    // weight still multiply it.
    const float weight = model->baseWeight ? FloatInput(node, model->baseWeight, 1.0f) : 1.0f;
    s.baseColor = glm::vec3(weight);
    if (const Value* scale = Input(*from, "scale"); scale && scale->IsNumeric())
      s.baseColor *= glm::vec3(scale->AsVec3(glm::dvec3(1.0)));
    if (s.baseTexture.empty())
      diag.Warning(where, "base colour image " + source + " has no file; rendering untextured");
    if (StartsWith(from->id, "ND_tiledimage_"))
      TiledImagePlacement(*from, &s.baseStScale, &s.baseStOffset);
  } else if (from && IsPrimvarReader(from->id)) {
    const std::string name =
        from->id.rfind("ND_", 0) == 0 ? TextInput(*from, "geomprop") : TextInput(*from, "varname");
    if (name == "displayColor") {
      s.baseFromDisplayColor = true;
      s.baseColor = glm::vec3(1.0f);
    } else {
      diag.Warning(where, "base colour reads primvar '" + name + "' (" + source +
                              "); only displayColor is read as a base colour, using the "
                              "surface's constant");
    }
  } else {
    diag.Warning(where, "base colour is connected to " + conn->second + " (" +
                            (from ? "a " + from->id + " node" : "not in the network") +
                            "), which the toon look does not read; using the surface's constant");
  }
  s.opacity = ReadOpacity(node, *model, network, s.baseFromDisplayColor, diag);
  return s;
}

}  // namespace hds
