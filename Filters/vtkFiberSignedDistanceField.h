// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberSignedDistanceField
 * @brief Per-polygon signed distance fields over the normalised range square [0,1]^2.
 *
 * One plane of Resolution x Resolution floats per polygon, texel (i, j) sampling the range
 * point u = ((i + 0.5) / R, (j + 0.5) / R), i.e. the layout a GL texture with those texel centres
 * expects. Values are the exact Euclidean distance to the polygon boundary in normalised units,
 * negative inside (even-odd rule); open polylines store the unsigned distance. Distances are
 * exact up to MaximumDistance and clamped beyond it: the field stays 1-Lipschitz, which is all
 * empty-space skipping needs, and far-away vertices (1e30) cannot spoil float precision.
 *
 * Invalid polygons (vtkFiberPolygonSet::IsValid, or a vertex more than 1e9 range widths
 * outside the data range, where double arithmetic stops being exact enough) get a plane of
 * +MaximumDistance (no surface) and a warning naming the polygon and the reason.
 *
 * Cost is O(R^2 * segments) with rows spread over vtkSMPTools threads and a branch-free inner
 * loop the compiler vectorises; the inside test is a per-row scanline of edge crossings.
 */
#ifndef vtkFiberSignedDistanceField_h
#define vtkFiberSignedDistanceField_h

#include "FiberSurfacesFiltersModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#ifndef __VTK_WRAP__
#include <vector> // for std::vector
#endif

class vtkFiberPolygonSet;
class vtkImageData;

class FIBERSURFACESFILTERS_EXPORT vtkFiberSignedDistanceField : public vtkObject
{
public:
  static vtkFiberSignedDistanceField* New();
  vtkTypeMacro(vtkFiberSignedDistanceField, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetPolygons(vtkFiberPolygonSet* polygons);
  vtkFiberPolygonSet* GetPolygons();

  ///@{
  /// Data ranges of the two fields that map to [0, 1] (use the GLOBAL range across ranks).
  /// A zero-width range is widened as FiberRangeMap::FromDataRange documents.
  vtkSetVector2Macro(Range1, double);
  vtkGetVector2Macro(Range1, double);
  vtkSetVector2Macro(Range2, double);
  vtkGetVector2Macro(Range2, double);
  ///@}

  ///@{
  /// Texels per side (default 256, clamped to [2, 8192]).
  vtkSetClampMacro(Resolution, int, 2, 8192);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /// Distances beyond this (normalised units) are clamped. Default 2 (> sqrt 2, the diagonal).
  vtkSetClampMacro(MaximumDistance, double, 1e-3, 1e6);
  vtkGetMacro(MaximumDistance, double);
  ///@}

  /// Rebuilds the planes if the polygons or parameters changed since the last build.
  /// Returns the number of valid polygons.
  int Update();

  int GetNumberOfPlanes() const;
  /// Plane of polygon p, row-major (u1 fastest), Resolution^2 floats; null when out of range.
  const float* GetPlane(int p) const;
  /// Was polygon p valid at the last Update()?
  bool GetPolygonValid(int p) const;

  /// Bilinear lookup at normalised (u1, u2), clamped to the texel centres at the borders, the
  /// way a GL_LINEAR / GL_CLAMP_TO_EDGE texture samples it.
  double Sample(int p, double u1, double u2) const;

  /// The planes as an image (Resolution x Resolution x 1, one float array "SignedDistance"
  /// with a component per polygon) for display and debugging, in normalised coordinates.
  vtkSmartPointer<vtkImageData> ToImageData() const;

  /// Wall time of the last rebuild in milliseconds (0 when Update() found nothing to do).
  vtkGetMacro(LastBuildMilliseconds, double);

protected:
  vtkFiberSignedDistanceField();
  ~vtkFiberSignedDistanceField() override;

private:
  vtkFiberSignedDistanceField(const vtkFiberSignedDistanceField&) = delete;
  void operator=(const vtkFiberSignedDistanceField&) = delete;

  vtkSmartPointer<vtkFiberPolygonSet> Polygons;
  double Range1[2] = { 0.0, 1.0 };
  double Range2[2] = { 0.0, 1.0 };
  int Resolution = 256;
  double MaximumDistance = 2.0;
  double LastBuildMilliseconds = 0.0;
  vtkMTimeType BuildTime = 0;
#ifndef __VTK_WRAP__
  std::vector<std::vector<float>> Planes;
  std::vector<bool> Valid;
#endif
};

#endif
