#pragma once
// The live view's two channels between the real-time loop and the pages watching it
// (docs/view.md): FrameBroadcast carries frames out to any number of readers, CommandInbox
// carries control messages in. The loop's side of both never waits for a page: a page that
// reads slowly misses frames, it never slows the simulation.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "fdmkit/io/control_datagram.hpp"

namespace fdmkit {

// A ring of the last `capacity` frames, written by one producer and read by any number of
// readers, each with its own cursor (so several pages watch one run).
class FrameBroadcast {
 public:
  // Each slot keeps `frame_bytes` reserved, so publishing a frame of that size never allocates.
  explicit FrameBroadcast(std::size_t capacity = 64, std::size_t frame_bytes = 2048);

  // Copies the frame into the next slot, over the oldest. Never waits: when a reader holds the
  // ring at that instant (copying a frame out), the frame is dropped, counted, and false returned.
  bool publish(std::string_view frame);
  // Ends the stream: readers get what is left, then Closed. Later frames are refused.
  void close();

  enum class Read { Frame, Timeout, Closed };
  // Where a new reader starts: at the newest frame (or the first one to come).
  std::uint64_t start_cursor() const;
  // The frame at `cursor` (frames are numbered 0, 1, ... as published) into `out`, waiting up to
  // `timeout` for it; the cursor moves past it. A reader more than `capacity` frames behind skips
  // to the oldest frame kept, and `skipped` grows by the frames it missed.
  Read read(std::uint64_t& cursor, std::string& out, std::chrono::nanoseconds timeout, std::uint64_t& skipped);

  std::size_t capacity() const { return slots_.size(); }
  std::uint64_t published() const;  // frames in the ring's history (accepted by publish)
  std::uint64_t dropped() const;    // frames publish refused because a reader held the ring
  std::uint64_t skipped() const;    // frames readers missed by falling behind, over all readers

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<std::string> slots_;
  std::uint64_t head_ = 0;     // frames published; frame n is in slots_[n % capacity]
  std::atomic<std::uint64_t> dropped_{0};  // counted when the lock was not taken
  std::uint64_t skipped_ = 0;
  bool closed_ = false;
};

// Control messages from the pages (POST /api/live/control) to the loop, which applies them as
// it applies UDP datagrams. Bounded: a page posting faster than the loop drains is refused.
class CommandInbox {
 public:
  explicit CommandInbox(std::size_t capacity = 256) : capacity_(capacity) { waiting_.reserve(capacity); }
  // False when `capacity` messages are already waiting.
  bool post(const io::ControlMessage& msg);
  // Moves the waiting messages, oldest first, into `out` (cleared first). Never waits: when a
  // page is posting at that instant, takes nothing this time (the next frame will).
  void take(std::vector<io::ControlMessage>& out);

 private:
  std::mutex mutex_;
  std::vector<io::ControlMessage> waiting_;
  std::size_t capacity_;
  std::atomic<bool> pending_{false};  // something is waiting: take() locks only then
};

// What the real-time loop shares with the live view's server.
struct LiveChannels {
  explicit LiveChannels(std::size_t ring_frames = 64) : frames(ring_frames) {}
  FrameBroadcast frames;
  CommandInbox commands;
  double stream_rate_hz = 60.0;  // at most this many frames a second to the pages (30-60 Hz)
};

}  // namespace fdmkit
