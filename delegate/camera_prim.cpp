#include "delegate/camera_prim.h"

#include "delegate/frame_camera.h"

namespace hds {

void CameraPrim::Sync(SceneDelegate& delegate, DirtyBits* dirtyBits) {
  if (*dirtyBits & CameraDirty::Params) {
    data_ = delegate.GetCamera(path_);
    if (data_.clippingPlanes.size() > size_t(kMaxClipPlanes) && !toldClipPlanes_) {
      toldClipPlanes_ = true;
      delegate.diagnostics().Warning(delegate.PrimLocation(path_),
                                     "camera has " + std::to_string(data_.clippingPlanes.size()) +
                                         " clippingPlanes; only the first " +
                                         std::to_string(kMaxClipPlanes) +
                                         " clip (GL's guaranteed gl_ClipDistance count)");
    }
  } else if (*dirtyBits & CameraDirty::Transform) {
    data_.worldTransform = delegate.GetTransform(path_);
  }
  *dirtyBits = Dirty::Clean;
}

}  // namespace hds
