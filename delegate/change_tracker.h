#pragma once
// Keeps dirty bits per prim path (Hydra's HdChangeTracker). Setting a new time marks only the
// bits of prims whose data varies over time; everything else stays clean.

#include <map>
#include <string>

#include "delegate/dirty_bits.h"

namespace hds {

class ChangeTracker {
 public:
  void Track(const std::string& path, DirtyBits timeVaryingBits);
  void MarkDirty(const std::string& path, DirtyBits bits);
  // Marks, on every tracked prim, the bits that vary with time.
  void MarkTimeVarying();
  DirtyBits GetDirty(const std::string& path) const;
  void Clean(const std::string& path, DirtyBits bits);
  DirtyBits TimeVaryingBits(const std::string& path) const;

 private:
  struct Entry {
    DirtyBits dirty = Dirty::AllDirty;  // a new prim needs a full first Sync
    DirtyBits timeVarying = Dirty::Clean;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace hds
