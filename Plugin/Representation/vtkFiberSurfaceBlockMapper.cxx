// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceBlockMapper.h"

#include "vtkCamera.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <algorithm>
#include <numeric>
#include <string>

vtkStandardNewMacro(vtkFiberSurfaceBlockMapper);

vtkFiberSurfaceBlockMapper::vtkFiberSurfaceBlockMapper() = default;
vtkFiberSurfaceBlockMapper::~vtkFiberSurfaceBlockMapper() = default;

void vtkFiberSurfaceBlockMapper::SetPrototype(vtkFiberSurfaceVolumeMapper* prototype)
{
  this->Prototype = prototype; // not Modified: the prototype is read at each render
}

vtkFiberSurfaceVolumeMapper* vtkFiberSurfaceBlockMapper::GetPrototype()
{
  return this->Prototype;
}

vtkFiberSurfaceVolumeMapper* vtkFiberSurfaceBlockMapper::GetBlockMapper(int block)
{
  return block >= 0 && block < this->GetNumberOfBlockMappers() ? this->Mappers[block].Get()
                                                                : nullptr;
}

void vtkFiberSurfaceBlockMapper::UpdateBlockMappers()
{
  std::vector<vtkImageData*> blocks;
  if (auto tree = vtkDataObjectTree::SafeDownCast(this->GetInputDataObject(0, 0)))
  {
    vtkSmartPointer<vtkDataObjectTreeIterator> it;
    it.TakeReference(tree->NewTreeIterator());
    it->VisitOnlyLeavesOn();
    it->TraverseSubTreeOn();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      auto image = vtkImageData::SafeDownCast(it->GetCurrentDataObject());
      if (image && image->GetNumberOfPoints() > 0)
      {
        blocks.push_back(image);
      }
    }
  }
  if (blocks.size() < this->Mappers.size())
  {
    this->Mappers.resize(blocks.size());
  }
  while (this->Mappers.size() < blocks.size())
  {
    this->Mappers.push_back(vtkSmartPointer<vtkFiberSurfaceVolumeMapper>::New());
  }
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    // A new block object only: SetInputData modifies the mapper (a shader rebuild).
    if (this->Mappers[b]->GetInputDataObject(0, 0) != blocks[b])
    {
      this->Mappers[b]->SetInputData(blocks[b]);
    }
  }
  this->Blocks = blocks;
}

void vtkFiberSurfaceBlockMapper::CopySettings(vtkFiberSurfaceVolumeMapper* mapper)
{
  vtkFiberSurfaceVolumeMapper* from = this->Prototype;
  mapper->SetFiberArray1(from->GetFiberArray1());
  mapper->SetFiberArray2(from->GetFiberArray2());
  mapper->SetUseCustomRanges(from->GetUseCustomRanges());
  double range[2];
  from->GetRange1(range);
  mapper->SetRange1(range[0], range[1]);
  from->GetRange2(range);
  mapper->SetRange2(range[0], range[1]);
  mapper->SetPolygons(from->GetPolygons());
  mapper->SetSegmentSize(from->GetSegmentSize());
  mapper->SetRefinementIterations(from->GetRefinementIterations());
  mapper->SetSkipEmptySpace(from->GetSkipEmptySpace());
  mapper->SetGuaranteedHits(from->GetGuaranteedHits());
  mapper->SetMinimumStep(from->GetMinimumStep());
  mapper->SetInterpolation(from->GetInterpolation());
  mapper->SetManualTrilinear(from->GetManualTrilinear());
  mapper->SetExactDistance(from->GetExactDistance());
  mapper->SetMacrocellSize(from->GetMacrocellSize());
  mapper->SetBackend(from->GetBackend());
  mapper->SetInteractiveSubsampling(from->GetInteractiveSubsampling());
  mapper->SetInteractiveSubsamplingFactor(from->GetInteractiveSubsamplingFactor());
  if (std::string(mapper->GetColorArray()) != from->GetColorArray())
  {
    mapper->SetColorArray(from->GetColorArray());
  }
  if (mapper->GetColorLookupTable() != from->GetColorLookupTable())
  {
    mapper->SetColorLookupTable(from->GetColorLookupTable());
  }
  if (mapper->GetDistanceFieldResolution() != from->GetDistanceFieldResolution())
  {
    mapper->SetDistanceFieldResolution(from->GetDistanceFieldResolution());
  }
  if (mapper->GetCropping() != from->GetCropping())
  {
    mapper->SetCropping(from->GetCropping());
  }
  if (from->GetCropping())
  {
    mapper->SetCroppingRegionPlanes(from->GetCroppingRegionPlanes());
    mapper->SetCroppingRegionFlags(from->GetCroppingRegionFlags());
  }
}

void vtkFiberSurfaceBlockMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  if (!this->Prototype)
  {
    vtkErrorMacro(<< "No prototype mapper: nothing to copy the fiber settings from.");
    return;
  }
  if (vtkAlgorithm* producer = this->GetInputAlgorithm())
  {
    producer->Update();
  }
  this->UpdateBlockMappers();
  // Back to front by the distance of each block's centre (world coordinates) from the camera,
  // along the view direction for a parallel projection.
  vtkCamera* camera = ren->GetActiveCamera();
  double eye[3], direction[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(direction);
  const bool parallel = camera->GetParallelProjection() != 0;
  std::vector<double> depth(this->Blocks.size());
  for (std::size_t b = 0; b < this->Blocks.size(); ++b)
  {
    double bounds[6];
    this->Blocks[b]->GetBounds(bounds);
    const double centre[4] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]), 1.0 };
    double world[4];
    vol->GetMatrix()->MultiplyPoint(centre, world);
    const double d[3] = { world[0] - eye[0], world[1] - eye[1], world[2] - eye[2] };
    depth[b] = parallel ? d[0] * direction[0] + d[1] * direction[1] + d[2] * direction[2]
                        : d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  }
  std::vector<std::size_t> order(this->Blocks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
  for (std::size_t b : order)
  {
    this->CopySettings(this->Mappers[b]);
    this->Mappers[b]->Render(ren, vol);
  }
}

void vtkFiberSurfaceBlockMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& mapper : this->Mappers)
  {
    mapper->ReleaseGraphicsResources(window);
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkFiberSurfaceBlockMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Prototype: " << this->Prototype.Get() << "\n";
  os << indent << "NumberOfBlockMappers: " << this->Mappers.size() << "\n";
}
