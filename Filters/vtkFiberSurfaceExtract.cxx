// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceExtract.h"

#include "FiberFieldArrays.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberRangeDistance.h"

#include "vtkAppendFilter.h"
#include "vtkAppendPolyData.h"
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
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkTableBasedClipDataSet.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkFiberSurfaceExtract);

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
        clip->SetInputData(points);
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
  if (vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController())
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
  os << indent << "Polygons: " << this->Distance->GetPolygons()->GetNumberOfPolygons() << "\n";
}
