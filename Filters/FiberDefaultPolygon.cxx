// SPDX-License-Identifier: BSD-3-Clause
#include "FiberDefaultPolygon.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fibersurfaces
{
std::array<Point2, 4> DensestRegionBox(const double* counts, int bins1, int bins2,
  const double range1[2], const double range2[2], int halfWidthBins)
{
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
  const double lo1 = std::max(range1[0], range1[0] + (i - halfWidthBins) * bin1);
  const double hi1 = std::min(range1[1], range1[0] + (i + 1 + halfWidthBins) * bin1);
  const double lo2 = std::max(range2[0], range2[0] + (j - halfWidthBins) * bin2);
  const double hi2 = std::min(range2[1], range2[0] + (j + 1 + halfWidthBins) * bin2);
  return box(lo1, hi1, lo2, hi2);
}
}
