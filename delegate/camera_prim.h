#pragma once
// The camera sprim (HdCamera): a camera of the stage as the render index holds it, re-read
// only as far as its dirty bits say.

#include <string>

#include "delegate/dirty_bits.h"
#include "delegate/scene_delegate.h"
#include "scene/camera_data.h"

namespace hds {

class CameraPrim {
 public:
  explicit CameraPrim(std::string path) : path_(std::move(path)) {}

  // Params: the whole camera; Transform alone: its world transform. Clears the bits.
  void Sync(SceneDelegate& delegate, DirtyBits* dirtyBits);

  const std::string& path() const { return path_; }
  const CameraData& data() const { return data_; }

 private:
  std::string path_;
  CameraData data_;
  bool toldClipPlanes_ = false;  // warned once about more clippingPlanes than GL clips
};

}  // namespace hds
