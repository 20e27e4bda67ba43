// The live view's frame ring (include/fdmkit/run/live_stream.hpp): a reader that keeps up gets
// every frame in order, several readers each get them all, a reader that falls behind skips to
// the oldest frame kept and is told how many it missed, publishing never waits for a reader
// (it returns at once with a full ring and a stalled reader), and close() ends a waiting read.
// The command inbox is bounded and hands its messages over oldest first.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "fdmkit/run/live_stream.hpp"

namespace fdmkit {
namespace {

using namespace std::chrono_literals;
using Read = FrameBroadcast::Read;

TEST(FrameBroadcast, ReadersThatKeepUpGetEveryFrameInOrder) {
  FrameBroadcast ring(8);
  std::uint64_t a = ring.start_cursor(), b = ring.start_cursor(), skipped = 0;
  std::string out;
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(ring.publish("frame " + std::to_string(i)));
    ASSERT_EQ(ring.read(a, out, 0ns, skipped), Read::Frame);
    EXPECT_EQ(out, "frame " + std::to_string(i));
    ASSERT_EQ(ring.read(b, out, 0ns, skipped), Read::Frame);
    EXPECT_EQ(out, "frame " + std::to_string(i));
  }
  EXPECT_EQ(ring.read(a, out, 0ns, skipped), Read::Timeout);
  EXPECT_EQ(skipped, 0u);
  EXPECT_EQ(ring.published(), 20u);
}

TEST(FrameBroadcast, ASlowReaderSkipsToTheOldestFrameKeptAndCountsWhatItMissed) {
  FrameBroadcast ring(8);
  std::uint64_t cursor = ring.start_cursor(), skipped = 0;
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(ring.publish(std::to_string(i)));  // nobody reads: none refused
  std::string out;
  for (int i = 92; i < 100; ++i) {
    ASSERT_EQ(ring.read(cursor, out, 0ns, skipped), Read::Frame);
    EXPECT_EQ(out, std::to_string(i));
  }
  EXPECT_EQ(skipped, 92u);
  EXPECT_EQ(ring.skipped(), 92u);
  EXPECT_EQ(ring.dropped(), 0u);
  // A reader that comes late starts at the newest frame.
  std::uint64_t late = ring.start_cursor(), late_skipped = 0;
  ASSERT_EQ(ring.read(late, out, 0ns, late_skipped), Read::Frame);
  EXPECT_EQ(out, "99");
}

TEST(FrameBroadcast, PublishingNeverWaitsForAReaderAndFramesArriveWhole) {
  // One reader reads as fast as it can while the producer publishes 200000 frames. publish()
  // only try-locks, so it cannot wait; what follows must still hold whatever the interleaving:
  // each frame is accepted or counted as dropped, every frame read is one published, whole, in
  // increasing order, and read + skipped accounts for every accepted frame.
  FrameBroadcast ring(16);
  constexpr int kFrames = 200000;
  std::atomic<bool> done{false};
  std::uint64_t received = 0, skipped = 0;
  bool whole = true, ordered = true;
  std::uint64_t cursor = ring.start_cursor();  // taken before the first frame: it counts all
  std::thread reader([&] {
    std::string out;
    long last = -1;
    for (;;) {
      const Read r = ring.read(cursor, out, 10ms, skipped);
      if (r == Read::Closed) break;
      if (r != Read::Frame) continue;
      ++received;
      const long n = std::stol(out.substr(0, out.find(' ')));
      whole = whole && out == std::to_string(n) + " " + std::string(static_cast<std::size_t>(n % 300), 'x');
      ordered = ordered && n > last;
      last = n;
    }
    done = true;
  });
  std::uint64_t accepted = 0;
  for (long i = 0; i < kFrames; ++i)
    accepted += ring.publish(std::to_string(accepted) + " " + std::string(static_cast<std::size_t>(accepted % 300), 'x'));
  ring.close();
  reader.join();
  EXPECT_TRUE(done);
  EXPECT_TRUE(whole);
  EXPECT_TRUE(ordered);
  EXPECT_EQ(accepted + ring.dropped(), static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(ring.published(), accepted);
  EXPECT_EQ(received + skipped, accepted);
  EXPECT_FALSE(ring.publish("after close"));
}

TEST(FrameBroadcast, CloseEndsAWaitingRead) {
  FrameBroadcast ring(4);
  std::uint64_t cursor = ring.start_cursor(), skipped = 0;
  std::string out;
  Read got = Read::Frame;
  std::thread reader([&] { got = ring.read(cursor, out, std::chrono::hours(1), skipped); });
  std::this_thread::sleep_for(20ms);
  ring.close();
  reader.join();
  EXPECT_EQ(got, Read::Closed);
}

TEST(CommandInbox, IsBoundedAndHandsOverOldestFirst) {
  CommandInbox inbox(3);
  io::ControlMessage m;
  for (int i = 0; i < 3; ++i) {
    m.seq = static_cast<std::uint64_t>(i);
    EXPECT_TRUE(inbox.post(m));
  }
  EXPECT_FALSE(inbox.post(m));  // full: refused, not queued
  std::vector<io::ControlMessage> out;
  inbox.take(out);
  ASSERT_EQ(out.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out[static_cast<std::size_t>(i)].seq, static_cast<std::uint64_t>(i));
  inbox.take(out);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(inbox.post(m));
}

}  // namespace
}  // namespace fdmkit
