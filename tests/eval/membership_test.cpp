#include "hybridcat/eval/membership.h"

#include <gtest/gtest.h>

namespace hybridcat::eval {
namespace {

using knowledge::Event;
using Kind = knowledge::Event::Kind;

Event event(Kind kind,
            std::uint64_t step,
            knowledge::CategoryId category,
            knowledge::CategoryId other = 0) {
  return Event{kind, step, category, other};
}

TEST(MembershipTracker, FollowsCreateAssignMergeSplitRemove) {
  MembershipTracker t;
  t.present(1, 0);
  t.apply(event(Kind::Created, 1, 1));
  EXPECT_TRUE(t.desiredPartition());
  t.present(2, 0);
  t.apply(event(Kind::Created, 2, 2));
  EXPECT_FALSE(t.desiredPartition());  // class 0 spread over two categories
  t.apply(event(Kind::Merged, 2, 1, 2));
  EXPECT_TRUE(t.desiredPartition());
  EXPECT_EQ(t.categoryOf(2), 1u);

  t.present(3, 1);
  t.apply(event(Kind::Assigned, 3, 1));
  EXPECT_FALSE(t.desiredPartition());  // category 1 mixes classes 0 and 1
  t.apply(event(Kind::Split, 3, 3, 1));
  EXPECT_TRUE(t.desiredPartition());
  EXPECT_EQ(t.categoryOf(3), 3u);
  EXPECT_EQ(t.members().at(1).size(), 2u);

  // A split that empties a category, followed by its removal.
  t.present(4, 2);
  t.apply(event(Kind::Created, 4, 4));
  t.apply(event(Kind::Split, 4, 5, 4));
  t.apply(event(Kind::Removed, 4, 4));
  EXPECT_EQ(t.members().count(4), 0u);
  EXPECT_EQ(t.categoryOf(4), 5u);
  EXPECT_TRUE(t.desiredPartition());
}

}  // namespace
}  // namespace hybridcat::eval
