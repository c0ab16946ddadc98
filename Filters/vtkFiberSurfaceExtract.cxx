// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceExtract.h"

#include "FiberThreads.h"

#include "FiberFieldArrays.h"
#include "FiberRangeGeometry.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberRangeDistance.h"

#include "vtkAppendFilter.h"
#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellDataToPointData.h"
#include "vtkCellSizeFilter.h"
#include "vtkCompositeDataSet.h"
#include "vtkContourFilter.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMassProperties.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkTableBasedClipDataSet.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkFiberSurfaceExtract);

namespace
{
/// Keeps the triangles (mesh's polys: flying edges, or the triangle filter on vtkContourFilter's
/// output) for which keep(count, ids) holds, with their cell data.
template <typename Keep>
void KeepTriangles(vtkPolyData* mesh, Keep keep)
{
  vtkCellArray* triangles = mesh->GetPolys();
  vtkNew<vtkCellArray> kept;
  vtkNew<vtkCellData> keptData;
  keptData->CopyAllocate(mesh->GetCellData());
  const vtkIdType cells = triangles->GetNumberOfCells();
  for (vtkIdType c = 0; c < cells; ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    triangles->GetCellAtId(c, count, ids);
    if (keep(count, ids))
    {
      keptData->CopyData(mesh->GetCellData(), c, kept->InsertNextCell(count, ids));
    }
  }
  if (kept->GetNumberOfCells() < cells)
  {
    mesh->SetPolys(kept);
    mesh->GetCellData()->ShallowCopy(keptData);
  }
}

/// Drops the triangles with a vertex at a non-finite position: the contour of an edge with a
/// NaN end (no data) interpolates to NaN. No surface passes where a field has no value, as
/// in the renderer.
void DropTrianglesWithoutData(vtkPolyData* mesh)
{
  KeepTriangles(mesh, [mesh](vtkIdType count, const vtkIdType* ids) {
    for (vtkIdType a = 0; a < count; ++a)
    {
      double x[3];
      mesh->GetPoint(ids[a], x);
      if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
      {
        return false;
      }
    }
    return true;
  });
}

/// Removes the points no triangle uses (left by the two trims above), keeping the order of
/// the others.
void RemoveUnusedPoints(vtkPolyData* mesh)
{
  const vtkIdType points = mesh->GetNumberOfPoints();
  std::vector<vtkIdType> map(points, -1);
  vtkCellArray* triangles = mesh->GetPolys();
  vtkIdType count;
  const vtkIdType* ids;
  for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c)
  {
    triangles->GetCellAtId(c, count, ids);
    for (vtkIdType a = 0; a < count; ++a)
    {
      map[ids[a]] = 0;
    }
  }
  vtkIdType used = 0;
  for (vtkIdType& m : map)
  {
    m = m < 0 ? -1 : used++;
  }
  if (used == points)
  {
    return;
  }
  vtkNew<vtkPoints> kept;
  kept->SetDataType(mesh->GetPoints()->GetDataType());
  kept->SetNumberOfPoints(used);
  vtkNew<vtkPointData> keptData;
  keptData->CopyAllocate(mesh->GetPointData(), used);
  for (vtkIdType i = 0; i < points; ++i)
  {
    if (map[i] >= 0)
    {
      kept->SetPoint(map[i], mesh->GetPoint(i));
      keptData->CopyData(mesh->GetPointData(), i, map[i]);
    }
  }
  vtkNew<vtkCellArray> remapped;
  std::vector<vtkIdType> cell;
  for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c)
  {
    triangles->GetCellAtId(c, count, ids);
    cell.assign(ids, ids + count);
    for (vtkIdType& id : cell)
    {
      id = map[id];
    }
    remapped->InsertNextCell(count, cell.data());
  }
  mesh->SetPoints(kept);
  mesh->GetPointData()->ShallowCopy(keptData);
  mesh->SetPolys(remapped);
}

/// `data` with its point array `name` copied and NaN replaced by 1 (outside every polygon:
/// normalised distances are below sqrt(2)), for the clip behind the enclosed volume, which
/// would interpolate NaN positions; the data itself when it has no NaN.
vtkSmartPointer<vtkDataSet> NaNAsOutside(vtkDataSet* data, const std::string& name)
{
  vtkDataArray* distance = data->GetPointData()->GetArray(name.c_str());
  bool any = false;
  for (vtkIdType i = 0; distance && i < distance->GetNumberOfTuples() && !any; ++i)
  {
    any = std::isnan(distance->GetComponent(i, 0));
  }
  if (!any)
  {
    return data;
  }
  vtkNew<vtkDoubleArray> clean;
  clean->DeepCopy(distance);
  clean->SetName(name.c_str());
  for (vtkIdType i = 0; i < clean->GetNumberOfTuples(); ++i)
  {
    if (std::isnan(clean->GetValue(i)))
    {
      clean->SetValue(i, 1.0);
    }
  }
  vtkSmartPointer<vtkDataSet> copy;
  copy.TakeReference(data->NewInstance());
  copy->ShallowCopy(data);
  copy->GetPointData()->AddArray(clean);
  return copy;
}

/**
 * Removes from an open polyline's mesh the wall where its side function jumps sign (see
 * vtkFiberRangeDistance). A vertex of the true fiber maps, through the fields interpolated
 * there, onto the polyline (its range distance u is 0 up to the interpolation's error, which
 * is below the range-space size of the triangle it belongs to); a vertex of the wall maps to
 * the distance of the jump, which grows away from the end points' fibers. A triangle is
 * dropped when a vertex lies farther from the polyline than half the triangle's own
 * range-space extent. The wall goes, and with it the triangles that straddle an end point's
 * fiber: the mesh stops under a voxel short of it (a first-order loss of area, as at the
 * corners of closed polygons).
 */
void TrimOpenPolylineWall(vtkPolyData* mesh, const std::string& name1, const std::string& name2,
  const fibersurfaces::FiberRangeMap& map, const std::vector<fibersurfaces::Point2>& polyline)
{
  vtkDataArray* f1 = mesh->GetPointData()->GetArray(name1.c_str());
  vtkDataArray* f2 = mesh->GetPointData()->GetArray(name2.c_str());
  if (!f1 || !f2 || polyline.size() < 2)
  {
    return;
  }
  const vtkIdType points = mesh->GetNumberOfPoints();
  std::vector<fibersurfaces::Point2> u(points);
  std::vector<double> distance(points);
  for (vtkIdType i = 0; i < points; ++i)
  {
    u[i] = map.Normalise({ f1->GetComponent(i, 0), f2->GetComponent(i, 0) });
    distance[i] = fibersurfaces::BoundaryDistance(polyline, false, u[i]);
  }
  KeepTriangles(mesh, [&](vtkIdType count, const vtkIdType* ids) {
    double extent = 0.0, farthest = 0.0;
    for (vtkIdType a = 0; a < count; ++a)
    {
      farthest = std::max(farthest, distance[ids[a]]);
      for (vtkIdType b = a + 1; b < count; ++b)
      {
        extent =
          std::max(extent, std::hypot(u[ids[a]][0] - u[ids[b]][0], u[ids[a]][1] - u[ids[b]][1]));
      }
    }
    return farthest <= 0.5 * extent;
  });
}
}

vtkFiberSurfaceExtract::vtkFiberSurfaceExtract()
{
  this->SetNumberOfOutputPorts(2);
}
vtkFiberSurfaceExtract::~vtkFiberSurfaceExtract() = default;

void vtkFiberSurfaceExtract::SetPolygons(vtkFiberPolygonSet* polygons)
{
  this->Distance->SetPolygons(polygons);
  this->Modified();
}

vtkFiberPolygonSet* vtkFiberSurfaceExtract::GetPolygons()
{
  return this->Distance->GetPolygons();
}

void vtkFiberSurfaceExtract::SetReduceOverRanks(bool reduce)
{
  this->Distance->SetReduceOverRanks(reduce);
}

bool vtkFiberSurfaceExtract::GetReduceOverRanks()
{
  return this->Distance->GetReduceOverRanks();
}

void vtkFiberSurfaceExtract::ClearPolygonValues()
{
  this->Distance->ClearPolygonValues();
}

void vtkFiberSurfaceExtract::AddPolygonValue(double value)
{
  this->Distance->AddPolygonValue(value);
}

void vtkFiberSurfaceExtract::ClearPolygonClosed()
{
  this->Distance->ClearPolygonClosed();
}

void vtkFiberSurfaceExtract::AddPolygonClosed(int closed)
{
  this->Distance->AddPolygonClosed(closed);
}

vtkMTimeType vtkFiberSurfaceExtract::GetMTime()
{
  // The polygons and their properties live on the inner distance filter.
  return std::max({ this->Superclass::GetMTime(), this->Distance->GetMTime(),
    this->Distance->GetPolygons()->GetMTime() });
}

int vtkFiberSurfaceExtract::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

int vtkFiberSurfaceExtract::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkUnstructuredGrid");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

vtkUnstructuredGrid* vtkFiberSurfaceExtract::GetRegions()
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkFiberSurfaceExtract::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Threads for this pass without changing the process's vtkSMPTools backend.
  return fibersurfaces::OnPreferredSMPBackend(
    [&] { return this->RequestDataOnPreferredBackend(request, inputVector, outputVector); });
}

int vtkFiberSurfaceExtract::RequestDataOnPreferredBackend(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkUnstructuredGrid* regions = vtkUnstructuredGrid::GetData(outputVector, 1);
  if (!input || !output || !regions)
  {
    return 0;
  }
  // The distances (with the arrays selected on this filter), then a contour per polygon and
  // block. The inner filter reports bad input itself; its collective runs on every rank.
  for (int c = 0; c < 2; ++c)
  {
    vtkInformation* info = this->GetInputArrayInformation(c);
    const char* name =
      info && info->Has(vtkDataObject::FIELD_NAME()) ? info->Get(vtkDataObject::FIELD_NAME()) : "";
    const int association = info && info->Has(vtkDataObject::FIELD_ASSOCIATION())
      ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
      : vtkDataObject::FIELD_ASSOCIATION_POINTS;
    this->Distance->SetInputArrayToProcess(c, 0, 0, association, name);
  }
  this->Distance->SetInputDataObject(input);
  this->Distance->Update();
  vtkDataObject* distances = this->Distance->GetOutputDataObject(0);
  const int count = this->Distance->GetPolygons()->GetNumberOfPolygons();
  std::vector<double> area(count, 0.0), volume(count, 0.0);
  const auto map = fibersurfaces::FiberRangeMap::FromDataRange(
    this->Distance->GetUsedRange(0), this->Distance->GetUsedRange(1));
  std::vector<std::vector<fibersurfaces::Point2>> polylines(count);
  for (int p = 0; p < count; ++p)
  {
    if (!this->Distance->GetPolygons()->GetClosed(p))
    {
      for (const fibersurfaces::Point2& v : this->Distance->GetPolygons()->GetCleanVertices(p))
      {
        polylines[p].push_back(map.Normalise(v));
      }
    }
  }
  vtkNew<vtkAppendPolyData> append;
  vtkNew<vtkAppendFilter> appendRegions;
  int pieces = 0, regionPieces = 0;
  for (const fibersurfaces::FieldBlock& block : fibersurfaces::CollectFieldBlocks(distances))
  {
    auto data = vtkDataSet::SafeDownCast(block.Data);
    if (!data || data->GetNumberOfCells() == 0 ||
      !(data->GetPointData()->GetArray(vtkFiberRangeDistance::ArrayName(0).c_str()) ||
        data->GetCellData()->GetArray(vtkFiberRangeDistance::ArrayName(0).c_str())))
    {
      continue; // skipped (and named) by the distance filter
    }
    vtkSmartPointer<vtkDataSet> points = data;
    if (!data->GetPointData()->GetArray(vtkFiberRangeDistance::ArrayName(0).c_str()))
    {
      vtkNew<vtkCellDataToPointData> average;
      average->SetInputData(data);
      average->PassCellDataOff();
      average->Update();
      points = vtkDataSet::SafeDownCast(average->GetOutput());
    }
    auto image = vtkImageData::SafeDownCast(points);
    for (int p = 0; p < count; ++p)
    {
      const std::string name = vtkFiberRangeDistance::ArrayName(p);
      vtkSmartPointer<vtkPolyData> mesh;
      if (image)
      {
        vtkNew<vtkFlyingEdges3D> edges;
        edges->SetInputData(image);
        edges->SetInputArrayToProcess(
          0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name.c_str());
        edges->SetValue(0, 0.0);
        edges->ComputeNormalsOn();
        edges->ComputeScalarsOff();
        edges->InterpolateAttributesOn();
        edges->Update();
        mesh = edges->GetOutput();
      }
      else
      {
        vtkNew<vtkContourFilter> contour;
        contour->SetInputData(points);
        contour->SetInputArrayToProcess(
          0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name.c_str());
        contour->SetValue(0, 0.0);
        contour->ComputeScalarsOff();
        vtkNew<vtkTriangleFilter> triangles;
        triangles->SetInputConnection(contour->GetOutputPort());
        vtkNew<vtkPolyDataNormals> normals;
        normals->SetInputConnection(triangles->GetOutputPort());
        normals->SplittingOff();
        normals->ConsistencyOn();
        normals->Update();
        mesh = normals->GetOutput();
      }
      // The mesh is the output of a contour filter made for this polygon alone: trimmed in
      // place.
      if (mesh->GetNumberOfCells() > 0)
      {
        DropTrianglesWithoutData(mesh);
        if (!this->Distance->GetPolygons()->GetClosed(p))
        {
          TrimOpenPolylineWall(mesh, this->Distance->GetUsedArrayName(0),
            this->Distance->GetUsedArrayName(1), map, polylines[p]);
        }
        RemoveUnusedPoints(mesh);
      }
      if (mesh->GetNumberOfCells() > 0)
      {
        vtkNew<vtkMassProperties> mass;
        mass->SetInputData(mesh);
        mass->Update();
        area[p] += mass->GetSurfaceArea();
        vtkNew<vtkIntArray> id;
        id->SetName("PolygonId");
        id->SetNumberOfTuples(mesh->GetNumberOfCells());
        id->FillValue(p);
        vtkNew<vtkPolyData> copy;
        copy->ShallowCopy(mesh);
        copy->GetCellData()->AddArray(id);
        append->AddInputData(copy);
        ++pieces;
      }
      if ((this->ComputeVolumes || this->ExtractRegions) &&
        this->Distance->GetPolygons()->GetClosed(p))
      {
        vtkNew<vtkTableBasedClipDataSet> clip;
        clip->SetInputData(NaNAsOutside(points, name));
        clip->SetInputArrayToProcess(
          0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name.c_str());
        clip->SetValue(0.0);
        clip->InsideOutOn(); // keeps distance <= 0: the inside
        vtkNew<vtkCellSizeFilter> sizes;
        sizes->SetInputConnection(clip->GetOutputPort());
        sizes->ComputeVertexCountOff();
        sizes->ComputeLengthOff();
        sizes->ComputeAreaOff();
        sizes->ComputeVolumeOn();
        sizes->ComputeSumOff();
        sizes->Update();
        auto region = vtkDataSet::SafeDownCast(sizes->GetOutput());
        if (region && region->GetNumberOfCells() > 0)
        {
          if (vtkDataArray* cellVolumes = region->GetCellData()->GetArray("Volume"))
          {
            for (vtkIdType i = 0; i < cellVolumes->GetNumberOfTuples(); ++i)
            {
              volume[p] += std::max(0.0, cellVolumes->GetComponent(i, 0));
            }
          }
          if (this->ExtractRegions)
          {
            vtkNew<vtkIntArray> id;
            id->SetName("PolygonId");
            id->SetNumberOfTuples(region->GetNumberOfCells());
            id->FillValue(p);
            vtkSmartPointer<vtkDataSet> copy;
            copy.TakeReference(region->NewInstance());
            copy->ShallowCopy(region);
            copy->GetCellData()->AddArray(id);
            appendRegions->AddInputData(copy);
            ++regionPieces;
          }
        }
      }
    }
  }
  if (pieces > 0)
  {
    append->Update();
    output->ShallowCopy(append->GetOutput());
  }
  if (regionPieces > 0)
  {
    appendRegions->Update();
    regions->ShallowCopy(appendRegions->GetOutput());
  }
  // Sums over the ranks (on every rank, data or not).
  vtkMultiProcessController* controller =
    this->GetReduceOverRanks() ? vtkMultiProcessController::GetGlobalController() : nullptr;
  if (controller)
  {
    if (controller->GetNumberOfProcesses() > 1 && count > 0)
    {
      std::vector<double> local(area), total(count);
      controller->AllReduce(local.data(), total.data(), count, vtkCommunicator::SUM_OP);
      area = total;
      local = volume;
      controller->AllReduce(local.data(), total.data(), count, vtkCommunicator::SUM_OP);
      volume = total;
    }
  }
  vtkNew<vtkDoubleArray> areas, volumes;
  areas->SetName("SurfaceArea");
  volumes->SetName("EnclosedVolume");
  for (int p = 0; p < count; ++p)
  {
    const bool closed = this->Distance->GetPolygons()->GetClosed(p);
    areas->InsertNextValue(area[p]);
    volumes->InsertNextValue(
      closed && this->ComputeVolumes ? volume[p] : std::numeric_limits<double>::quiet_NaN());
  }
  output->GetFieldData()->AddArray(areas);
  output->GetFieldData()->AddArray(volumes);
  return 1;
}

void vtkFiberSurfaceExtract::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeVolumes: " << this->ComputeVolumes << "\n";
  os << indent << "ExtractRegions: " << this->ExtractRegions << "\n";
  os << indent << "ReduceOverRanks: " << this->GetReduceOverRanks() << "\n";
  os << indent << "Polygons: " << this->Distance->GetPolygons()->GetNumberOfPolygons() << "\n";
}
