// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberInputVolume.h
 * @brief The main program's input: image files read with VTK's readers, the two fields
 * chosen and paired on one grid, control polygons from the command line, and the default
 * polygon when none is given.
 *
 * Every function reports failure with a message meant for the user (file and array names,
 * what was found instead) and never throws or crashes on bad files.
 */
#ifndef FiberInputVolume_h
#define FiberInputVolume_h

#include "FiberRangeGeometry.h" // for Point2

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkFiberPolygonSet;
class vtkImageData;

namespace fiberinput
{
/// The file name endings ReadImage knows, for messages and the help text.
const char* SupportedFormats();

/**
 * Reads `path` as image data with the VTK reader its extension names: .vti / .pvti (VTK XML),
 * .vtk (legacy structured points), .mha / .mhd (MetaImage), .nrrd / .nhdr (NRRD). Null, with
 * `error` set, for a missing or unreadable file, an unknown extension, a file that is not
 * image data, or an image without points.
 */
vtkSmartPointer<vtkImageData> ReadImage(const std::string& path, std::string* error);

/**
 * Do `a` and `b` have the same points: extent, origin, spacing and direction? Origins may
 * differ by 1e-4 of a voxel, spacings by 1e-5 relative, directions by 1e-5 (files store them
 * as text). False with the first difference in `difference`.
 */
bool SameGrid(vtkImageData* a, vtkImageData* b, std::string* difference);

/// Two fields on one grid, ready for the mapper and the histogram.
struct FieldPair
{
  vtkSmartPointer<vtkImageData> Image; // holds point arrays ArrayNames[0] and [1]
  std::string ArrayNames[2];           // names in Image (unique when the files' names clash)
  std::string Labels[2];               // for titles and messages: "velocityMag (isabel_30.vti)"
};

/**
 * One or two images (`paths` for messages) to a field pair. `requested[c]` empty means
 * "choose": f1 / f2, else the first single-component point arrays, by
 * fibersurfaces::ChooseFiberArrays (one image: two arrays from it; two images: the first
 * array of each, preferring f1 in the first and f2 in the second). Two images must share
 * their grid; field 1 comes from the first and field 2 from the second. A named array must be
 * a numeric single-component point array. `warning` receives a note worth printing (the same
 * array used twice), else stays empty.
 */
bool MakeFieldPair(const std::vector<vtkSmartPointer<vtkImageData>>& images,
  const std::vector<std::string>& paths, const std::string requested[2], FieldPair* pair,
  std::string* error, std::string* warning);

/**
 * "x,y;x,y;x,y[;...]" (data units of the two fields, at least 3 vertices, optional spaces)
 * to vertices. False with a message naming the bad vertex otherwise.
 */
bool ParsePolygon(
  const std::string& text, std::vector<fibersurfaces::Point2>* vertices, std::string* error);

/// The inverse of ParsePolygon, with every value written so that it reads back exactly.
std::string FormatPolygon(const std::vector<fibersurfaces::Point2>& vertices);

/**
 * The polygon the Fiber Surface representation draws when none is given: a box around the
 * densest region of the fields' 32 x 32 joint histogram (fibersurfaces::DensestRegionBox).
 */
std::vector<fibersurfaces::Point2> DefaultPolygon(const FieldPair& pair);

/// The colour of polygon `index` when none is given (the representation's default palette).
void DefaultColor(int index, double rgba[4]);
}

#endif
