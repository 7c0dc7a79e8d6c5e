#pragma once
// The process heap kept between frames (docs/performance.md, Rendering, item 7).

namespace hds {

// Each frame llvmpipe bins its draws, and the image writer converts, in memory freed at the
// frame's end. With glibc's defaults the heap gives it back to the kernel and the next frame
// faults it in again as zeroed pages: 10–15 ms of a 26–38 ms Lambert frame, 210 ms of a 300 ms
// EXR write at 1080p. Kept (an mmap threshold of 32 MB, a trim threshold of 512 MB), each frame
// reuses the last one's memory. Process-wide: `hdstylized` calls it at start, the Python module
// when it is imported.
void KeepHeapBetweenFrames();

}  // namespace hds
