#pragma once
// The AOVs a frame can produce, by name (Hydra's HdAovTokens): what each holds, its channels
// in a file and how they are stored. One table for the render delegate, `render --aov` and the
// EXR writer (tools/render_command.cpp ToImageLayers).

#include <string>
#include <vector>

namespace hds {

enum class AovStorage { Float, Uint };

struct AovDescriptor {
  std::string name;                   // "color", "depth", "normal", "id", "position"
  std::vector<std::string> channels;  // file channel names, one per component
  AovStorage storage = AovStorage::Float;
};

// In the order `--aov` lists them; "color" first.
const std::vector<AovDescriptor>& AovDescriptors();
// Null for a name that is no AOV.
const AovDescriptor* FindAov(const std::string& name);
// "color, depth, normal, id, position": for messages.
std::string AovNames();

}  // namespace hds
