// The bounded queue of one event stream (core/serve/event_queue.h).
#include "core/serve/event_queue.h"

#include <gtest/gtest.h>

namespace uavmarl {
namespace {

std::shared_ptr<const std::string> event(size_t bytes) {
  return std::make_shared<const std::string>(bytes, 'e');
}

TEST(EventQueue, RefusesWhatWouldPassItsBytesOrCount) {
  EventQueue queue(3, 100);
  EXPECT_TRUE(queue.push(event(60)));
  EXPECT_FALSE(queue.push(event(41)));  // 101 bytes
  EXPECT_TRUE(queue.push(event(40)));
  EXPECT_EQ(queue.bytes(), 100u);
  queue.pop();
  EXPECT_EQ(queue.bytes(), 40u);
  EXPECT_TRUE(queue.push(event(1)));
  EXPECT_TRUE(queue.push(event(1)));
  EXPECT_FALSE(queue.push(event(1)));  // a fourth event
  queue.clear();
  EXPECT_TRUE(queue.empty());
  EXPECT_EQ(queue.bytes(), 0u);
}

TEST(EventQueue, TakesOneOversizedEventWhenEmpty) {
  EventQueue queue(3, 100);
  EXPECT_TRUE(queue.push(event(500)));  // a whole state of a large fleet
  EXPECT_FALSE(queue.push(event(1)));
}

}  // namespace
}  // namespace uavmarl
