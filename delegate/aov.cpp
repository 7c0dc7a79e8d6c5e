#include "delegate/aov.h"

#include "delegate/render_request.h"

namespace hds {

const std::vector<AovDescriptor>& AovDescriptors() {
  static const std::vector<AovDescriptor> kAovs = {
      // Linear RGB, premultiplied by alpha (coverage).
      {"color", {"R", "G", "B", "A"}, AovStorage::Float},
      // Camera-space distance along the view axis; 0 = background.
      {"depth", {"Z"}, AovStorage::Float},
      // World-space unit normal.
      {"normal", {"N.X", "N.Y", "N.Z"}, AovStorage::Float},
      // 1 + the index of the drawn prim (or instance) in RenderResult::primPaths; 0 = none.
      {"id", {"id"}, AovStorage::Uint},
      // World-space surface position (picking).
      {"position", {"P.X", "P.Y", "P.Z"}, AovStorage::Float},
      // Ink lines (docs/lines.md): coverage in [0, 1] before the line's opacity, and the line
      // type (1 outline, 2 crease, 3 material, 4 object, 5 intersection; 0 = none).
      {"lines", {"lines.coverage", "lines.type"}, AovStorage::Float},
  };
  return kAovs;
}

const AovDescriptor* FindAov(const std::string& name) {
  for (const AovDescriptor& aov : AovDescriptors())
    if (aov.name == name) return &aov;
  return nullptr;
}

std::string AovNames() {
  std::string names;
  for (const AovDescriptor& aov : AovDescriptors()) names += (names.empty() ? "" : ", ") + aov.name;
  return names;
}

const std::vector<float>* RenderResult::Values(const std::string& name) const {
  if (name == "color") return &color;
  if (name == "depth") return &depth;
  if (name == "normal") return &normal;
  if (name == "id") return &id;
  if (name == "position") return &position;
  if (name == "lines") return &lines;
  return nullptr;
}

}  // namespace hds
