// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberDefaultPolygon.h
 * @brief The first polygon offered to a user: a box around a dense region of the joint
 * histogram (plain C++, no VTK types).
 *
 * The representation draws it when no polygon is given, so that choosing "Fiber Surface"
 * shows a surface at once. A box around where many voxels' value pairs lie encloses a
 * substantial part of the volume, so its fiber surface is large and in view.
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
 */
FIBERSURFACESFILTERS_EXPORT std::array<Point2, 4> DensestRegionBox(const double* counts, int bins1,
  int bins2, const double range1[2], const double range2[2], int halfWidthBins);
}

#endif
