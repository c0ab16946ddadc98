// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberFieldPair
 * @brief Packs two scalar point arrays into one normalised 2-component float32 array.
 *
 * The GPU samples both fields from one RG32F texture, so they are packed as
 * (u1, u2) = ((f1 - min1) / width1, (f2 - min2) / width2) in [0, 1], computed in double and
 * rounded once to float. Subtracting the minimum first is what keeps data such as
 * 1e6 + 1e-3 * noise resolvable: float32 of the raw values would keep only ~0.06 of it.
 *
 * Ranges are the finite min/max of each array (fibersurfaces::ComputeFiniteRange, the rule of
 * FiberFieldArrays.h), or the ranges given with SetRange1/SetRange2
 * (UseCustomRanges; pass the GLOBAL range across MPI ranks so that blocks agree). The map is
 * FiberRangeMap::FromDataRange: a constant field (zero width) is widened by max(|v|,1)*1e-6 on
 * each side, so its values pack to 0.5 and a warning says so.
 *
 * Non-finite values (NaN, +-inf) are excluded from the ranges, counted, reported in a
 * warning, and packed as NonFiniteValue (default NaN, "no data"). NaN rather than a value
 * outside [0, 1] because interpolation spreads it: every sample whose filter touches a
 * no-data point is NaN, so the mapper treats it as no data, as the reference tracer does,
 * instead of seeing values interpolated towards a marker (which drew false surfaces along the
 * border of no-data regions). Macrocell ranges and speed bounds ignore NaN. Inputs must be
 * single-component arrays with the same number of tuples; anything else is an error and Update()
 * returns false.
 */
#ifndef vtkFiberFieldPair_h
#define vtkFiberFieldPair_h

#include "FiberSurfacesFiltersModule.h" // for export macro
#include "vtkObject.h"

#include <limits>            // for std::numeric_limits
#include "vtkSmartPointer.h" // for vtkSmartPointer

class vtkDataArray;
class vtkFloatArray;

class FIBERSURFACESFILTERS_EXPORT vtkFiberFieldPair : public vtkObject
{
public:
  static vtkFiberFieldPair* New();
  vtkTypeMacro(vtkFiberFieldPair, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetField1(vtkDataArray* array);
  void SetField2(vtkDataArray* array);
  vtkDataArray* GetField1();
  vtkDataArray* GetField2();

  ///@{
  /// Use Range1/Range2 instead of the arrays' own finite ranges (default off).
  vtkSetMacro(UseCustomRanges, bool);
  vtkGetMacro(UseCustomRanges, bool);
  vtkBooleanMacro(UseCustomRanges, bool);
  vtkSetVector2Macro(Range1, double);
  vtkGetVector2Macro(Range1, double);
  vtkSetVector2Macro(Range2, double);
  vtkGetVector2Macro(Range2, double);
  ///@}

  ///@{
  /// Packed value for NaN/inf samples (default NaN, "no data").
  vtkSetMacro(NonFiniteValue, float);
  vtkGetMacro(NonFiniteValue, float);
  /// Warn about the values without data at each pack (default on). Off where a caller
  /// reports them itself: the Fiber Surface representation counts each point of a split
  /// volume once over all pieces, where a piece's pack sees its ghost points too.
  vtkSetMacro(ReportNonFinite, bool);
  vtkGetMacro(ReportNonFinite, bool);
  ///@}

  /// Packs the arrays if anything changed (between a StartEvent and an EndEvent, so that a
  /// caller can report the pass). Returns false (with an error) on bad input.
  bool Update();

  /// The packed array, "FiberFieldPair", 2 components; null until a successful Update().
  vtkFloatArray* GetOutput();

  /// Data ranges used for the map (finite min/max or the custom ones), before widening.
  vtkGetVector2Macro(UsedRange1, double);
  vtkGetVector2Macro(UsedRange2, double);
  /// Number of non-finite values found in each field at the last Update().
  vtkGetMacro(NumberOfNonFinite1, vtkIdType);
  vtkGetMacro(NumberOfNonFinite2, vtkIdType);

protected:
  vtkFiberFieldPair();
  ~vtkFiberFieldPair() override;

private:
  vtkFiberFieldPair(const vtkFiberFieldPair&) = delete;
  void operator=(const vtkFiberFieldPair&) = delete;

  vtkSmartPointer<vtkDataArray> Field1;
  vtkSmartPointer<vtkDataArray> Field2;
  vtkSmartPointer<vtkFloatArray> Output;
  bool UseCustomRanges = false;
  double Range1[2] = { 0.0, 1.0 };
  double Range2[2] = { 0.0, 1.0 };
  double UsedRange1[2] = { 0.0, 1.0 };
  double UsedRange2[2] = { 0.0, 1.0 };
  float NonFiniteValue = std::numeric_limits<float>::quiet_NaN();
  bool ReportNonFinite = true;
  vtkIdType NumberOfNonFinite1 = 0;
  vtkIdType NumberOfNonFinite2 = 0;
  vtkMTimeType PackTime = 0;
};

#endif
