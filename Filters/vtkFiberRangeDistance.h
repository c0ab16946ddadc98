// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberRangeDistance
 * @brief The range-space distance of two fields to each control polygon, as point (or cell)
 * arrays: fiber surfaces as data, for ParaView's Contour, Threshold and Calculator.
 *
 * Input: any vtkDataSet, or a composite dataset of them, with two arrays of one association
 * (SetInputArrayToProcess 0 and 1; empty names: chosen by the rule of FiberFieldArrays.h).
 * Output: the input with one double array per polygon, "FiberDistance<p>" (p = 0, 1, ...), of
 * the same association. Each value is the distance of (f1, f2) to polygon p's boundary in the
 * normalised range space the renderer uses (each field mapped to [0, 1] over its finite range,
 * over every block and every MPI rank), so that the numbers of two blocks, two ranks and the
 * renderer agree:
 * - a closed polygon: the exact signed distance, negative inside (even-odd rule); its zero set
 *   is the fiber surface, so Contour at 0 extracts it and Threshold <= 0 keeps the region
 *   inside;
 * - an open polyline: the distance to the polyline, signed by the side of its nearest segment
 *   (fibersurfaces::Orient) where that nearest point lies inside the segment and positive
 *   where it is an end point. Its zero set is the polyline's fiber. Contour at 0 also draws a
 *   spurious wall where the sign jumps (at the fibers of the end points' normals, on the
 *   negative side): that wall is bounded by the end points' fibers, and the extraction filter
 *   trims it;
 * - NaN where a field is NaN or infinite (no data), and NaN for a polygon that cannot give a
 *   surface (fewer than 3 distinct vertices, zero area: reported once).
 *
 * The distances come from FiberRangeGeometry.h (the one implementation the SDF builder, the
 * tracer and the unit tests share), threaded with vtkSMPTools.
 */
#ifndef vtkFiberRangeDistance_h
#define vtkFiberRangeDistance_h

#include "FiberSurfacesFiltersModule.h" // for export macro
#include "vtkPassInputTypeAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string> // for std::string
#include <vector> // for std::vector

class vtkFiberPolygonSet;

class FIBERSURFACESFILTERS_EXPORT vtkFiberRangeDistance : public vtkPassInputTypeAlgorithm
{
public:
  static vtkFiberRangeDistance* New();
  vtkTypeMacro(vtkFiberRangeDistance, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The polygons, in data units of the two fields. Set directly, or through the ParaView
  /// properties below (FiberPolygons triplets and FiberPolygonClosed flags, the
  /// representation's), which replace the set's contents at the next update.
  void SetPolygons(vtkFiberPolygonSet* polygons);
  vtkFiberPolygonSet* GetPolygons();
  void ClearPolygonValues();
  void AddPolygonValue(double value);
  void ClearPolygonClosed();
  void AddPolygonClosed(int closed);
  ///@}

  ///@{
  /// Reduce the normalising ranges over the MPI ranks (default on, a collective on every
  /// rank). Off: this rank's own ranges, and no collective, for a caller that runs the filter
  /// on one rank alone (the representation's rendered data, gathered rank by rank).
  vtkSetMacro(ReduceOverRanks, bool);
  vtkGetMacro(ReduceOverRanks, bool);
  vtkBooleanMacro(ReduceOverRanks, bool);
  ///@}

  /// The name of polygon p's output array.
  static std::string ArrayName(int polygon);

  ///@{
  /// What the last update used: the two arrays' names and their finite ranges over every
  /// block and rank (the normalisation of the distances).
  const std::string& GetUsedArrayName(int field) const { return this->UsedArrayNames[field & 1]; }
  const double* GetUsedRange(int field) const { return this->UsedRanges[field & 1]; }
  ///@}

protected:
  vtkFiberRangeDistance();
  ~vtkFiberRangeDistance() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, on the preferred vtkSMPTools backend (FiberThreads.h).
  int RequestDataOnPreferredBackend(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);

private:
  vtkFiberRangeDistance(const vtkFiberRangeDistance&) = delete;
  void operator=(const vtkFiberRangeDistance&) = delete;

  vtkSmartPointer<vtkFiberPolygonSet> Polygons;
  bool UsePropertyValues = false; // FiberPolygons / FiberPolygonClosed were set
  bool ReduceOverRanks = true;
  std::vector<double> Triplets;
  std::vector<int> Closed;
  std::string WarnedPolygons; // the invalid-polygon message last given
  std::string UsedArrayNames[2];
  double UsedRanges[2][2] = { { 0.0, 0.0 }, { 0.0, 0.0 } };
};

#endif
