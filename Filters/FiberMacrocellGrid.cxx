// SPDX-License-Identifier: BSD-3-Clause
#include "FiberMacrocellGrid.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace fibersurfaces
{
MacrocellLayout MacrocellLayout::Make(const int pointDims[3], int cellSize)
{
  MacrocellLayout layout;
  layout.CellSize = std::max(1, cellSize);
  for (int a = 0; a < 3; ++a)
  {
    layout.PointDims[a] = std::max(1, pointDims[a]);
    const int cells = layout.PointDims[a] - 1;
    layout.Cells[a] = std::max(1, (cells + layout.CellSize - 1) / layout.CellSize);
  }
  return layout;
}

void MacrocellLayout::PointRange(int axis, int m, int* first, int* last) const
{
  *first = std::min(m * this->CellSize, this->PointDims[axis] - 1);
  *last = std::min((m + 1) * this->CellSize, this->PointDims[axis] - 1);
}

namespace
{
template <typename T>
struct Box
{
  T Lo1, Hi1, Lo2, Hi2;
  static Box Empty()
  {
    const T inf = std::numeric_limits<T>::infinity();
    return { inf, -inf, inf, -inf };
  }
  // Written as comparisons so that NaN never enters the box.
  void Add(T v1, T v2)
  {
    if (v1 < this->Lo1)
      this->Lo1 = v1;
    if (v1 > this->Hi1)
      this->Hi1 = v1;
    if (v2 < this->Lo2)
      this->Lo2 = v2;
    if (v2 > this->Hi2)
      this->Hi2 = v2;
  }
  void Merge(const Box& b)
  {
    this->Lo1 = std::min(this->Lo1, b.Lo1);
    this->Hi1 = std::max(this->Hi1, b.Hi1);
    this->Lo2 = std::min(this->Lo2, b.Lo2);
    this->Hi2 = std::max(this->Hi2, b.Hi2);
  }
};

template <typename T>
void ComputeRanges(const T* pair, const MacrocellLayout& layout, T* out)
{
  const int nx = layout.PointDims[0];
  const int ny = layout.PointDims[1];
  const int mx = layout.Cells[0];
  const int my = layout.Cells[1];
  // Separable reduction per macrocell slab: first over x and z into one box per (point row y,
  // macrocell column), then over y. Each point is read (n+1)/n times per axis at most.
  vtkSMPTools::For(0, layout.Cells[2], [&](vtkIdType zBegin, vtkIdType zEnd) {
    std::vector<Box<T>> rows(static_cast<std::size_t>(ny) * mx);
    std::vector<int> xFirst(mx), xLast(mx);
    for (int m = 0; m < mx; ++m)
    {
      layout.PointRange(0, m, &xFirst[m], &xLast[m]);
    }
    for (vtkIdType mz = zBegin; mz < zEnd; ++mz)
    {
      std::fill(rows.begin(), rows.end(), Box<T>::Empty());
      int z0, z1;
      layout.PointRange(2, static_cast<int>(mz), &z0, &z1);
      for (int z = z0; z <= z1; ++z)
      {
        for (int y = 0; y < ny; ++y)
        {
          const T* row = pair + 2 * (static_cast<std::size_t>(z) * ny + y) * nx;
          Box<T>* boxes = rows.data() + static_cast<std::size_t>(y) * mx;
          for (int m = 0; m < mx; ++m)
          {
            Box<T> box = boxes[m];
            for (int x = xFirst[m]; x <= xLast[m]; ++x)
            {
              box.Add(row[2 * x], row[2 * x + 1]);
            }
            boxes[m] = box;
          }
        }
      }
      for (int m2 = 0; m2 < my; ++m2)
      {
        int y0, y1;
        layout.PointRange(1, m2, &y0, &y1);
        for (int m = 0; m < mx; ++m)
        {
          Box<T> box = Box<T>::Empty();
          for (int y = y0; y <= y1; ++y)
          {
            box.Merge(rows[static_cast<std::size_t>(y) * mx + m]);
          }
          T* dst = out + 4 * ((static_cast<std::size_t>(mz) * my + m2) * mx + m);
          dst[0] = box.Lo1;
          dst[1] = box.Hi1;
          dst[2] = box.Lo2;
          dst[3] = box.Hi2;
        }
      }
    }
  });
}
}

void ComputeMacrocellRanges(const float* pair, const MacrocellLayout& layout, float* out)
{
  ComputeRanges(pair, layout, out);
}

void ComputeMacrocellRanges(const double* pair, const MacrocellLayout& layout, double* out)
{
  ComputeRanges(pair, layout, out);
}
} // namespace fibersurfaces
