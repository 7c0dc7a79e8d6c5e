#include "base/frame_heap.h"

#include <malloc.h>

namespace hds {

void KeepHeapBetweenFrames() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

}  // namespace hds
