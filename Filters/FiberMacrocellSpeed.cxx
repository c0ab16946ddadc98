// SPDX-License-Identifier: BSD-3-Clause
// ComputeMacrocellSpeedBounds (declared in FiberMacrocellGrid.h).
#include "FiberMacrocellGrid.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fibersurfaces
{
namespace
{
/// The largest eigenvalue of E1 E1^T + E2 E2^T for the per-axis edge bounds E1, E2 (3-vectors
/// of one field each): the largest (E1 . s)^2 + (E2 . s)^2 over unit s, which bounds |du/ds|^2
/// where |d f_c / d x_a| <= E_ca. Its non-zero eigenvalues are those of the 2x2 Gram matrix.
double LargestEigenvalue(const double e[2][3])
{
  const double a = e[0][0] * e[0][0] + e[0][1] * e[0][1] + e[0][2] * e[0][2];
  const double b = e[1][0] * e[1][0] + e[1][1] * e[1][1] + e[1][2] * e[1][2];
  const double c = e[0][0] * e[1][0] + e[0][1] * e[1][1] + e[0][2] * e[1][2];
  return 0.5 * (a + b) + std::sqrt(0.25 * (a - b) * (a - b) + c * c);
}

/// |a - b| folded into a running maximum that ignores NaN (std::max keeps its first argument
/// when the comparison is false): points without data bound nothing.
float Fold(float running, float a, float b)
{
  return std::max(running, std::abs(a - b));
}

/// Point index range of one macrocell along an axis; its cells are [Lo, max(Lo, Hi - 1)]
/// (one cell of no extent on a 1-point axis), a cell's far point min(i + 1, Hi).
struct Span
{
  int Lo = 0, Hi = 0;
  int Cells() const { return std::max(this->Hi - this->Lo, 1); }
  int Far(int i) const { return std::min(i + 1, this->Hi); }
};

/// The interleaved pair (f1, f2) of a point grid.
struct PairGrid
{
  const float* Pair;
  std::size_t Nx, Ny;
  const float* At(int i, int j, int k) const
  {
    return this->Pair + 2 * ((static_cast<std::size_t>(k) * this->Ny + j) * this->Nx + i);
  }
};

/// The cubic B-spline's derivatives inside a cell mix the edges of the cells around it, so its
/// edge bounds are the macrocell's (halo included) for all of it: one eigenvalue.
double MacrocellWideEigenvalue(const PairGrid& grid, const Span span[3])
{
  float edge[2][3] = { { 0, 0, 0 }, { 0, 0, 0 } };
  for (int k = span[2].Lo; k <= span[2].Hi; ++k)
  {
    for (int j = span[1].Lo; j <= span[1].Hi; ++j)
    {
      for (int i = span[0].Lo; i <= span[0].Hi; ++i)
      {
        const float* v = grid.At(i, j, k);
        const float* x = grid.At(span[0].Far(i), j, k);
        const float* y = grid.At(i, span[1].Far(j), k);
        const float* z = grid.At(i, j, span[2].Far(k));
        for (int c = 0; c < 2; ++c)
        {
          edge[c][0] = Fold(edge[c][0], x[c], v[c]);
          edge[c][1] = Fold(edge[c][1], y[c], v[c]);
          edge[c][2] = Fold(edge[c][2], z[c], v[c]);
        }
      }
    }
  }
  const double e[2][3] = { { edge[0][0], edge[0][1], edge[0][2] },
    { edge[1][0], edge[1][1], edge[1][2] } };
  return LargestEigenvalue(e);
}

/// Trilinear: inside a cell, d f / d x_a interpolates the cell's own 4 edge differences along
/// a, so each cell has its own bounds; the largest eigenvalue over the macrocell's cells
/// (tighter than one from per-axis maxima taken over different cells). `layers` is scratch:
/// per point layer, axis (x, y) and field, every cell's x-edge bound (its 2 x-edges in that
/// layer) and y-edge bound; the cell layer between two point layers reads both.
double LargestCellEigenvalue(
  const PairGrid& grid, const Span span[3], std::vector<float> (&layers)[2][2][2])
{
  const int cx = span[0].Cells(), cy = span[1].Cells(), cz = span[2].Cells();
  for (auto& layer : layers)
  {
    for (auto& axis : layer)
    {
      for (auto& field : axis)
      {
        field.resize(static_cast<std::size_t>(cx) * cy);
      }
    }
  }
  // Offsets, in floats, from a cell's base point to its far x and y neighbours (none on a
  // 1-point axis).
  const std::size_t farX = span[0].Hi > span[0].Lo ? 2 : 0;
  const std::size_t farY = span[1].Hi > span[1].Lo ? 2 * grid.Nx : 0;
  auto planeEdges = [&](int k, std::vector<float>(&edges)[2][2]) {
    for (int j = 0; j < cy; ++j)
    {
      const float* v = grid.At(span[0].Lo, span[1].Lo + j, k);
      for (int i = 0; i < cx; ++i, v += 2)
      {
        for (int c = 0; c < 2; ++c)
        {
          const float v00 = v[c], v10 = v[farX + c], v01 = v[farY + c], v11 = v[farY + farX + c];
          edges[0][c][j * cx + i] = Fold(Fold(0.0f, v10, v00), v11, v01);
          edges[1][c][j * cx + i] = Fold(Fold(0.0f, v01, v00), v11, v10);
        }
      }
    }
  };
  double largest = 0.0;
  int near = 0; // layers[near] holds point layer k, layers[1 - near] gets layer Far(k)
  planeEdges(span[2].Lo, layers[near]);
  for (int l = 0; l < cz; ++l)
  {
    const int k = span[2].Lo + l, k1 = span[2].Far(k);
    planeEdges(k1, layers[1 - near]);
    for (int j = 0; j < cy; ++j)
    {
      const float* v = grid.At(span[0].Lo, span[1].Lo + j, k);
      const float* w = grid.At(span[0].Lo, span[1].Lo + j, k1);
      const std::size_t row = static_cast<std::size_t>(j) * cx;
      const float* nearX[2] = { layers[near][0][0].data() + row, layers[near][0][1].data() + row };
      const float* nearY[2] = { layers[near][1][0].data() + row, layers[near][1][1].data() + row };
      const float* farLayerX[2] = { layers[1 - near][0][0].data() + row,
        layers[1 - near][0][1].data() + row };
      const float* farLayerY[2] = { layers[1 - near][1][0].data() + row,
        layers[1 - near][1][1].data() + row };
      for (int i = 0; i < cx; ++i, v += 2, w += 2)
      {
        float e[2][3];
        for (int c = 0; c < 2; ++c)
        {
          e[c][0] = std::max(nearX[c][i], farLayerX[c][i]);
          e[c][1] = std::max(nearY[c][i], farLayerY[c][i]);
          float z = Fold(0.0f, w[c], v[c]);
          z = Fold(z, w[farX + c], v[farX + c]);
          z = Fold(z, w[farY + c], v[farY + c]);
          e[c][2] = Fold(z, w[farY + farX + c], v[farY + farX + c]);
        }
        // The trace bounds the eigenvalue, so most cells need no square root; in float, with
        // a margin over its rounding, only to pass over those.
        const float trace = e[0][0] * e[0][0] + e[0][1] * e[0][1] + e[0][2] * e[0][2] +
          e[1][0] * e[1][0] + e[1][1] * e[1][1] + e[1][2] * e[1][2];
        if (static_cast<double>(trace) * (1.0 + 1e-5) > largest)
        {
          const double exact[2][3] = { { e[0][0], e[0][1], e[0][2] },
            { e[1][0], e[1][1], e[1][2] } };
          largest = std::max(largest, LargestEigenvalue(exact));
        }
      }
    }
    near = 1 - near;
  }
  return largest;
}
}

void ComputeMacrocellSpeedBounds(const float* pair, const MacrocellLayout& layout, float* out)
{
  const PairGrid grid{ pair, static_cast<std::size_t>(layout.PointDims[0]),
    static_cast<std::size_t>(layout.PointDims[1]) };
  vtkSMPTools::For(
    0, static_cast<vtkIdType>(layout.NumberOfMacrocells()), [&](vtkIdType begin, vtkIdType end) {
      std::vector<float> layers[2][2][2];
      for (vtkIdType m = begin; m < end; ++m)
      {
        const int index[3] = { static_cast<int>(m % layout.Cells[0]),
          static_cast<int>((m / layout.Cells[0]) % layout.Cells[1]),
          static_cast<int>(m / (static_cast<vtkIdType>(layout.Cells[0]) * layout.Cells[1])) };
        Span span[3];
        for (int a = 0; a < 3; ++a)
        {
          layout.PointRange(a, index[a], &span[a].Lo, &span[a].Hi);
        }
        const double largest = layout.Halo > 0 ? MacrocellWideEigenvalue(grid, span)
                                               : LargestCellEigenvalue(grid, span, layers);
        // Rounded up so that float rounding never makes the bound smaller than the truth.
        out[m] = std::nextafter(static_cast<float>(std::sqrt(largest)), HUGE_VALF);
      }
    });
}
} // namespace fibersurfaces
