#include "delegate/light_prim.h"

namespace hds {

void LightPrim::Sync(SceneDelegate& delegate, DirtyBits* dirtyBits) {
  if (*dirtyBits & LightDirty::Params)
    data_ = delegate.GetLight(path_);
  else if (*dirtyBits & LightDirty::Transform)
    data_.worldTransform = delegate.GetTransform(path_);
  *dirtyBits = Dirty::Clean;
}

}  // namespace hds
