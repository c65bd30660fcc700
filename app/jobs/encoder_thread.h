// An encoder on its own thread, fed frames through a short queue, so that encoding runs beside
// the renderer (whose GL context lives on the caller's thread).
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <thread>

namespace dk {

/// Frames handed from one producer to one consumer thread, at most `capacity` waiting (bounds
/// the memory at any frame size). The producer ends it by close() (all sent) or abort().
class FrameQueue {
 public:
  explicit FrameQueue(size_t capacity) : capacity_(capacity) {}
  /// Waits for room; false once aborted (the frame is dropped).
  bool push(cv::Mat frame);
  /// The next frame; nullopt once closed and drained, or aborted.
  std::optional<cv::Mat> pop();
  /// No more frames will come.
  void close();
  /// Drops what waits and wakes both sides.
  void abort();

 private:
  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<cv::Mat> frames_;
  bool closed_ = false, stopped_ = false;
};

/// Runs `add` on every frame pushed, in order, then `finish`, on a thread of its own. The first
/// exception either throws stops it and is rethrown by join(); its busy time is measured.
class EncoderThread {
 public:
  /// Starts the thread, named `name` (at most 15 characters; threads it starts inherit the
  /// name, so a profile attributes an encoder's own workers to it). Frames pushed are shared,
  /// not copied: the producer must not write to them afterwards.
  EncoderThread(std::string name, std::function<void(const cv::Mat&)> add,
                std::function<void()> finish, size_t capacity = 6);
  EncoderThread(const EncoderThread&) = delete;
  EncoderThread& operator=(const EncoderThread&) = delete;
  /// stop()s: the thread never outlives what `add` and `finish` refer to.
  ~EncoderThread();

  /// Queues a frame; false once the encoder has failed (join() then says why).
  bool push(const cv::Mat& frame);
  /// Waits until every frame pushed is encoded and `finish` has run; returns the busy time
  /// (ms, wall) of `add` and `finish`. Rethrows their exception.
  double join();
  /// Stops without running `finish` (after a failure elsewhere); frames waiting are dropped.
  void stop();

 private:
  void run();

  std::string name_;
  std::function<void(const cv::Mat&)> add_;
  std::function<void()> finish_;
  FrameQueue queue_;
  std::atomic<bool> aborted_{false};
  double busy_ms_ = 0;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once the members it uses exist
};

}  // namespace dk
