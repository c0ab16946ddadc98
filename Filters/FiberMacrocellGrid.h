// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberMacrocellGrid.h
 * @brief Plain C++ macrocell min/max reduction over a 2-field point grid (no VTK types).
 *
 * A macrocell of edge n covers the cells [m*n, (m+1)*n) of each axis, i.e. the points
 * m*n ... min((m+1)*n, dim-1) inclusive: its own n^3 voxels plus the forward neighbour points
 * that trilinear interpolation inside its last cells reads. So every value a ray can
 * interpolate inside a macrocell lies in its [min, max] box and skipping never drops a hit.
 * Axes of one point (1-voxel-thick volumes) get one macrocell that covers that point.
 *
 * NaN values are ignored (comparisons with NaN are false); a macrocell with only NaN gets
 * min = +inf, max = -inf (an empty box that no polygon can cross). Infinite values do enter
 * the boxes: callers map them first (the mapper's field pair packs every non-finite value as
 * NaN, "no data"; vtkFiberMacrocellGrid turns them into NaN too).
 */
#ifndef FiberMacrocellGrid_h
#define FiberMacrocellGrid_h

#include "FiberSurfacesFiltersModule.h" // for export macro

#include <cstddef>

namespace fibersurfaces
{
struct FIBERSURFACESFILTERS_EXPORT MacrocellLayout
{
  int PointDims[3] = { 1, 1, 1 };
  int CellSize = 1;
  /// Extra points on each side of every macrocell: 0 for trilinear sampling, 1 for the
  /// cubic B-spline, whose value inside a cell depends on the 4^3 points around it.
  int Halo = 0;
  int Cells[3] = { 1, 1, 1 };

  static MacrocellLayout Make(const int pointDims[3], int cellSize, int halo = 0);
  std::size_t NumberOfMacrocells() const
  {
    return static_cast<std::size_t>(this->Cells[0]) * this->Cells[1] * this->Cells[2];
  }
  /// First and last point index (inclusive) of macrocell m along axis a, halo included.
  void PointRange(int axis, int m, int* first, int* last) const;
};

/**
 * Computes (min1, max1, min2, max2) per macrocell, x fastest, into `out`
 * (4 * NumberOfMacrocells() values). `pair` holds interleaved (f1, f2) per point, x fastest.
 * Multithreaded over z slabs with vtkSMPTools.
 */
FIBERSURFACESFILTERS_EXPORT void ComputeMacrocellRanges(
  const float* pair, const MacrocellLayout& layout, float* out);
FIBERSURFACESFILTERS_EXPORT void ComputeMacrocellRanges(
  const double* pair, const MacrocellLayout& layout, double* out);
/**
 * Per macrocell, a bound G on how fast the range point u = (f1, f2) can move along any unit
 * direction in index space (range units per voxel): for the trilinear interpolant,
 * |du/ds| <= sqrt(sum over fields and axes of (largest edge difference in the macrocell)^2),
 * because each partial derivative inside a cell interpolates that axis's edge differences.
 * A 1-Lipschitz distance d in range space can then change by at most G per voxel, so a step
 * of |d| / G never jumps over a boundary crossing (the guaranteed-hit mode). `out` receives
 * NumberOfMacrocells() values; `pair` is as for ComputeMacrocellRanges.
 */
FIBERSURFACESFILTERS_EXPORT void ComputeMacrocellSpeedBounds(
  const float* pair, const MacrocellLayout& layout, float* out);
} // namespace fibersurfaces

#endif
