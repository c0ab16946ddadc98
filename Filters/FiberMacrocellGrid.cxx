// SPDX-License-Identifier: BSD-3-Clause
#include "FiberMacrocellGrid.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace fibersurfaces
{
MacrocellLayout MacrocellLayout::Make(const int pointDims[3], int cellSize, int halo)
{
  MacrocellLayout layout;
  layout.CellSize = std::max(1, cellSize);
  layout.Halo = std::max(0, halo);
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
  *first = std::max(0, std::min(m * this->CellSize, this->PointDims[axis] - 1) - this->Halo);
  *last = std::min((m + 1) * this->CellSize + this->Halo, this->PointDims[axis] - 1);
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
  void Merge(const Box& b)
  {
    this->Lo1 = std::min(this->Lo1, b.Lo1);
    this->Hi1 = std::max(this->Hi1, b.Hi1);
    this->Lo2 = std::min(this->Lo2, b.Lo2);
    this->Hi2 = std::max(this->Hi2, b.Hi2);
  }
};

// Element-wise reductions of interleaved (f1, f2) rows. Each is written as one comparison per
// select so that NaN never enters a bound (a comparison with NaN is false and keeps the old
// bound) and so that the loops vectorise (minps/maxps have exactly these semantics).
template <typename T>
void MinInto(const T* v, std::size_t count, T* lo)
{
  for (std::size_t k = 0; k < count; ++k)
  {
    const T x = v[k];
    const T l = lo[k];
    lo[k] = x < l ? x : l;
  }
}

template <typename T>
void MaxInto(const T* v, std::size_t count, T* hi)
{
  for (std::size_t k = 0; k < count; ++k)
  {
    const T x = v[k];
    const T h = hi[k];
    hi[k] = x > h ? x : h;
  }
}

template <typename T>
void Accumulate(const T* v, std::size_t count, T* lo, T* hi)
{
  for (std::size_t k = 0; k < count; ++k)
  {
    const T x = v[k];
    const T l = lo[k];
    const T h = hi[k];
    lo[k] = x < l ? x : l;
    hi[k] = x > h ? x : h;
  }
}

template <typename T>
void ComputeRanges(const T* pair, const MacrocellLayout& layout, T* out)
{
  const int nx = layout.PointDims[0];
  const int ny = layout.PointDims[1];
  const int mx = layout.Cells[0];
  const int my = layout.Cells[1];
  const std::size_t rowValues = 2 * static_cast<std::size_t>(nx);
  const T inf = std::numeric_limits<T>::infinity();
  // Separable reduction, one macrocell z slab per task: each point row y of the slab is
  // reduced over the slab's z points (contiguous, vectorised), the rows of one macrocell row
  // are merged over y (the shared boundary row is reduced once and reused), and the merged row
  // is reduced over the x points of each macrocell. Each point is read (n+1)/n times.
  vtkSMPTools::For(0, layout.Cells[2], [&](vtkIdType zBegin, vtkIdType zEnd) {
    std::vector<int> xFirst(mx), xLast(mx);
    for (int m = 0; m < mx; ++m)
    {
      layout.PointRange(0, m, &xFirst[m], &xLast[m]);
    }
    // (lo, hi) rows: `row` is the z-reduced point row y, `acc` the merge over a macrocell's y.
    std::vector<T> rowLo(rowValues), rowHi(rowValues), accLo(rowValues), accHi(rowValues);
    for (vtkIdType mz = zBegin; mz < zEnd; ++mz)
    {
      int z0, z1;
      layout.PointRange(2, static_cast<int>(mz), &z0, &z1);
      int rowY = -1; // point row held in rowLo/rowHi
      auto reduceRow = [&](int y) {
        std::fill(rowLo.begin(), rowLo.end(), inf);
        std::fill(rowHi.begin(), rowHi.end(), -inf);
        for (int z = z0; z <= z1; ++z)
        {
          Accumulate(pair + (static_cast<std::size_t>(z) * ny + y) * rowValues, rowValues,
            rowLo.data(), rowHi.data());
        }
        rowY = y;
      };
      for (int m2 = 0; m2 < my; ++m2)
      {
        int y0, y1;
        layout.PointRange(1, m2, &y0, &y1);
        if (rowY != y0)
        {
          reduceRow(y0);
        }
        std::copy(rowLo.begin(), rowLo.end(), accLo.begin());
        std::copy(rowHi.begin(), rowHi.end(), accHi.begin());
        for (int y = y0 + 1; y <= y1; ++y)
        {
          reduceRow(y);
          // Lower bounds merge into lower bounds only: an empty (+inf, -inf) bound must stay
          // empty.
          MinInto(rowLo.data(), rowValues, accLo.data());
          MaxInto(rowHi.data(), rowValues, accHi.data());
        }
        // rowLo/rowHi now hold point row y1, the first row of the next macrocell row.
        T* dst = out + 4 * (static_cast<std::size_t>(mz) * my + m2) * mx;
        for (int m = 0; m < mx; ++m)
        {
          Box<T> box = Box<T>::Empty();
          for (int x = xFirst[m]; x <= xLast[m]; ++x)
          {
            box.Merge({ accLo[2 * x], accHi[2 * x], accLo[2 * x + 1], accHi[2 * x + 1] });
          }
          dst[4 * m + 0] = box.Lo1;
          dst[4 * m + 1] = box.Hi1;
          dst[4 * m + 2] = box.Lo2;
          dst[4 * m + 3] = box.Hi2;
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
