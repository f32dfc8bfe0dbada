// The bounded queue of one event stream (core/serve/event_queue.h).
#include "core/serve/event_queue.h"

#include <gtest/gtest.h>

namespace uavmarl {
namespace {

std::shared_ptr<const std::string> event(size_t bytes) {
  return std::make_shared<const std::string>(bytes, 'e');
}

// The limits count what waits behind the front event, which may be in flight.
TEST(EventQueue, RefusesWhatWouldPassItsBytesOrCount) {
  EventQueue queue(3, 100);
  EXPECT_TRUE(queue.push(event(10)));  // the front: being written
  EXPECT_TRUE(queue.push(event(60)));
  EXPECT_FALSE(queue.push(event(41)));  // 101 bytes would wait
  EXPECT_TRUE(queue.push(event(40)));
  EXPECT_EQ(queue.bytes(), 110u);
  queue.pop();  // the 60 is now in flight, the 40 waits
  EXPECT_EQ(queue.bytes(), 100u);
  EXPECT_TRUE(queue.push(event(60)));
  EXPECT_FALSE(queue.push(event(1)));
  queue.clear();
  EXPECT_TRUE(queue.empty());
  EXPECT_EQ(queue.bytes(), 0u);

  EventQueue counted(3, 1000);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(counted.push(event(1))) << i;  // front + 3 waiting
  EXPECT_FALSE(counted.push(event(1)));                                  // a fourth waiting event
}

// A whole state of a large fleet is one event larger than the limit: it goes in whenever
// nothing waits behind the front, as when the stream's header is still being written
// (a state refused there closed every new stream of a large fleet at once).
TEST(EventQueue, TakesAnOversizedEventWhenNothingWaits) {
  EventQueue empty(3, 100);
  EXPECT_TRUE(empty.push(event(500)));
  EventQueue stream(3, 100);
  EXPECT_TRUE(stream.push(event(90)));   // the event stream's HTTP header, in flight
  EXPECT_TRUE(stream.push(event(500)));  // the first whole state
  EXPECT_FALSE(stream.push(event(1)));   // 501 bytes would wait
}

}  // namespace
}  // namespace uavmarl
