#include "fdmkit/run/live_stream.hpp"

#include <algorithm>

namespace fdmkit {

FrameBroadcast::FrameBroadcast(std::size_t capacity, std::size_t frame_bytes) : slots_(std::max<std::size_t>(1, capacity)) {
  for (std::string& s : slots_) s.reserve(frame_bytes);
}

bool FrameBroadcast::publish(std::string_view frame) {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (closed_) return false;
  slots_[head_ % slots_.size()].assign(frame);
  ++head_;
  lock.unlock();
  ready_.notify_all();
  return true;
}

void FrameBroadcast::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

std::uint64_t FrameBroadcast::start_cursor() const {
  std::lock_guard lock(mutex_);
  return head_ > 0 ? head_ - 1 : 0;
}

FrameBroadcast::Read FrameBroadcast::read(std::uint64_t& cursor, std::string& out, std::chrono::nanoseconds timeout,
                                          std::uint64_t& skipped) {
  std::unique_lock lock(mutex_);
  if (!ready_.wait_for(lock, timeout, [&] { return head_ > cursor || closed_; })) return Read::Timeout;
  if (head_ <= cursor) return Read::Closed;  // closed, and nothing left for this reader
  const std::uint64_t n = slots_.size();
  if (head_ - cursor > n) {
    const std::uint64_t missed = head_ - cursor - n;
    skipped += missed;
    skipped_ += missed;
    cursor = head_ - n;
  }
  out.assign(slots_[cursor % n]);
  ++cursor;
  return Read::Frame;
}

std::uint64_t FrameBroadcast::published() const {
  std::lock_guard lock(mutex_);
  return head_;
}

std::uint64_t FrameBroadcast::dropped() const { return dropped_.load(std::memory_order_relaxed); }

std::uint64_t FrameBroadcast::skipped() const {
  std::lock_guard lock(mutex_);
  return skipped_;
}

bool CommandInbox::post(const io::ControlMessage& msg) {
  std::lock_guard lock(mutex_);
  if (waiting_.size() >= capacity_) return false;
  waiting_.push_back(msg);
  pending_.store(true, std::memory_order_release);
  return true;
}

void CommandInbox::take(std::vector<io::ControlMessage>& out) {
  out.clear();
  if (!pending_.load(std::memory_order_acquire)) return;  // the usual frame: nothing, and no lock
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  out.swap(waiting_);
  pending_.store(false, std::memory_order_relaxed);
  waiting_.reserve(capacity_);
}

}  // namespace fdmkit
