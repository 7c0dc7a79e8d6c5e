// glTF materials -> UsdShade networks: a UsdPreviewSurface per material, with a UsdUVTexture
// + UsdPrimvarReader_float2 when it has a base color texture.
//
// Images: an external URI is authored as written (relative paths resolve against the glTF
// file, like any layer's asset paths). An embedded image (data URI or bufferView) is written
// once to <temp>/hdstylized-gltf-images/<content hash>.<ext> and authored as that absolute
// path, so the texture loader reads ordinary files and nothing is written beside the asset.

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "base/regular_file.h"
#include "schemas/asset_folders.h"
#include "schemas/gltf_internal.h"

namespace hds::gltf {

std::string PercentDecode(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

namespace {

std::string ImageExtension(const tinygltf::Image& image) {
  const std::vector<unsigned char>& b = image.image;
  if (image.mimeType == "image/png" || (b.size() > 4 && b[0] == 0x89 && b[1] == 'P')) return "png";
  if (image.mimeType == "image/jpeg" || (b.size() > 2 && b[0] == 0xFF && b[1] == 0xD8))
    return "jpg";
  return "img";
}

// Writes embedded bytes to the content-addressed cache (once) and returns the file's path.
std::string CacheEmbeddedImage(const tinygltf::Image& image, std::string* error) {
  uint64_t hash = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : image.image) hash = (hash ^ c) * 1099511628211ull;
  char name[40];
  std::snprintf(name, sizeof name, "%016llx.", static_cast<unsigned long long>(hash));
  std::error_code ec;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path(ec) / "hdstylized-gltf-images";
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path file = dir / (name + ImageExtension(image));
  if (std::filesystem::exists(file, ec) &&
      std::filesystem::file_size(file, ec) == image.image.size())
    return file.string();
  // Write beside, then rename: a concurrent reader never sees a half-written file.
  const std::filesystem::path partial =
      file.string() + ".partial" + std::to_string(uintptr_t(&image));
  {
    std::ofstream out(partial, std::ios::binary);
    out.write(reinterpret_cast<const char*>(image.image.data()),
              std::streamsize(image.image.size()));
    if (!out) {
      *error = "cannot write the embedded image to " + partial.string();
      return "";
    }
  }
  std::filesystem::rename(partial, file, ec);
  if (ec) {
    *error = "cannot write the embedded image to " + file.string() + ": " + ec.message();
    return "";
  }
  return file.string();
}

// The asset path for image `index`, or "" (with a warning) when it cannot be used.
std::string ImageAssetPath(BuildContext& ctx, int index, const std::string& user) {
  const std::string where = user + ": image " + std::to_string(index);
  if (index < 0 || size_t(index) >= ctx.model.images.size()) {
    ctx.diag.Warning({ctx.file, 0, 0, ""}, where + " does not exist; texture ignored");
    return "";
  }
  const tinygltf::Image& image = ctx.model.images[size_t(index)];
  if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0) {
    const std::string relative = PercentDecode(image.uri);
    const std::string full = (std::filesystem::path(ctx.directory) / relative).string();
    // Outside the folder: refused before anything is looked up, so the message cannot tell
    // whether the file exists.
    if (!IsInsideAssetFolders(full, ctx.directory, ctx.allowedAssetPaths)) {
      ctx.diag.Warning({ctx.file, 0, 0, ""},
                       "images[" + std::to_string(index) +
                           "]: uri is outside the glTF file's folder; refused "
                           "(--allow-asset-path DIR allows a folder); the material renders "
                           "without it");
      return "";
    }
    if (const std::string why = CheckRegularFile(full); !why.empty()) {
      ctx.diag.Warning({ctx.file, 0, 0, ""},
                       "images[" + std::to_string(index) + "]: texture file '" + relative + "'" +
                           (why == "no such file" ? std::string(" not found") : ": " + why) +
                           "; the material renders without it");
      return "";
    }
    return relative;
  }
  if (image.image.empty()) {
    ctx.diag.Warning({ctx.file, 0, 0, ""},
                     "images[" + std::to_string(index) + "]: no image data; texture ignored");
    return "";
  }
  std::string error;
  std::string path = CacheEmbeddedImage(image, &error);
  if (path.empty())
    ctx.diag.Warning({ctx.file, 0, 0, ""}, "images[" + std::to_string(index) + "]: " + error);
  return path;
}

std::string WrapToken(int wrap) {
  if (wrap == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return "clamp";
  if (wrap == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return "mirror";
  return "repeat";
}

Value Color3(const std::vector<double>& c) {
  return Value::Numbers(
      "color3f", {c.size() > 0 ? c[0] : 1.0, c.size() > 1 ? c[1] : 1.0, c.size() > 2 ? c[2] : 1.0},
      false);
}

enum class AlphaMode { Opaque, Mask, Blend };

// glTF's alphaMode; anything else is a warning and OPAQUE, the default. MASK with a cutoff of 0
// keeps every fragment: opaque.
AlphaMode ReadAlphaMode(BuildContext& ctx, const tinygltf::Material& mat,
                        const std::string& where) {
  if (mat.alphaMode == "MASK") return mat.alphaCutoff > 0.0 ? AlphaMode::Mask : AlphaMode::Opaque;
  if (mat.alphaMode == "BLEND") return AlphaMode::Blend;
  if (mat.alphaMode != "OPAQUE" && !mat.alphaMode.empty())
    ctx.diag.Warning({ctx.file, 0, 0, ""}, where + ": alphaMode \"" + mat.alphaMode +
                                               "\" is not OPAQUE, MASK or BLEND; rendering opaque");
  return AlphaMode::Opaque;
}

PrimSpec* AddShader(PrimSpec* material, const std::string& name, const std::string& id) {
  PrimSpec* shader = AddChildPrim(material, "Shader", name);
  shader->AddAttribute("info:id", "token", TokenValue(id), Variability::Uniform);
  return shader;
}

}  // namespace

void BuildMaterials(BuildContext& ctx, PrimSpec* scope, const std::string& scopePath) {
  const tinygltf::Model& model = ctx.model;
  ctx.materialPaths.assign(model.materials.size(), "");
  SiblingNames names;
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& mat = model.materials[i];
    const std::string where = "materials[" + std::to_string(i) + "]";
    const std::string name =
        names.Claim(SanitizeIdentifier(mat.name, "Material_" + std::to_string(i)));
    const std::string path = scopePath + "/" + name;
    PrimSpec* material = AddChildPrim(scope, "Material", name);
    ctx.materialPaths[i] = path;
    const std::string surfacePath = path + "/PreviewSurface";
    AddConnection(material->AddAttribute("outputs:surface", "token", std::nullopt),
                  surfacePath + ".outputs:surface");

    const tinygltf::PbrMetallicRoughness& pbr = mat.pbrMetallicRoughness;
    std::vector<double> base = pbr.baseColorFactor;
    base.resize(4, 1.0);
    PrimSpec* surface = AddShader(material, "PreviewSurface", "UsdPreviewSurface");
    surface->AddAttribute("inputs:diffuseColor", "color3f", Color3(base));
    const AlphaMode alpha = ReadAlphaMode(ctx, mat, where);
    // OPAQUE ignores alpha; MASK and BLEND use baseColorFactor's alpha (and the texture's, by
    // the connection below). An alpha of 1 is left unauthored so that COLOR_0's alpha (the
    // displayOpacity under a white baseColorFactor) applies, as COLOR_0 does to the colour.
    if (alpha == AlphaMode::Opaque || base[3] != 1.0)
      surface->AddAttribute("inputs:opacity", "float",
                            Value::Number("float", alpha == AlphaMode::Opaque ? 1.0 : base[3]));
    if (alpha == AlphaMode::Mask)
      surface->AddAttribute("inputs:opacityThreshold", "float",
                            Value::Number("float", mat.alphaCutoff));
    surface->AddAttribute("inputs:metallic", "float", Value::Number("float", pbr.metallicFactor));
    surface->AddAttribute("inputs:roughness", "float", Value::Number("float", pbr.roughnessFactor));
    if (mat.emissiveFactor.size() == 3)
      surface->AddAttribute("inputs:emissiveColor", "color3f", Color3(mat.emissiveFactor));
    surface->AddAttribute("outputs:surface", "token", std::nullopt);

    const int textureIndex = pbr.baseColorTexture.index;
    if (textureIndex < 0) continue;
    if (size_t(textureIndex) >= model.textures.size()) {
      ctx.diag.Warning({ctx.file, 0, 0, ""}, where + ": texture " + std::to_string(textureIndex) +
                                                 " does not exist; texture ignored");
      continue;
    }
    const tinygltf::Texture& texture = model.textures[size_t(textureIndex)];
    const std::string asset = ImageAssetPath(ctx, texture.source, where + ".baseColorTexture");
    if (asset.empty()) continue;
    const int texCoord = pbr.baseColorTexture.texCoord;
    PrimSpec* reader = AddShader(material, "PrimvarReader_st", "UsdPrimvarReader_float2");
    reader->AddAttribute("inputs:varname", "token",
                         TokenValue(texCoord == 0 ? "st" : "st" + std::to_string(texCoord)));
    reader->AddAttribute("outputs:result", "float2", std::nullopt);

    PrimSpec* tex = AddShader(material, "BaseColorTexture", "UsdUVTexture");
    tex->AddAttribute("inputs:file", "asset", Value::Text("asset", asset));
    AddConnection(tex->AddAttribute("inputs:st", "float2", std::nullopt),
                  path + "/PrimvarReader_st.outputs:result");
    tex->AddAttribute("inputs:sourceColorSpace", "token", TokenValue("sRGB"));
    // The texture is multiplied by baseColorFactor (glTF), which UsdUVTexture's scale does.
    tex->AddAttribute("inputs:scale", "float4",
                      Value::Numbers("float4", {base[0], base[1], base[2], base[3]}, false));
    int wrapS = TINYGLTF_TEXTURE_WRAP_REPEAT, wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
    if (texture.sampler >= 0 && size_t(texture.sampler) < model.samplers.size()) {
      wrapS = model.samplers[size_t(texture.sampler)].wrapS;
      wrapT = model.samplers[size_t(texture.sampler)].wrapT;
    }
    tex->AddAttribute("inputs:wrapS", "token", TokenValue(WrapToken(wrapS)));
    tex->AddAttribute("inputs:wrapT", "token", TokenValue(WrapToken(wrapT)));
    tex->AddAttribute("outputs:rgb", "float3", std::nullopt);
    tex->AddAttribute("outputs:a", "float", std::nullopt);
    // By name: AddShader authored info:id first, so the input is not the first property.
    for (PropertySpec& input : surface->properties)
      if (input.name == "inputs:diffuseColor")
        AddConnection(&input, path + "/BaseColorTexture.outputs:rgb");
    if (alpha != AlphaMode::Opaque) {
      PropertySpec* opacity = nullptr;
      for (PropertySpec& input : surface->properties)
        if (input.name == "inputs:opacity") opacity = &input;
      if (!opacity) opacity = surface->AddAttribute("inputs:opacity", "float", std::nullopt);
      AddConnection(opacity, path + "/BaseColorTexture.outputs:a");
    }
  }
}

}  // namespace hds::gltf
