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
 * (polygon index, value1, value2) per vertex, vertices in order. SetFromProperties and
 * GetProperties are the one codec between the set and the representation's three properties
 * (FiberPolygons, FiberPolygonColors, FiberPolygonClosed): the representation, the editor
 * item, the panel and the pvpython helper (through the representation) all go through them,
 * so they agree on what a list means, what is refused, and the colours of polygons that have
 * none (GetDefaultColor).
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
  /// Returns its index. Colour defaults to GetDefaultColor(index).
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

  /// The colour of polygon `polygon` when none is given: a palette of NumberOfDefaultColors
  /// opaque colours, repeated (the first is the blue of the Revolution preset).
  static void GetDefaultColor(int polygon, double rgba[4]);
  static constexpr int NumberOfDefaultColors = 4;
#ifndef __VTK_WRAP__
  /**
   * Replaces everything from the representation's three properties: `triplets` (polygon
   * index, value1, value2 per vertex), `colors` (RGBA per polygon), `closed` (1/0 per
   * polygon). A malformed triplet list is refused: false, the set unchanged, and `error` (may
   * be null) names the property and the fault (a length that is not a multiple of 3, an index
   * that is not a whole number in [0, 1e6] or goes down, a value that is NaN or infinite).
   * Colours and flags that do not cover every polygon (or a colour list whose length is not
   * a multiple of 4) leave the others at GetDefaultColor and closed, with one sentence per
   * mismatch in `warnings` (may be null); so do gaps in the polygon indices (which create no
   * polygon). Whether each polygon can give a surface is IsValid's matter, not refused here.
   */
  bool SetFromProperties(const std::vector<double>& triplets, const std::vector<double>& colors,
    const std::vector<int>& closed, std::string* error = nullptr,
    std::vector<std::string>* warnings = nullptr);
  /// The three properties of the set (one colour and one flag per polygon).
  void GetProperties(
    std::vector<double>& triplets, std::vector<double>& colors, std::vector<int>& closed) const;
  /// What SetFromProperties would refuse in `triplets` (count numbers), or empty.
  static std::string CheckTriplets(const double* triplets, std::size_t count);
#endif

  /// Is the polygon usable for a surface? `reason` (may be null) receives why not.
  bool IsValid(int polygon, std::string* reason) const;
  bool IsValid(int polygon) const
  {
    return this->IsValid(polygon, nullptr);
  }
  /// Does the polygon's boundary (its clean vertices' segments) touch the box
  /// [range1[0], range1[1]] x [range2[0], range2[1]]? A polygon whose boundary misses the
  /// fields' ranges (one lying entirely outside them, or one enclosing them) draws nothing.
  bool BoundaryMeetsBox(int polygon, const double range1[2], const double range2[2]) const;
#ifndef __VTK_WRAP__
  /// Why a polygon draws nothing on fields of these ranges, as a phrase to put after
  /// "polygon N ": "lies entirely outside the fields' ranges (NAME1 in [a, b], NAME2 in
  /// [c, d])" or "encloses the fields' whole ranges (...)"; empty when its boundary meets the
  /// box (BoundaryMeetsBox). The representation and the main program warn with it.
  std::string DescribeMissedRanges(int polygon, const double range1[2], const double range2[2],
    const std::string& name1, const std::string& name2) const;
#endif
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
