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
#include <cstdint>
#include <vector>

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
 * direction s in index space (range units per voxel). Inside a cell of the trilinear
 * interpolant, d f_c / d x_a interpolates the cell's 4 edge differences along a, so it is at
 * most their largest, E_ca; then |du/ds|^2 = sum_c (grad f_c . s)^2 <= sum_c (E_c . |s|)^2, at
 * most the largest eigenvalue of E_1 E_1^T + E_2 E_2^T (a 2x2 Gram matrix's). G is the largest
 * such bound over the macrocell's cells. It is never above sqrt(sum_c,a E_ca^2) with E taken
 * over the whole macrocell, and up to sqrt(2) times below it where the fields' gradients are
 * orthogonal or the steep cells of one field are not the other's (fewer guaranteed steps and
 * longer distance skips). With a halo (the cubic B-spline, whose derivatives inside a cell mix
 * the edges around it), E is taken over the whole macrocell, halo included.
 * A 1-Lipschitz distance d in range space can then change by at most G per voxel, so a step
 * of |d| / G never jumps over a boundary crossing (the guaranteed-hit mode). `out` receives
 * NumberOfMacrocells() values; `pair` is as for ComputeMacrocellRanges.
 */
FIBERSURFACESFILTERS_EXPORT void ComputeMacrocellSpeedBounds(
  const float* pair, const MacrocellLayout& layout, float* out);

/**
 * Each macrocell of a layout split into Split^3 subcells of edge CellSize / Split, each with
 * the range box of its points (its own voxels, the forward neighbour points and the halo, as
 * a macrocell of that edge) stored in 8 bits per bound within its macrocell's box and rounded
 * outwards, so that every value a sample inside the subcell can interpolate lies in the
 * decoded box; and per subcell whether one of its points has no data (NaN in either field).
 * 4 bytes per subcell: with subcells of 2 voxels, 1/16 of the packed pair.
 *
 * Built once per data change, like the macrocell ranges; a renderer that knows the polygons
 * tests the subcells of the macrocells it reaches (the fast CPU caster's finer empty-space
 * skipping), so that an edit does no work per subcell.
 */
struct FIBERSURFACESFILTERS_EXPORT SubcellGrid
{
  MacrocellLayout Layout; // the macrocells
  int Split = 1;          // subcells per macrocell edge
  /// Per macrocell, the union of its subcells' boxes (min1, max1, min2, max2): the box of
  /// ComputeMacrocellRanges; (+inf, -inf) where it has no data at all.
  std::vector<float> Boxes;
  /// Per subcell, macrocell-major (subcells x fastest within a macrocell), the codes of
  /// (min1, max1, min2, max2): min codes 255 and max codes 0 for a subcell without data.
  std::vector<std::uint8_t> Codes;
  /// Per macrocell, bit (z * Split + y) * Split + x set where that subcell has a point
  /// without data; Split <= 4, so 64 bits hold them.
  std::vector<std::uint64_t> NoData;

  /// The largest split of 4, 2 or 1 that divides `cellSize` into subcells of at least 2 voxels.
  static int DefaultSplit(int cellSize);
  int SubcellSize() const { return this->Layout.CellSize / this->Split; }
  int SubcellsPerMacrocell() const { return this->Split * this->Split * this->Split; }
  std::size_t MemoryBytes() const
  {
    return this->Boxes.size() * sizeof(float) + this->Codes.size() +
      this->NoData.size() * sizeof(std::uint64_t);
  }
  /// Decodes code `q` of a bound between lo and hi (the macrocell's bounds of that field).
  static float Decode(float lo, float hi, int q)
  {
    return q >= 255 ? hi : lo + static_cast<float>(q) * ((hi - lo) * (1.0f / 255.0f));
  }
  /// The decoded box (min1, max1, min2, max2) of subcell s of macrocell m; min > max where
  /// the subcell has no data.
  void SubcellBox(std::size_t m, int s, float box[4]) const
  {
    const float* b = &this->Boxes[4 * m];
    const std::uint8_t* q = &this->Codes[4 * (m * this->SubcellsPerMacrocell() + s)];
    box[0] = Decode(b[0], b[1], q[0]);
    box[1] = Decode(b[0], b[1], q[1]);
    box[2] = Decode(b[2], b[3], q[2]);
    box[3] = Decode(b[2], b[3], q[3]);
  }
};

/**
 * Builds `out` for `layout` (its CellSize must be a multiple of `split`, split in 1..4; else
 * split 1 is used) from `pair` (as for ComputeMacrocellRanges). Multithreaded over
 * macrocell z slabs with vtkSMPTools; O(points).
 */
FIBERSURFACESFILTERS_EXPORT void ComputeSubcellGrid(
  const float* pair, const MacrocellLayout& layout, int split, SubcellGrid& out);
} // namespace fibersurfaces

#endif
