// SPDX-License-Identifier: BSD-3-Clause
#include "FiberDefaultPolygon.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fibersurfaces
{
std::array<Point2, 4> DensestRegionBox(const double* given, int bins1, int bins2,
  const double range1[2], const double range2[2], int halfWidthBins, const double* cornerCounts)
{
  // Degenerate corners: more than DegenerateCornerShare of the points on one corner pair.
  bool degenerate[4] = { false, false, false, false };
  std::vector<double> working;
  const double* counts = given;
  if (given && cornerCounts && bins1 > 0 && bins2 > 0)
  {
    double total = 0.0;
    for (int b = 0; b < bins1 * bins2; ++b)
    {
      total += std::isfinite(given[b]) ? given[b] : 0.0;
    }
    const int cornerBins[4] = { 0, bins1 - 1, bins1 * (bins2 - 1), bins1 * bins2 - 1 };
    for (int c = 0; c < 4; ++c)
    {
      degenerate[c] = total > 0.0 && cornerCounts[c] > DegenerateCornerShare * total;
      if (degenerate[c])
      {
        if (working.empty())
        {
          working.assign(given, given + bins1 * bins2);
        }
        working[cornerBins[c]] = 0.0;
      }
    }
    if (!working.empty())
    {
      counts = working.data();
    }
  }
  auto box = [&](double lo1, double hi1, double lo2, double hi2) {
    return std::array<Point2, 4>{ Point2{ lo1, lo2 }, Point2{ hi1, lo2 }, Point2{ hi1, hi2 },
      Point2{ lo1, hi2 } };
  };
  const double w1 = range1[1] - range1[0];
  const double w2 = range2[1] - range2[0];
  int best = -1;
  double bestCount = 0.0, bestOffCentre = 0.0;
  for (int j = 0; counts && j < bins2; ++j)
  {
    for (int i = 0; i < bins1; ++i)
    {
      double sum = 0.0;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          const int ii = i + di, jj = j + dj;
          if (ii >= 0 && ii < bins1 && jj >= 0 && jj < bins2 &&
            std::isfinite(counts[ii + bins1 * jj]))
          {
            sum += counts[ii + bins1 * jj];
          }
        }
      }
      const double offCentre = std::abs(i + 0.5 - 0.5 * bins1) + std::abs(j + 0.5 - 0.5 * bins2);
      if (sum > bestCount || (sum == bestCount && sum > 0.0 && offCentre < bestOffCentre))
      {
        best = i + bins1 * j;
        bestCount = sum;
        bestOffCentre = offCentre;
      }
    }
  }
  if (best < 0)
  {
    return box(
      range1[0] + 0.3 * w1, range1[0] + 0.7 * w1, range2[0] + 0.3 * w2, range2[0] + 0.7 * w2);
  }
  const int i = best % bins1, j = best / bins1;
  const double bin1 = w1 / bins1, bin2 = w2 / bins2;
  double lo1 = std::max(range1[0], range1[0] + (i - halfWidthBins) * bin1);
  double hi1 = std::min(range1[1], range1[0] + (i + 1 + halfWidthBins) * bin1);
  double lo2 = std::max(range2[0], range2[0] + (j - halfWidthBins) * bin2);
  double hi2 = std::min(range2[1], range2[0] + (j + 1 + halfWidthBins) * bin2);
  // A degenerate corner inside the box (on its edges, as the box is clamped to the ranges):
  // both edges through it move a bin inwards, where the box keeps some width.
  for (int c = 0; c < 4; ++c)
  {
    const bool max1 = c & 1, max2 = c & 2;
    const bool inside =
      (max1 ? hi1 >= range1[1] : lo1 <= range1[0]) && (max2 ? hi2 >= range2[1] : lo2 <= range2[0]);
    if (!degenerate[c] || !inside)
    {
      continue;
    }
    if (max1 && hi1 - bin1 > lo1)
    {
      hi1 -= bin1;
    }
    else if (!max1 && lo1 + bin1 < hi1)
    {
      lo1 += bin1;
    }
    if (max2 && hi2 - bin2 > lo2)
    {
      hi2 -= bin2;
    }
    else if (!max2 && lo2 + bin2 < hi2)
    {
      lo2 += bin2;
    }
  }
  return box(lo1, hi1, lo2, hi2);
}
}
