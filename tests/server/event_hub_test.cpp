#include "hybridcat/server/event_hub.h"

#include <gtest/gtest.h>

#include <thread>

namespace hybridcat::server {
namespace {

using std::chrono::milliseconds;

TEST(EventHub, AListenerGetsTheNewestMessageAfterTheOneItSaw) {
  EventHub hub;
  EXPECT_EQ(hub.latest(), 0u);
  EXPECT_FALSE(hub.waitAfter(0, milliseconds(0)).has_value());
  hub.publish("a");
  hub.publish("b");
  const auto newest = hub.waitAfter(0, milliseconds(0));
  ASSERT_TRUE(newest.has_value());
  EXPECT_EQ(newest->data, "b");  // a slow listener skips to the present
  EXPECT_EQ(newest->sequence, 2u);
  EXPECT_FALSE(hub.waitAfter(2, milliseconds(0)).has_value());
}

TEST(EventHub, AWaitingListenerWakesOnPublish) {
  EventHub hub;
  std::thread publisher([&] {
    std::this_thread::sleep_for(milliseconds(20));
    hub.publish("changed");
  });
  const auto message = hub.waitAfter(0, milliseconds(5000));
  publisher.join();
  ASSERT_TRUE(message.has_value());
  EXPECT_EQ(message->data, "changed");
}

TEST(EventHub, CloseWakesEveryListenerForGood) {
  EventHub hub;
  std::thread closer([&] {
    std::this_thread::sleep_for(milliseconds(20));
    hub.close();
  });
  EXPECT_FALSE(hub.waitAfter(0, milliseconds(5000)).has_value());
  closer.join();
  EXPECT_TRUE(hub.closed());
  hub.publish("late");
  EXPECT_FALSE(hub.waitAfter(0, milliseconds(0)).has_value());
}

}  // namespace
}  // namespace hybridcat::server
