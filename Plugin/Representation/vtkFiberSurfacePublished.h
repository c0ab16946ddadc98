// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberSurfacePublished
 * @brief Reads what a Fiber Surface representation draws where its data is.
 *
 * The representation publishes the arrays it draws, the global ranges and its default polygon
 * as information properties (FiberArray1Drawn ... FiberDefaultPolygon). ParaView reads the
 * information properties of a proxy that lives on the client too from the client's object,
 * which in client-server mode holds no data. This helper lives on the data server only
 * (proxy "misc", "FiberSurfacePublished", processes="dataserver"): give it the display
 * (SetRepresentation: a vtkPVCompositeRepresentation whose active representation is a
 * vtkFiberSurfaceRepresentation, or one itself) and its information properties come from the
 * data server's root, in builtin, client-server and MPI sessions alike. The GUI panel and the
 * pvpython helpers read through it.
 */
#ifndef vtkFiberSurfacePublished_h
#define vtkFiberSurfacePublished_h

#include "FiberSurfacesRepresentationModule.h" // for export macro
#include "vtkObject.h"
#include "vtkWeakPointer.h" // for vtkWeakPointer

class vtkFiberSurfaceRepresentation;

class FIBERSURFACESREPRESENTATION_EXPORT vtkFiberSurfacePublished : public vtkObject
{
public:
  static vtkFiberSurfacePublished* New();
  vtkTypeMacro(vtkFiberSurfacePublished, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The display (its composite representation) or the fiber representation itself.
  void SetRepresentation(vtkObject* representation);

  ///@{
  /// As vtkFiberSurfaceRepresentation's: empty, or NaN, when the display does not show a
  /// fiber surface (or has no data yet).
  const char* GetResolvedFiberArray1();
  const char* GetResolvedFiberArray2();
  double* GetFiberRanges() VTK_SIZEHINT(4);
  double* GetFiberDefaultPolygon() VTK_SIZEHINT(12);
  double* GetFiberNoDataCounts() VTK_SIZEHINT(2);
  ///@}

protected:
  vtkFiberSurfacePublished();
  ~vtkFiberSurfacePublished() override;

private:
  vtkFiberSurfacePublished(const vtkFiberSurfacePublished&) = delete;
  void operator=(const vtkFiberSurfacePublished&) = delete;

  vtkFiberSurfaceRepresentation* Fiber();

  vtkWeakPointer<vtkObject> Representation;
  double NoRanges[4];
  double NoPolygon[12];
  double NoCounts[2] = { 0.0, 0.0 };
};

#endif
