#pragma once
// The light sprim (HdLight): a light of the stage as the render index holds it, re-read only
// as far as its dirty bits say.

#include <string>

#include "delegate/dirty_bits.h"
#include "delegate/scene_delegate.h"
#include "scene/light_data.h"

namespace hds {

class LightPrim {
 public:
  explicit LightPrim(std::string path) : path_(std::move(path)) {}

  // Params: the whole light; Transform alone: its world transform. Clears the bits.
  void Sync(SceneDelegate& delegate, DirtyBits* dirtyBits);

  const std::string& path() const { return path_; }
  const LightData& data() const { return data_; }

 private:
  std::string path_;
  LightData data_;
};

}  // namespace hds
