// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberDefaultPolygon.h
 * @brief The first polygon offered to a user: a box around a dense region of the joint
 * histogram (plain C++, no VTK types).
 *
 * The representation draws it when no polygon is given, so that choosing "Fiber Surface"
 * shows a surface at once. A box around where many voxels' value pairs lie encloses a
 * substantial part of the volume, so its fiber surface is large and in view.
 *
 * Degenerate mass. Real data hold masks and empty regions: many points with exactly one value
 * pair, at a corner of the ranges (Isabel's land, 1.1 % of the points at (0, 0); the viscous
 * fingers' empty fluid, 1.9 % at (0, 0) beside 44 % of near-zero values in the same bin). A
 * box around that bin, or with an edge through that pair, draws the plateau's noise: the
 * distance is 0 over a whole region. Such corners (more than DegenerateCornerShare of the
 * points) are left out of the search, and the box's edges are kept a bin away from them.
 */
#ifndef FiberDefaultPolygon_h
#define FiberDefaultPolygon_h

#include "FiberRangeGeometry.h"
#include "FiberSurfacesFiltersModule.h" // for export macro

#include <array>

namespace fibersurfaces
{
/**
 * Counter-clockwise box (data units) centred on the densest bin of a bins1 x bins2 joint
 * histogram (counts[i + bins1 * j], bin i of [range1[0], range1[1]] along value1) after a 3x3
 * box blur, so that a dense region beats an isolated spike; it spans the centre bin and
 * halfWidthBins bins on each side, clamped to the ranges. Ties go to the bin nearest the
 * middle of the range. An empty histogram gives the box over the middle 40 % of both ranges.
 * cornerCounts (optional, RangeCornerCounts::Count): the points exactly at each corner of the
 * ranges; a degenerate corner's bin is left out and the box kept a bin off that corner.
 */
FIBERSURFACESFILTERS_EXPORT std::array<Point2, 4> DensestRegionBox(const double* counts, int bins1,
  int bins2, const double range1[2], const double range2[2], int halfWidthBins,
  const double* cornerCounts = nullptr);

/// The default polygon's histogram (bins per field) and its box's half width in bins, as the
/// representation and the main program use them (they draw the same box).
constexpr int DefaultPolygonBins = 32;
constexpr int DefaultPolygonHalfWidthBins = 3;

/// A value pair at a corner of the ranges held by more than this share of the points is
/// degenerate mass (a mask, an empty region, a fill value).
constexpr double DegenerateCornerShare = 0.005;

/// The points whose value pair is exactly a corner of the ranges, the cornerCounts of
/// DensestRegionBox: (min1, min2), (max1, min2), (min1, max2), (max1, max2).
struct RangeCornerCounts
{
  double Count[4] = { 0.0, 0.0, 0.0, 0.0 };
  void Add(double v1, double v2, const double range1[2], const double range2[2])
  {
    const bool lo1 = v1 == range1[0], hi1 = v1 == range1[1];
    const bool lo2 = v2 == range2[0], hi2 = v2 == range2[1];
    this->Count[0] += lo1 && lo2;
    this->Count[1] += hi1 && lo2;
    this->Count[2] += lo1 && hi2;
    this->Count[3] += hi1 && hi2;
  }
};
}

#endif
