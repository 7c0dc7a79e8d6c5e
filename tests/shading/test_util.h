#pragma once
// Helpers shared by the shading tests.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <glm/glm.hpp>
#include <string>

#include "shading/glsl_cpp.h"

namespace hds::test {

inline bool Finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
inline bool Finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A ramp from (position, gray level) pairs.
inline sl::Ramp MakeRamp(std::initializer_list<std::pair<float, glm::vec3>> tones,
                         int interpolation) {
  sl::Ramp r;
  int i = 0;
  for (int k = 0; k < HDS_MAX_TONES; ++k) {
    r.positions[k] = 0.0f;
    r.colors[k] = glm::vec3(0.0f);
  }
  for (const auto& t : tones) {
    r.positions[i] = t.first;
    r.colors[i] = t.second;
    ++i;
  }
  r.count = i;
  r.interpolation = interpolation;
  return r;
}

inline sl::ShadingLight PointLight(glm::vec3 position) {
  sl::ShadingLight l;
  l.type = sl::HDS_LIGHT_SPHERE;
  l.position = position;
  l.du = glm::vec3(1, 0, 0);
  l.dv = glm::vec3(0, 1, 0);
  l.dw = glm::vec3(0, 0, 1);
  l.radiance = glm::vec3(1.0f);
  l.hasCone = false;
  l.coneAngle = 0.0f;
  l.coneSoftness = 0.0f;
  l.straightAmount = 0.0f;
  l.straightR1 = 0.3f;
  l.straightR2 = 0.7f;
  l.straightAutoOrient = false;
  return l;
}

inline sl::ShadingLight DistantLight(glm::vec3 towardLight) {
  sl::ShadingLight l = PointLight(glm::vec3(0.0f));
  l.type = sl::HDS_LIGHT_DISTANT;
  l.dw = glm::normalize(towardLight);
  l.du = sl::safeNormalize(glm::cross(glm::vec3(0, 1, 0), l.dw), glm::vec3(1, 0, 0));
  l.dv = glm::cross(l.dw, l.du);
  return l;
}

inline sl::LitSphereParams DefaultLitSphere() {
  sl::LitSphereParams p;
  p.specularModel = sl::HDS_SPECULAR_BLINN;
  p.orientation = sl::HDS_ORIENT_LIGHT;
  p.lightViewRoll = 0.0f;
  p.highlightTranslate = glm::vec2(0.0f);
  p.highlightRotate = 0.0f;
  p.highlightScale = glm::vec2(1.0f);
  p.rimStrength = 0.0f;
  p.rimSize = 0.0f;
  p.strokeStrength = 0.0f;
  p.edgeWidth = 0.0f;
  p.edgeHeight = 0.0f;
  return p;
}

// A fresh empty folder under the test temp dir.
inline std::string TempDir(const std::string& name) {
  const char* base = std::getenv("TEST_TMPDIR");
  std::string dir =
      std::string(base ? base : "/tmp") + "/hds_shading_" + name + "_" + std::to_string(::getpid());
  std::string cmd = "mkdir -p '" + dir + "'";
  if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << "cannot create " << dir;
  return dir;
}

}  // namespace hds::test
