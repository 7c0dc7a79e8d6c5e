#pragma once
// Frames written on a thread of their own (issue 23): encoding and the disk overlap the next
// frame's rendering instead of holding it up. The queue is bounded, so a render faster than the
// disk waits in Submit and memory stays at a few frames. Each write is WriteImage's (atomic:
// the frame appears whole or not at all). The first failed write stops the writer: frames queued
// after it are dropped, never written nor reported as written. An interrupt (base/interrupt.h)
// lets the write in progress finish (or remove its temporary) and drops the rest.

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tools/image_writer.h"

namespace hds {

class FrameWriter {
 public:
  // How one frame's write went, in milliseconds: the write itself, and how much of it ran while
  // the rendering thread went on (not waiting in Submit or Finish).
  struct Timing {
    double writeMs = 0;
    double overlappedMs = 0;
  };
  struct Job {
    std::string frame;  // the frame number as in file names and messages
    std::string path;
    ImageLayers layers;
    // Called once the frame is in place, with the write's milliseconds (on the writer thread:
    // a progress line, say).
    std::function<void(double writeMs)> written;
  };

  // `depth` frames may wait while one is written; 0 writes each frame in Submit, on the
  // caller's thread (nothing overlaps).
  FrameWriter(ImageWriteOptions options, size_t depth);
  ~FrameWriter();  // drops the frames still waiting, lets the one in progress finish
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues (or, at depth 0, writes) a frame. False once a write has failed: error() names it
  // and nothing more is written. Throws Interrupted on a signal while waiting for room.
  bool Submit(Job job);
  // Waits until every queued frame is written; false if one failed. Throws Interrupted on a
  // signal while waiting.
  bool Finish();
  // Whether a write has failed (Submit would refuse the next frame).
  bool failed();
  // "frame 12: cannot write 'out.0012.png': No space left on device"
  const std::string& error() const { return error_; }
  // Per submitted frame, in order; complete after Finish (0 for frames not written).
  const std::vector<Timing>& timings() const { return timings_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Interval {
    Clock::time_point begin, end;
  };
  struct Queued {
    size_t index;
    Job job;
  };
  void Run();
  bool Write(size_t index, Job& job);  // on the writer thread, or in Submit at depth 0
  // Waits on `wake_` until `done` holds, polling for a signal; records the wait.
  void WaitUntil(std::unique_lock<std::mutex>& lock, const std::function<bool()>& done);
  double Overlap(const Interval& write) const;

  const ImageWriteOptions options_;
  const size_t depth_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Queued> queue_;
  bool busy_ = false;      // a write in progress
  bool stopping_ = false;  // the destructor: write nothing more
  bool failed_ = false;
  std::string error_;
  std::vector<Timing> timings_;
  std::vector<Interval> writes_;  // per submitted frame
  std::vector<Interval> waits_;   // the caller blocked in Submit or Finish
  std::thread thread_;
};

}  // namespace hds
