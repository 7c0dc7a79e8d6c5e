#include "delegate/change_tracker.h"

namespace hds {

void ChangeTracker::Track(const std::string& path, DirtyBits timeVaryingBits) {
  entries_[path] = Entry{Dirty::AllDirty, timeVaryingBits};
}

void ChangeTracker::MarkDirty(const std::string& path, DirtyBits bits) {
  auto it = entries_.find(path);
  if (it != entries_.end()) it->second.dirty |= bits;
}

void ChangeTracker::MarkTimeVarying() {
  for (auto& [path, entry] : entries_) entry.dirty |= entry.timeVarying;
}

DirtyBits ChangeTracker::GetDirty(const std::string& path) const {
  auto it = entries_.find(path);
  return it == entries_.end() ? Dirty::Clean : it->second.dirty;
}

void ChangeTracker::Clean(const std::string& path, DirtyBits bits) {
  auto it = entries_.find(path);
  if (it != entries_.end()) it->second.dirty &= ~bits;
}

DirtyBits ChangeTracker::TimeVaryingBits(const std::string& path) const {
  auto it = entries_.find(path);
  return it == entries_.end() ? Dirty::Clean : it->second.timeVarying;
}

}  // namespace hds
