// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberPolygonSet
 * @brief Fiber surface control polygons (FSCPs) in data units of the two fields.
 *
 * Each polygon is an ordered list of (value1, value2) vertices, a closed/open flag and an RGBA
 * colour (alpha < 1 asks for a translucent surface). Closed polygons bound a region of the
 * range; the fiber surface is the preimage of the boundary. Open polylines have no inside.
 *
 * Validation (IsValid) refuses, with a reason: non-finite vertices; closed polygons with fewer
 * than 3 distinct vertices or zero area (all vertices collinear); open polylines with fewer
 * than 2 distinct vertices. Consecutive repeated vertices (and a closing vertex equal to the
 * first) are allowed and ignored. Self-intersecting polygons are valid: their inside is
 * defined by the even-odd rule (see FiberRangeGeometry.h).
 *
 * The flat forms SetFromTriplets/GetTriplets match the ParaView property `FiberPolygons`:
 * (polygon index, value1, value2) per vertex, vertices in order.
 */
#ifndef vtkFiberPolygonSet_h
#define vtkFiberPolygonSet_h

#include "FiberSurfacesFiltersModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string
#ifndef __VTK_WRAP__
#include "FiberRangeGeometry.h" // for Point2
#include <vector>               // for std::vector
#endif

class FIBERSURFACESFILTERS_EXPORT vtkFiberPolygonSet : public vtkObject
{
public:
  static vtkFiberPolygonSet* New();
  vtkTypeMacro(vtkFiberPolygonSet, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Appends a polygon of `count` vertices given as interleaved (value1, value2) pairs.
  /// Returns its index. Colour defaults to opaque white.
  int AddPolygon(const double* xy, int count, bool closed = true);
  int AddPolygon(const double* xy, int count, bool closed, const double rgba[4]);
  void RemovePolygon(int polygon);
  void RemoveAllPolygons();
  int GetNumberOfPolygons() const;

  int GetNumberOfVertices(int polygon) const;
  void GetVertex(int polygon, int vertex, double xy[2]) const;
  void SetVertex(int polygon, int vertex, double v1, double v2);
  /// Inserts a vertex before index `vertex` (== count appends).
  void InsertVertex(int polygon, int vertex, double v1, double v2);
  void RemoveVertex(int polygon, int vertex);
  /// Scales a polygon about its vertex centroid (the paper's shrink/grow exploration).
  void ScalePolygon(int polygon, double factor);
  void TranslatePolygon(int polygon, double d1, double d2);

  void SetClosed(int polygon, bool closed);
  bool GetClosed(int polygon) const;
  void SetColor(int polygon, double r, double g, double b, double a);
  void GetColor(int polygon, double rgba[4]) const;

  /// Replaces everything from (polygon index, value1, value2) triplets. Polygon indices must be
  /// non-decreasing; gaps create no polygon. Closed flags/colours of existing indices are kept.
  /// Returns false (and changes nothing) when `count` is not a multiple of 3 or indices are bad.
  bool SetFromTriplets(const double* triplets, int count);

  /// Is the polygon usable for a surface? `reason` (may be null) receives why not.
  bool IsValid(int polygon, std::string* reason) const;
  bool IsValid(int polygon) const { return this->IsValid(polygon, nullptr); }
  /// Does any pair of non-adjacent boundary segments cross? O(n^2); for diagnostics and tests.
  bool IsSelfIntersecting(int polygon) const;

  /**
   * Text form, one polygon per block (lines starting with '#' are comments):
   * @code
   * polygon closed 0.9 0.3 0.2 1.0
   * 0.2 0.3
   * 0.5 0.3
   * 0.4 0.6
   * @endcode
   * The keyword after `polygon` is `closed` or `open`; RGBA follows. Returns false with a
   * message in `error` (may be null) on malformed text, leaving the set unchanged.
   */
  bool ReadFromString(const std::string& text, std::string* error = nullptr);
  std::string WriteToString() const;

  void DeepCopy(vtkFiberPolygonSet* other);

#ifndef __VTK_WRAP__
  /// Vertices as given, in data units.
  const std::vector<fibersurfaces::Point2>& GetVertices(int polygon) const;
  /// Vertices with consecutive duplicates (and a duplicated closing vertex) removed.
  std::vector<fibersurfaces::Point2> GetCleanVertices(int polygon) const;
  /// The flat (polygon index, value1, value2) form of all polygons.
  std::vector<double> GetTriplets() const;
#endif

protected:
  vtkFiberPolygonSet();
  ~vtkFiberPolygonSet() override;

private:
  vtkFiberPolygonSet(const vtkFiberPolygonSet&) = delete;
  void operator=(const vtkFiberPolygonSet&) = delete;

  bool CheckIndex(int polygon, const char* caller) const;

  struct vtkInternals;
  vtkInternals* Internals;
};

#endif
