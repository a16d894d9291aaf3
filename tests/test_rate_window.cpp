// The progress line's ETA (tools/docksim/rate_window.h): the rate over a recent window, counted
// from the step learning starts at, on made-up (step, time) samples with known answers.
#include <gtest/gtest.h>

#include "rate_window.h"

namespace docksim::cli {
namespace {

TEST(RateWindow, NoRateBeforeTwoSamples) {
  RateWindow w(30.0);
  EXPECT_FALSE(w.rate());
  EXPECT_FALSE(w.eta(100));
  w.add(0, 0.0);
  EXPECT_FALSE(w.eta(100));
  w.add(0, 0.0);  // same time: no rate either
  EXPECT_FALSE(w.rate());
  w.add(10, 2.0);
  ASSERT_TRUE(w.eta(100));
  EXPECT_DOUBLE_EQ(*w.rate(), 5.0);
  EXPECT_DOUBLE_EQ(*w.eta(100), 18.0);  // 90 steps at 5 steps/s
}

// TD3's warm-up: 1000 random steps in 1 s, then 100 steps/s. Counted from step 1000, the ETA
// is the learning speed's from the first sample after it; counting the warm-up (the old line)
// would give 10000 steps / ~190 steps/s at t = 10 s.
TEST(RateWindow, TheWarmUpDoesNotCountAsSpeed) {
  RateWindow w(30.0, 1000);
  for (int i = 0; i <= 10; ++i) w.add(100 * i, 0.1 * i);           // warm-up, 1000 steps/s
  EXPECT_FALSE(w.rate()) << "one sample at step 1000 only";
  for (int i = 1; i <= 9; ++i) w.add(1000 + 100 * i, 1.0 + i);     // learning, 100 steps/s
  ASSERT_TRUE(w.rate());
  EXPECT_DOUBLE_EQ(*w.rate(), 100.0);
  EXPECT_DOUBLE_EQ(*w.eta(11000), 91.0);  // 9100 steps left at 100 steps/s
  RateWindow all(30.0, 0);
  for (int i = 0; i <= 10; ++i) all.add(100 * i, 0.1 * i);
  for (int i = 1; i <= 9; ++i) all.add(1000 + 100 * i, 1.0 + i);
  EXPECT_GT(*all.rate(), 180.0) << "the warm-up inflates a rate counted from step 0";
}

// The rate is the recent one: after a slow start and a speed-up the window forgets the start.
TEST(RateWindow, TheWindowForgetsOldSpeed) {
  RateWindow w(10.0);
  long done = 0;
  for (int t = 0; t <= 100; ++t) w.add(done += (t <= 50 ? 10 : 40), t);  // 10/s, then 40/s
  EXPECT_DOUBLE_EQ(*w.rate(), 40.0);
  EXPECT_DOUBLE_EQ(*w.eta(done + 400), 10.0);
  RateWindow slow_now(10.0);
  done = 0;
  for (int t = 0; t <= 100; ++t) slow_now.add(done += (t <= 50 ? 40 : 10), t);
  EXPECT_DOUBLE_EQ(*slow_now.rate(), 10.0);
}

}  // namespace
}  // namespace docksim::cli
