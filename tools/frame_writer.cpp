#include "tools/frame_writer.h"

#include <algorithm>
#include <exception>

#include "base/interrupt.h"

namespace hds {

FrameWriter::FrameWriter(ImageWriteOptions options, size_t depth)
    : options_(std::move(options)), depth_(depth) {
  if (depth_ > 0) thread_ = std::thread([this] { Run(); });
}

FrameWriter::~FrameWriter() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  wake_.notify_all();
  thread_.join();
}

bool FrameWriter::Submit(Job job) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (failed_) return false;
  const size_t index = timings_.size();
  timings_.emplace_back();
  writes_.push_back({});
  if (depth_ == 0) {
    lock.unlock();
    return Write(index, job);
  }
  WaitUntil(lock, [&] { return failed_ || queue_.size() < depth_; });
  if (failed_) return false;
  queue_.push_back({index, std::move(job)});
  wake_.notify_all();
  return true;
}

bool FrameWriter::failed() {
  std::lock_guard<std::mutex> lock(mutex_);
  return failed_;
}

bool FrameWriter::Finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (depth_ > 0) WaitUntil(lock, [&] { return failed_ || (queue_.empty() && !busy_); });
  for (size_t i = 0; i < timings_.size(); ++i) timings_[i].overlappedMs = Overlap(writes_[i]);
  return !failed_;
}

void FrameWriter::WaitUntil(std::unique_lock<std::mutex>& lock, const std::function<bool()>& done) {
  const Clock::time_point begin = Clock::now();
  // Polled, not only woken: a signal must end the wait within a fraction of a second.
  // The signal is checked first: the writer drops queued frames once it sees one, and that
  // must not read as every frame written.
  for (;;) {
    if (InterruptRequested()) {
      waits_.push_back({begin, Clock::now()});
      throw Interrupted{InterruptSignal()};  // the destructor drops what is still queued
    }
    if (done()) break;
    wake_.wait_for(lock, std::chrono::milliseconds(50));
  }
  waits_.push_back({begin, Clock::now()});
}

double FrameWriter::Overlap(const Interval& write) const {
  using Ms = std::chrono::duration<double, std::milli>;
  if (depth_ == 0) return 0;  // written by the rendering thread itself
  double waited = 0;
  for (const Interval& wait : waits_) {
    const Clock::time_point begin = std::max(write.begin, wait.begin);
    const Clock::time_point end = std::min(write.end, wait.end);
    if (end > begin) waited += Ms(end - begin).count();
  }
  return std::max(0.0, Ms(write.end - write.begin).count() - waited);
}

void FrameWriter::Run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    // After a signal nothing new is started; the rendering thread reports it.
    if (InterruptRequested()) {
      queue_.clear();
      wake_.notify_all();
      continue;
    }
    Queued next = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    const bool ok = Write(next.index, next.job);
    next.job.layers = {};  // the frame's memory goes before the next one is taken
    lock.lock();
    busy_ = false;
    if (!ok) queue_.clear();
    wake_.notify_all();
  }
}

bool FrameWriter::Write(size_t index, Job& job) {
  const Clock::time_point begin = Clock::now();
  std::string error;
  bool ok = false;
  try {
    ok = WriteImage(job.path, job.layers, &error, options_);
  } catch (const std::exception& e) {  // allocation failure: the frame is not written
    error = "cannot write '" + job.path + "': " + e.what();
  }
  const Clock::time_point end = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(end - begin).count();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    writes_[index] = {begin, end};
    timings_[index].writeMs = ms;
    if (!ok && !failed_) {
      failed_ = true;
      error_ = "frame " + job.frame + ": " + error;
    }
  }
  if (ok && job.written) job.written(ms);
  return ok;
}

}  // namespace hds
