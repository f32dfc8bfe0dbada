// The learner queue: FIFO, a producer waits while it is full, and close() releases
// every waiter (so actors stop cleanly, never stuck on a full queue).
#include "core/exec/bounded_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace uavmarl {
namespace {

TEST(BoundedQueue, KeepsOrderAndWrapsAround) {
  BoundedQueue<int> queue(3);
  int out = 0;
  for (int round = 0; round < 3; ++round) {
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(queue.push(10 * round + k));
    EXPECT_EQ(queue.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(queue.pop(out));
      EXPECT_EQ(out, 10 * round + k);
    }
  }
  EXPECT_THROW(BoundedQueue<int>(0), std::invalid_argument);
}

TEST(BoundedQueue, PushWaitsWhileFullUntilAPop) {
  BoundedQueue<int> queue(2);
  ASSERT_TRUE(queue.push(1));
  ASSERT_TRUE(queue.push(2));
  std::atomic<bool> pushed{false};
  BoundedQueue<int>::Clock::duration waited{};
  std::thread producer([&] {
    EXPECT_TRUE(queue.push(3, &waited));
    pushed = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(pushed.load());  // the queue is full: it cannot have returned
  int out = 0;
  ASSERT_TRUE(queue.pop(out));
  producer.join();
  EXPECT_TRUE(pushed.load());
  EXPECT_GT(waited.count(), 0);  // it reports having waited
  ASSERT_TRUE(queue.pop(out));
  EXPECT_EQ(out, 2);
  ASSERT_TRUE(queue.pop(out));
  EXPECT_EQ(out, 3);
}

TEST(BoundedQueue, CloseReleasesAProducerOnAFullQueueAndAConsumerOnAnEmptyOne) {
  BoundedQueue<int> full(1), empty(1);
  ASSERT_TRUE(full.push(1));
  std::atomic<int> returned{0};
  std::thread producer([&] {
    EXPECT_FALSE(full.push(2));  // dropped: closed while waiting
    ++returned;
  });
  std::thread consumer([&] {
    int out = 0;
    EXPECT_FALSE(empty.pop(out));
    ++returned;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  full.close();
  empty.close();
  producer.join();
  consumer.join();
  EXPECT_EQ(returned.load(), 2);
  EXPECT_TRUE(full.closed());
  EXPECT_FALSE(full.push(3));  // and later calls return at once
  int out = 0;
  EXPECT_FALSE(full.pop(out));
}

}  // namespace
}  // namespace uavmarl
