#pragma once
// Render settings as plain data (UsdRender RenderSettings with the stylized additions of
// STAGE-SCHEMA.md).

#include <glm/glm.hpp>
#include <string>

namespace hds {

struct EdgeFieldSettings {
  int samples = 24;               // stylized:edge:samples (M)
  float depthThreshold = 0.05f;   // stylized:edge:depthThreshold (relative depth)
  float normalThreshold = 30.0f;  // stylized:edge:normalThreshold (degrees)
  bool materialId = true;         // stylized:edge:materialId
};

struct RenderSettingsData {
  std::string path;
  glm::ivec2 resolution = glm::ivec2(1920, 1080);
  std::string cameraPath;
  float pixelAspectRatio = 1.0f;
  int subdivisionLevel = 2;  // stylized:subdivisionLevel
  int supersample = 1;       // stylized:supersample
  std::string quality;       // stylized:quality: "" (none), preview, lookdev, final
  EdgeFieldSettings edge;
};

}  // namespace hds
