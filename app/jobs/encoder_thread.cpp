#include "app/jobs/encoder_thread.h"

#include <pthread.h>

#include <chrono>
#include <utility>

#include "core/util/stopwatch.h"

namespace dk {

bool FrameQueue::push(cv::Mat frame) {
  std::unique_lock lock(mutex_);
  space_.wait(lock, [&] { return frames_.size() < capacity_ || stopped_; });
  if (stopped_) return false;
  frames_.push_back(std::move(frame));
  ready_.notify_one();
  return true;
}

std::optional<cv::Mat> FrameQueue::pop() {
  std::unique_lock lock(mutex_);
  ready_.wait(lock, [&] { return !frames_.empty() || closed_ || stopped_; });
  if (stopped_ || frames_.empty()) return std::nullopt;
  cv::Mat frame = std::move(frames_.front());
  frames_.pop_front();
  space_.notify_one();
  return frame;
}

void FrameQueue::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  ready_.notify_all();
}

void FrameQueue::abort() {
  std::lock_guard lock(mutex_);
  stopped_ = true;
  frames_.clear();
  ready_.notify_all();
  space_.notify_all();
}

EncoderThread::EncoderThread(std::string name, std::function<void(const cv::Mat&)> add,
                             std::function<void()> finish, size_t capacity)
    : name_(std::move(name)),
      add_(std::move(add)),
      finish_(std::move(finish)),
      queue_(capacity),
      thread_([this] { run(); }) {}

EncoderThread::~EncoderThread() { stop(); }

void EncoderThread::run() {
  pthread_setname_np(pthread_self(), name_.substr(0, 15).c_str());
  try {
    while (std::optional<cv::Mat> frame = queue_.pop()) {
      const Stopwatch busy;
      add_(*frame);
      busy_ms_ += busy.ms();
    }
    if (!aborted_) {
      const Stopwatch busy;
      finish_();
      busy_ms_ += busy.ms();
    }
  } catch (...) {
    error_ = std::current_exception();
    queue_.abort();
  }
}

bool EncoderThread::push(const cv::Mat& frame) { return queue_.push(frame); }

double EncoderThread::join() {
  queue_.close();
  if (thread_.joinable()) thread_.join();
  if (error_) std::rethrow_exception(error_);
  return busy_ms_;
}

void EncoderThread::stop() {
  aborted_ = true;
  queue_.abort();
  if (thread_.joinable()) thread_.join();
}

}  // namespace dk
