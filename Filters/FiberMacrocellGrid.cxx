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

int SubcellGrid::DefaultSplit(int cellSize)
{
  for (int split : { 4, 2 })
  {
    if (cellSize % split == 0 && cellSize / split >= 2)
    {
      return split;
    }
  }
  return 1;
}

namespace
{
/// Code of a lower bound v in [lo, hi]: the largest whose decoded value is <= v.
std::uint8_t EncodeLower(float lo, float hi, float v)
{
  int q = hi > lo ? static_cast<int>((v - lo) / (hi - lo) * 255.0f) : 0;
  q = std::min(255, std::max(0, q + 1));
  while (q > 0 && SubcellGrid::Decode(lo, hi, q) > v)
  {
    --q;
  }
  return static_cast<std::uint8_t>(q);
}

/// Code of an upper bound v in [lo, hi]: the smallest whose decoded value is >= v.
std::uint8_t EncodeUpper(float lo, float hi, float v)
{
  int q = hi > lo ? static_cast<int>((v - lo) / (hi - lo) * 255.0f) : 0;
  q = std::min(255, std::max(0, q - 1));
  while (q < 255 && SubcellGrid::Decode(lo, hi, q) < v)
  {
    ++q;
  }
  return static_cast<std::uint8_t>(q);
}

struct SubBox
{
  float Lo1, Hi1, Lo2, Hi2;
  bool NoData;
  static SubBox Empty()
  {
    const float inf = std::numeric_limits<float>::infinity();
    return { inf, -inf, inf, -inf, false };
  }
  void Add(float a, float b)
  {
    // One comparison per select: NaN never enters a bound.
    this->Lo1 = a < this->Lo1 ? a : this->Lo1;
    this->Hi1 = a > this->Hi1 ? a : this->Hi1;
    this->Lo2 = b < this->Lo2 ? b : this->Lo2;
    this->Hi2 = b > this->Hi2 ? b : this->Hi2;
    this->NoData = this->NoData || a != a || b != b;
  }
  void Merge(const SubBox& o)
  {
    this->Lo1 = std::min(this->Lo1, o.Lo1);
    this->Hi1 = std::max(this->Hi1, o.Hi1);
    this->Lo2 = std::min(this->Lo2, o.Lo2);
    this->Hi2 = std::max(this->Hi2, o.Hi2);
    this->NoData = this->NoData || o.NoData;
  }
};
}

void ComputeSubcellGrid(
  const float* pair, const MacrocellLayout& layout, int split, SubcellGrid& out)
{
  if (split < 1 || split > 4 || layout.CellSize % split != 0)
  {
    split = 1;
  }
  out.Layout = layout;
  out.Split = split;
  const std::size_t cells = layout.NumberOfMacrocells();
  const int per = split * split * split;
  out.Boxes.assign(4 * cells, 0.0f);
  out.Codes.assign(4 * cells * per, 0);
  out.NoData.assign(cells, 0);
  const MacrocellLayout sub =
    MacrocellLayout::Make(layout.PointDims, layout.CellSize / split, layout.Halo);
  const std::size_t sy = 2 * static_cast<std::size_t>(layout.PointDims[0]);
  const std::size_t sz = sy * static_cast<std::size_t>(layout.PointDims[1]);
  vtkSMPTools::For(0, layout.Cells[2], [&](vtkIdType zBegin, vtkIdType zEnd) {
    // Separable per macrocell: boxes of the subcells' x ranges per point row, merged over
    // the subcells' y ranges, then over their z ranges.
    std::vector<SubBox> rows, planes;
    for (vtkIdType mz = zBegin; mz < zEnd; ++mz)
    {
      for (int my = 0; my < layout.Cells[1]; ++my)
      {
        for (int mx = 0; mx < layout.Cells[0]; ++mx)
        {
          const int m3[3] = { mx, my, static_cast<int>(mz) };
          int first[3][4], last[3][4], lo[3], hi[3];
          for (int a = 0; a < 3; ++a)
          {
            for (int f = 0; f < split; ++f)
            {
              sub.PointRange(a, m3[a] * split + f, &first[a][f], &last[a][f]);
            }
            lo[a] = first[a][0];
            hi[a] = last[a][0];
            for (int f = 1; f < split; ++f)
            {
              lo[a] = std::min(lo[a], first[a][f]);
              hi[a] = std::max(hi[a], last[a][f]);
            }
          }
          const int ly = hi[1] - lo[1] + 1, lz = hi[2] - lo[2] + 1;
          rows.assign(static_cast<std::size_t>(lz) * ly * split, SubBox::Empty());
          for (int z = lo[2]; z <= hi[2]; ++z)
          {
            for (int y = lo[1]; y <= hi[1]; ++y)
            {
              const float* row = pair + z * sz + y * sy;
              SubBox* dst = &rows[(static_cast<std::size_t>(z - lo[2]) * ly + (y - lo[1])) * split];
              for (int f = 0; f < split; ++f)
              {
                for (int x = first[0][f]; x <= last[0][f]; ++x)
                {
                  dst[f].Add(row[2 * x], row[2 * x + 1]);
                }
              }
            }
          }
          planes.assign(static_cast<std::size_t>(lz) * split * split, SubBox::Empty());
          for (int z = 0; z < lz; ++z)
          {
            for (int fy = 0; fy < split; ++fy)
            {
              for (int y = first[1][fy]; y <= last[1][fy]; ++y)
              {
                for (int fx = 0; fx < split; ++fx)
                {
                  planes[(static_cast<std::size_t>(z) * split + fy) * split + fx].Merge(
                    rows[(static_cast<std::size_t>(z) * ly + (y - lo[1])) * split + fx]);
                }
              }
            }
          }
          SubBox boxes[64];
          SubBox all = SubBox::Empty();
          for (int fz = 0; fz < split; ++fz)
          {
            for (int s = 0; s < split * split; ++s)
            {
              SubBox box = SubBox::Empty();
              for (int z = first[2][fz]; z <= last[2][fz]; ++z)
              {
                box.Merge(planes[static_cast<std::size_t>(z - lo[2]) * split * split + s]);
              }
              boxes[fz * split * split + s] = box;
              all.Merge(box);
            }
          }
          const std::size_t m =
            (static_cast<std::size_t>(mz) * layout.Cells[1] + my) * layout.Cells[0] + mx;
          float* b = &out.Boxes[4 * m];
          b[0] = all.Lo1;
          b[1] = all.Hi1;
          b[2] = all.Lo2;
          b[3] = all.Hi2;
          std::uint64_t noData = 0;
          std::uint8_t* q = &out.Codes[4 * m * per];
          for (int s = 0; s < per; ++s, q += 4)
          {
            const SubBox& box = boxes[s];
            noData |= box.NoData ? (std::uint64_t(1) << s) : 0;
            if (!(box.Lo1 <= box.Hi1 && box.Lo2 <= box.Hi2))
            {
              q[0] = q[2] = 255;
              q[1] = q[3] = 0;
              continue;
            }
            q[0] = EncodeLower(all.Lo1, all.Hi1, box.Lo1);
            q[1] = EncodeUpper(all.Lo1, all.Hi1, box.Hi1);
            q[2] = EncodeLower(all.Lo2, all.Hi2, box.Lo2);
            q[3] = EncodeUpper(all.Lo2, all.Hi2, box.Hi2);
          }
          out.NoData[m] = noData;
        }
      }
    }
  });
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
