// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberSurfaceExtract
 * @brief The fiber surfaces as a mesh, with their areas and the volumes inside closed
 * polygons: what extraction tools give, for saving, measuring and further filtering.
 *
 * Input: as vtkFiberRangeDistance (any vtkDataSet or composite, two point or cell arrays, the
 * polygons in data units). For each polygon p the zero set of its range distance
 * (vtkFiberRangeDistance, FiberDistance<p>) is contoured, block by block: with flying edges
 * on images (normals from the distance's gradient), with vtkContourFilter elsewhere (cell
 * arrays are first averaged to the points). Output: one vtkPolyData of triangles with
 * - cell data PolygonId (p);
 * - point data Normals, the two fields and the distances, interpolated at the vertices;
 * - field data SurfaceArea (one value per polygon, world units squared) and EnclosedVolume
 *   (per polygon: the volume of the region where the distance is at most 0, from a clip of
 *   the same interpolant; NaN for open polylines), each summed over blocks and MPI ranks.
 *
 * Output port 1 (with ExtractRegions on): the region inside each closed polygon, the cells of
 * that clip (where the distance is at most 0) as one vtkUnstructuredGrid with the PolygonId
 * cell array; its cells' volumes add up to EnclosedVolume. Empty otherwise.
 *
 * An open polyline's mesh is the zero set of its signed side function less the wall where
 * that function jumps sign (vtkFiberRangeDistance says where): triangles whose vertices all
 * map, through the fields interpolated there, farther from the polyline in range space than
 * the triangle's own range-space extent are dropped. What remains is the polyline's fiber,
 * as the ray caster draws it, ending at the end points' fibers.
 */
#ifndef vtkFiberSurfaceExtract_h
#define vtkFiberSurfaceExtract_h

#include "FiberSurfacesFiltersModule.h" // for export macro
#include "vtkNew.h"                     // for vtkNew
#include "vtkPolyDataAlgorithm.h"

class vtkFiberPolygonSet;
class vtkFiberRangeDistance;
class vtkUnstructuredGrid;

class FIBERSURFACESFILTERS_EXPORT vtkFiberSurfaceExtract : public vtkPolyDataAlgorithm
{
public:
  static vtkFiberSurfaceExtract* New();
  vtkTypeMacro(vtkFiberSurfaceExtract, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The polygons, as vtkFiberRangeDistance's (set directly or through the ParaView
  /// properties FiberPolygons and FiberPolygonClosed).
  void SetPolygons(vtkFiberPolygonSet* polygons);
  vtkFiberPolygonSet* GetPolygons();
  void ClearPolygonValues();
  void AddPolygonValue(double value);
  void ClearPolygonClosed();
  void AddPolygonClosed(int closed);
  ///@}

  ///@{
  /// Compute EnclosedVolume (a clip per closed polygon and block; default on).
  vtkSetMacro(ComputeVolumes, bool);
  vtkGetMacro(ComputeVolumes, bool);
  vtkBooleanMacro(ComputeVolumes, bool);
  ///@}

  ///@{
  /// Put the region inside each closed polygon on output port 1 (default off: the clip's
  /// cells can outnumber the mesh's by far).
  vtkSetMacro(ExtractRegions, bool);
  vtkGetMacro(ExtractRegions, bool);
  vtkBooleanMacro(ExtractRegions, bool);
  ///@}

  ///@{
  /// Reduce over the MPI ranks (default on): the distances' normalising ranges and the
  /// measures, collectives on every rank. Off: this rank's data alone, with no collective.
  void SetReduceOverRanks(bool reduce);
  bool GetReduceOverRanks();
  ///@}

  /// Output port 1: the regions (see ExtractRegions).
  vtkUnstructuredGrid* GetRegions();

protected:
  vtkFiberSurfaceExtract();
  ~vtkFiberSurfaceExtract() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, on the preferred vtkSMPTools backend (FiberThreads.h).
  int RequestDataOnPreferredBackend(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  vtkMTimeType GetMTime() override;

private:
  vtkFiberSurfaceExtract(const vtkFiberSurfaceExtract&) = delete;
  void operator=(const vtkFiberSurfaceExtract&) = delete;

  vtkNew<vtkFiberRangeDistance> Distance;
  bool ComputeVolumes = true;
  bool ExtractRegions = false;
};

#endif
