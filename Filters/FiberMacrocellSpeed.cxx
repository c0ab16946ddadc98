// SPDX-License-Identifier: BSD-3-Clause
// ComputeMacrocellSpeedBounds (declared in FiberMacrocellGrid.h).
#include "FiberMacrocellGrid.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>

namespace fibersurfaces
{
void ComputeMacrocellSpeedBounds(const float* pair, const MacrocellLayout& layout, float* out)
{
  const std::size_t nx = layout.PointDims[0];
  const std::size_t ny = layout.PointDims[1];
  auto value = [&](int i, int j, int k, int c) {
    return pair[2 * ((static_cast<std::size_t>(k) * ny + j) * nx + i) + c];
  };
  vtkSMPTools::For(0, static_cast<vtkIdType>(layout.NumberOfMacrocells()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType m = begin; m < end; ++m)
    {
      const int mx = static_cast<int>(m % layout.Cells[0]);
      const int my = static_cast<int>((m / layout.Cells[0]) % layout.Cells[1]);
      const int mz = static_cast<int>(m / (static_cast<vtkIdType>(layout.Cells[0]) * layout.Cells[1]));
      int lo[3], hi[3];
      layout.PointRange(0, mx, &lo[0], &hi[0]);
      layout.PointRange(1, my, &lo[1], &hi[1]);
      layout.PointRange(2, mz, &lo[2], &hi[2]);
      // Largest edge difference per field and axis over the macrocell's cells.
      float edge[2][3] = { { 0, 0, 0 }, { 0, 0, 0 } };
      for (int k = lo[2]; k <= hi[2]; ++k)
      {
        for (int j = lo[1]; j <= hi[1]; ++j)
        {
          for (int i = lo[0]; i <= hi[0]; ++i)
          {
            for (int c = 0; c < 2; ++c)
            {
              const float v = value(i, j, k, c);
              if (i < hi[0])
                edge[c][0] = std::max(edge[c][0], std::abs(value(i + 1, j, k, c) - v));
              if (j < hi[1])
                edge[c][1] = std::max(edge[c][1], std::abs(value(i, j + 1, k, c) - v));
              if (k < hi[2])
                edge[c][2] = std::max(edge[c][2], std::abs(value(i, j, k + 1, c) - v));
            }
          }
        }
      }
      double sum = 0.0;
      for (int c = 0; c < 2; ++c)
      {
        for (int a = 0; a < 3; ++a)
        {
          sum += static_cast<double>(edge[c][a]) * edge[c][a];
        }
      }
      // Rounded up so that float rounding never makes the bound smaller than the truth.
      out[m] = std::nextafter(static_cast<float>(std::sqrt(sum)), HUGE_VALF);
    }
  });
}
} // namespace fibersurfaces
