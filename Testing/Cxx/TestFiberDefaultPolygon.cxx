// SPDX-License-Identifier: BSD-3-Clause
// The representation's first polygon: a box around the densest region of the histogram.
#include "FiberDefaultPolygon.h"

#include <gtest/gtest.h>

#include <vector>

using fibersurfaces::DensestRegionBox;

TEST(DefaultPolygon, BoxAroundTheDenseRegionNotAnIsolatedSpike)
{
  // 10 x 10 bins over [0, 10] x [-5, 5]: a 3 x 3 block of 100 at bins (6..8, 1..3) and a
  // single spike of 500 at (1, 8). Blurred, the block's centre (7, 2) sums 900, the spike 500.
  std::vector<double> counts(100, 1.0);
  for (int j = 1; j <= 3; ++j)
  {
    for (int i = 6; i <= 8; ++i)
    {
      counts[i + 10 * j] = 100.0;
    }
  }
  counts[1 + 10 * 8] = 500.0;
  const double r1[2] = { 0.0, 10.0 }, r2[2] = { -5.0, 5.0 };
  const auto box = DensestRegionBox(counts.data(), 10, 10, r1, r2, 1);
  EXPECT_DOUBLE_EQ(box[0][0], 6.0); // bins 6..8 along value1: [6, 9]
  EXPECT_DOUBLE_EQ(box[1][0], 9.0);
  EXPECT_DOUBLE_EQ(box[0][1], -4.0); // bins 1..3 along value2: [-4, -1]
  EXPECT_DOUBLE_EQ(box[2][1], -1.0);
  // Counter-clockwise.
  const double area2 = (box[1][0] - box[0][0]) * (box[2][1] - box[1][1]);
  EXPECT_GT(area2, 0.0);
}

TEST(DefaultPolygon, ClampedToTheRangeAndFallsBackWhenEmpty)
{
  std::vector<double> counts(16, 0.0);
  counts[0] = 50.0; // the corner bin
  const double r1[2] = { 0.0, 4.0 }, r2[2] = { 0.0, 4.0 };
  // Blurred, bins (0..1, 0..1) all sum 50; the tie goes to (1, 1), nearest the middle, and
  // its box of 2 bins on each side is clamped to the range on every side.
  auto box = DensestRegionBox(counts.data(), 4, 4, r1, r2, 2);
  EXPECT_DOUBLE_EQ(box[0][0], 0.0);
  EXPECT_DOUBLE_EQ(box[0][1], 0.0);
  EXPECT_DOUBLE_EQ(box[2][0], 4.0);
  EXPECT_DOUBLE_EQ(box[2][1], 4.0);
  box = DensestRegionBox(counts.data(), 4, 4, r1, r2, 0);
  EXPECT_DOUBLE_EQ(box[0][0], 1.0);
  EXPECT_DOUBLE_EQ(box[2][0], 2.0);

  std::fill(counts.begin(), counts.end(), 0.0);
  box = DensestRegionBox(counts.data(), 4, 4, r1, r2, 2);
  EXPECT_DOUBLE_EQ(box[0][0], 1.2);
  EXPECT_DOUBLE_EQ(box[2][0], 2.8);
  box = DensestRegionBox(nullptr, 0, 0, r1, r2, 2);
  EXPECT_DOUBLE_EQ(box[0][1], 1.2);
}

TEST(DefaultPolygon, UniformHistogramPicksTheMiddle)
{
  std::vector<double> counts(64, 7.0);
  const double r1[2] = { 0.0, 8.0 }, r2[2] = { 0.0, 8.0 };
  const auto box = DensestRegionBox(counts.data(), 8, 8, r1, r2, 1);
  // Interior bins all blur to 63; the nearest to the middle are 3 and 4 (tie: first found).
  EXPECT_GE(box[0][0], 2.0);
  EXPECT_LE(box[2][0], 6.0);
  EXPECT_GE(box[0][1], 2.0);
  EXPECT_LE(box[2][1], 6.0);
}

TEST(DefaultPolygon, DegenerateCornersAreLeftOut)
{
  // A mask: two thirds of the points exactly at (min1, min2), the rest a smooth bump around
  // bin (6, 5) of 10 x 10.
  std::vector<double> counts(100, 0.0);
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < 10; ++i)
    {
      counts[i + 10 * j] = 100.0 * std::exp(-0.5 * ((i - 6) * (i - 6) + (j - 5) * (j - 5)));
    }
  }
  double total = 0.0;
  for (double c : counts)
  {
    total += c;
  }
  const double mask = 2.0 * total;
  counts[0] += mask;
  const double r1[2] = { 0.0, 10.0 }, r2[2] = { 0.0, 10.0 };
  // Without the corner counts the corner's spike wins, and the box has edges through (0, 0).
  auto box = DensestRegionBox(counts.data(), 10, 10, r1, r2, 2);
  EXPECT_DOUBLE_EQ(box[0][0], 0.0);
  EXPECT_DOUBLE_EQ(box[0][1], 0.0);
  // With them the box sits on the bump, centred on bin (6, 5).
  const double corners[4] = { mask, 0.0, 0.0, 0.0 };
  box = DensestRegionBox(counts.data(), 10, 10, r1, r2, 2, corners);
  EXPECT_DOUBLE_EQ(box[0][0], 4.0);
  EXPECT_DOUBLE_EQ(box[2][0], 9.0);
  EXPECT_DOUBLE_EQ(box[0][1], 3.0);
  EXPECT_DOUBLE_EQ(box[2][1], 8.0);

  // A box that reaches the degenerate corner keeps its edges a bin off it; a corner under
  // DegenerateCornerShare is ordinary data.
  std::vector<double> nearCorner(100, 0.0);
  nearCorner[1 + 10 * 1] = 1000.0;
  nearCorner[0] = 50.0;
  const double held[4] = { 50.0, 0.0, 0.0, 0.0 };
  // (bins 0..2 blur alike; the tie goes to (2, 2), nearest the middle: the box [0, 5]².)
  box = DensestRegionBox(nearCorner.data(), 10, 10, r1, r2, 2, held);
  EXPECT_DOUBLE_EQ(box[0][0], 1.0);
  EXPECT_DOUBLE_EQ(box[0][1], 1.0);
  EXPECT_DOUBLE_EQ(box[2][0], 5.0);
  const double few[4] = { 0.004 * 1050.0, 0.0, 0.0, 0.0 };
  box = DensestRegionBox(nearCorner.data(), 10, 10, r1, r2, 2, few);
  EXPECT_DOUBLE_EQ(box[0][0], 0.0);

  // The counter.
  fibersurfaces::RangeCornerCounts count;
  count.Add(0.0, 0.0, r1, r2);
  count.Add(10.0, 0.0, r1, r2);
  count.Add(0.0, 10.0, r1, r2);
  count.Add(10.0, 10.0, r1, r2);
  count.Add(0.0, 5.0, r1, r2);
  EXPECT_EQ(count.Count[0] + count.Count[1] + count.Count[2] + count.Count[3], 4.0);
}
