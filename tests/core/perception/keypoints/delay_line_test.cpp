#include "core/perception/keypoints/delay_line.hpp"

#include <gtest/gtest.h>

namespace ppsbed::core::keypoints {
namespace {

TEST(DelayLine, ResultsBecomeReadyAfterTheLatency) {
  DelayLine<int> d(0.033);
  d.push(0.0, 1);
  d.push(1.0 / 30, 2);
  EXPECT_FALSE(d.popReady(0.02).has_value());
  EXPECT_EQ(d.popReady(0.04).value(), 1);
  EXPECT_FALSE(d.popReady(0.05).has_value());  // already taken; frame 2 ready at 0.0663
  d.push(2.0 / 30, 3);
  EXPECT_EQ(d.popReady(0.2).value(), 3);  // newest ready wins, older ready dropped
  EXPECT_EQ(d.pending(), 0u);
}

TEST(DelayLine, ZeroLatencyIsImmediateAndNegativeIsRejected) {
  DelayLine<int> d(0.0);
  d.push(0.5, 7);
  EXPECT_EQ(d.popReady(0.5).value(), 7);
  EXPECT_THROW(DelayLine<int>(-0.01), std::invalid_argument);
}

}  // namespace
}  // namespace ppsbed::core::keypoints
