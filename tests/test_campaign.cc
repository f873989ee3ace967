// The batches' statistics (app/outputs/metrics.h: campaign and sweep percentiles); the campaign verb end to end is
// tests/campaign_test.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/outputs/metrics.h"

namespace imubench {
namespace {

// Hyndman & Fan's type 7 (R's quantile() default, NumPy's percentile()): on 1..100 the p-quantile is 1 + 99 p.
TEST(CampaignStats, QuantilesInterpolateBetweenClosestRanks) {
  std::vector<double> x;
  for (int i = 1; i <= 100; ++i) x.push_back(i);
  EXPECT_DOUBLE_EQ(quantileSorted(x, 0.50), 50.5);
  EXPECT_DOUBLE_EQ(quantileSorted(x, 0.95), 95.05);
  EXPECT_DOUBLE_EQ(quantileSorted(x, 0.99), 99.01);
  EXPECT_DOUBLE_EQ(quantileSorted(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantileSorted(x, 1.0), 100.0);
  // Two values: the line between them; one value: itself; none: NaN.
  EXPECT_DOUBLE_EQ(quantileSorted({2.0, 4.0}, 0.25), 2.5);
  EXPECT_DOUBLE_EQ(quantileSorted({7.0}, 0.95), 7.0);
  EXPECT_TRUE(std::isnan(quantileSorted({}, 0.5)));
}

}  // namespace
}  // namespace imubench
