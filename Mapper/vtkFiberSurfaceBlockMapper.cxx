// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceBlockMapper.h"

#include "FiberFieldArrays.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

namespace
{
/**
 * The ghost cells of the merged image (`whole`, point extent; `extents`, the blocks' in the
 * same frame): a cell is a ghost unless some block holds it and does not mark it
 * DUPLICATECELL. No array when no block has ghost cells. False when the owned cells do not
 * form a box (the merged image's owned box would take in cells no block owns).
 */
bool MergeGhostCells(const std::vector<vtkImageData*>& blocks,
  const std::vector<std::array<int, 6>>& extents, const int whole[6], vtkImageData* merged)
{
  if (std::none_of(blocks.begin(), blocks.end(), fibersurfaces::GhostCellArray))
  {
    return true;
  }
  const vtkIdType cx = whole[1] - whole[0], cy = whole[3] - whole[2], cz = whole[5] - whole[4];
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(cx * cy * cz);
  ghosts->FillValue(vtkDataSetAttributes::DUPLICATECELL);
  unsigned char* to = ghosts->GetPointer(0);
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    const auto& e = extents[b];
    vtkUnsignedCharArray* blockGhosts = fibersurfaces::GhostCellArray(blocks[b]);
    const unsigned char* from = blockGhosts ? blockGhosts->GetPointer(0) : nullptr;
    for (int k = e[4]; k < e[5]; ++k)
    {
      for (int j = e[2]; j < e[3]; ++j)
      {
        const vtkIdType row = ((k - whole[4]) * cy + (j - whole[2])) * cx - whole[0];
        for (int i = e[0]; i < e[1]; ++i, from = from ? from + 1 : nullptr)
        {
          if (!from || (*from & vtkDataSetAttributes::DUPLICATECELL) == 0)
          {
            to[row + i] = 0;
          }
        }
      }
    }
  }
  // The owned cells' bounding box must hold owned cells only.
  int lo[3] = { whole[1], whole[3], whole[5] },
      hi[3] = { whole[0] - 1, whole[2] - 1, whole[4] - 1 };
  vtkIdType owned = 0;
  for (int k = whole[4]; k < whole[5]; ++k)
  {
    for (int j = whole[2]; j < whole[3]; ++j)
    {
      const vtkIdType row = ((k - whole[4]) * cy + (j - whole[2])) * cx - whole[0];
      for (int i = whole[0]; i < whole[1]; ++i)
      {
        if (to[row + i] == 0)
        {
          const int ijk[3] = { i, j, k };
          for (int a = 0; a < 3; ++a)
          {
            lo[a] = std::min(lo[a], ijk[a]);
            hi[a] = std::max(hi[a], ijk[a]);
          }
          ++owned;
        }
      }
    }
  }
  vtkIdType box = 1;
  for (int a = 0; a < 3; ++a)
  {
    box *= std::max(0, hi[a] - lo[a] + 1);
  }
  if (owned == 0 || owned != box)
  {
    return false;
  }
  merged->GetCellData()->AddArray(ghosts);
  return true;
}

/**
 * The blocks as one image, when they are pieces of one: the same spacing and direction,
 * origins a whole number of spacings apart (the same lattice), and extents whose union is a
 * box that they cover point for point (sharing border planes or not). The image holds the
 * named point arrays (each must be in every block, with the same type and components); a
 * point two blocks share takes the later block's value (they are the same point of the volume
 * they were cut from). The box must be covered cell for cell: blocks that share their border
 * planes do, blocks whose points merely abut (24 | 25) leave the cells between them without
 * data. Null when the blocks are not such pieces, or when there are fewer than 2.
 *
 * Blocks with ghost cells (vtkGhostType cell arrays, DUPLICATECELL) give the image a ghost
 * cell array: a cell is a ghost where no block holds it as its own. The owned cells must then
 * form a box (the image's owned box, fibersurfaces::OwnedPointExtent), else null.
 */
vtkSmartPointer<vtkImageData> MergeIntoOneImage(
  const std::vector<vtkImageData*>& blocks, const std::vector<std::string>& names)
{
  if (blocks.size() < 2 || names.empty())
  {
    return nullptr;
  }
  vtkImageData* first = blocks.front();
  const double* spacing = first->GetSpacing();
  const double* origin = first->GetOrigin();
  const double* direction = first->GetDirectionMatrix()->GetData();
  std::vector<std::array<int, 6>> extents(blocks.size());
  int whole[6] = { VTK_INT_MAX, VTK_INT_MIN, VTK_INT_MAX, VTK_INT_MIN, VTK_INT_MAX, VTK_INT_MIN };
  for (std::size_t b = 0; b < blocks.size(); ++b)
  {
    vtkImageData* block = blocks[b];
    const double* d = block->GetDirectionMatrix()->GetData();
    for (int e = 0; e < 9; ++e)
    {
      if (std::abs(d[e] - direction[e]) > 1e-12)
      {
        return nullptr;
      }
    }
    int extent[6];
    block->GetExtent(extent);
    for (int a = 0; a < 3; ++a)
    {
      if (std::abs(block->GetSpacing()[a] - spacing[a]) > 1e-9 * std::abs(spacing[a]) ||
        spacing[a] == 0.0)
      {
        return nullptr;
      }
      // Origin offset in spacings along the (shared) axes: a whole number, or another lattice.
      double along = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        along += direction[3 * c + a] * (block->GetOrigin()[c] - origin[c]);
      }
      const double shift = along / spacing[a];
      const double wholeShift = std::round(shift);
      if (std::abs(shift - wholeShift) > 1e-6)
      {
        return nullptr;
      }
      // The block's extent in the first block's index frame (its origin).
      extents[b][2 * a] = extent[2 * a] + static_cast<int>(wholeShift);
      extents[b][2 * a + 1] = extent[2 * a + 1] + static_cast<int>(wholeShift);
      whole[2 * a] = std::min(whole[2 * a], extents[b][2 * a]);
      whole[2 * a + 1] = std::max(whole[2 * a + 1], extents[b][2 * a + 1]);
    }
    for (const std::string& name : names)
    {
      vtkDataArray* array = block->GetPointData()->GetArray(name.c_str());
      vtkDataArray* reference = first->GetPointData()->GetArray(name.c_str());
      if (!array || !reference || array->GetDataType() != reference->GetDataType() ||
        array->GetNumberOfComponents() != reference->GetNumberOfComponents() ||
        array->GetNumberOfTuples() != block->GetNumberOfPoints())
      {
        return nullptr;
      }
    }
  }
  const vtkIdType nx = whole[1] - whole[0] + 1, ny = whole[3] - whole[2] + 1,
                  nz = whole[5] - whole[4] + 1;
  const vtkIdType points = nx * ny * nz;
  // Covered cell for cell? Blocks that meet without a shared plane (points 24 and 25 in two
  // blocks) leave the cells between them out of every block: those have no data, and the
  // blocks are drawn as they are.
  const vtkIdType cx = nx - 1, cy = ny - 1, cz = nz - 1;
  if (cx < 1 || cy < 1 || cz < 1)
  {
    return nullptr;
  }
  std::vector<bool> covered(static_cast<std::size_t>(cx * cy * cz), false);
  for (const auto& e : extents)
  {
    for (int k = e[4]; k < e[5]; ++k)
    {
      for (int j = e[2]; j < e[3]; ++j)
      {
        const vtkIdType row = ((k - whole[4]) * cy + (j - whole[2])) * cx;
        std::fill(covered.begin() + row + (e[0] - whole[0]),
          covered.begin() + row + (e[1] - whole[0]), true);
      }
    }
  }
  if (std::find(covered.begin(), covered.end(), false) != covered.end())
  {
    return nullptr;
  }
  auto merged = vtkSmartPointer<vtkImageData>::New();
  merged->SetOrigin(origin);
  merged->SetSpacing(spacing);
  merged->SetDirectionMatrix(first->GetDirectionMatrix());
  merged->SetExtent(whole); // in the first block's index frame, as the extents above
  for (const std::string& name : names)
  {
    vtkDataArray* reference = first->GetPointData()->GetArray(name.c_str());
    vtkSmartPointer<vtkDataArray> array;
    array.TakeReference(reference->NewInstance());
    array->SetName(name.c_str());
    array->SetNumberOfComponents(reference->GetNumberOfComponents());
    array->SetNumberOfTuples(points);
    for (std::size_t b = 0; b < blocks.size(); ++b)
    {
      vtkDataArray* source = blocks[b]->GetPointData()->GetArray(name.c_str());
      const auto& e = extents[b];
      const vtkIdType width = e[1] - e[0] + 1;
      vtkIdType from = 0;
      for (int k = e[4]; k <= e[5]; ++k)
      {
        for (int j = e[2]; j <= e[3]; ++j, from += width)
        {
          const vtkIdType to = ((k - whole[4]) * ny + (j - whole[2])) * nx + (e[0] - whole[0]);
          array->InsertTuples(to, width, from, source);
        }
      }
    }
    merged->GetPointData()->AddArray(array);
  }
  if (!MergeGhostCells(blocks, extents, whole, merged))
  {
    return nullptr;
  }
  return merged;
}
}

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

void vtkFiberSurfaceBlockMapper::OnBlockProgress(vtkObject* caller, unsigned long, void*)
{
  if (auto* block = vtkAlgorithm::SafeDownCast(caller))
  {
    this->SetProgressText(block->GetProgressText());
    this->UpdateProgress(block->GetProgress());
  }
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
  // Pieces of one volume (ExtractSubset halves, a reader's partitions) are drawn as that
  // volume: one image, so no crossing is lost or doubled at their shared planes and the
  // gradients there are the whole volume's. Remade only when a block or a setting that names
  // an array changes.
  std::vector<std::string> names;
  if (this->MergeTilingBlocks && this->Prototype)
  {
    const char* named[] = { this->Prototype->GetFiberArray1(), this->Prototype->GetFiberArray2(),
      this->Prototype->GetColorArray() };
    for (const char* name : named)
    {
      if (name && *name && std::find(names.begin(), names.end(), name) == names.end())
      {
        names.emplace_back(name);
      }
    }
  }
  vtkMTimeType newest = 0;
  for (vtkImageData* block : blocks)
  {
    newest = std::max(newest, block->GetMTime());
  }
  if (blocks != this->MergedFrom || names != this->MergedArrays || newest > this->MergedTime)
  {
    this->Merged = this->MergeTilingBlocks ? MergeIntoOneImage(blocks, names) : nullptr;
    this->MergedFrom = blocks;
    this->MergedArrays = names;
    this->MergedTime = newest;
  }
  if (this->Merged)
  {
    blocks.assign(1, this->Merged.Get());
  }
  if (blocks.size() < this->Mappers.size())
  {
    this->Mappers.resize(blocks.size());
  }
  while (this->Mappers.size() < blocks.size())
  {
    this->Mappers.push_back(vtkSmartPointer<vtkFiberSurfaceVolumeMapper>::New());
    this->Mappers.back()->AddObserver(
      vtkCommand::ProgressEvent, this, &vtkFiberSurfaceBlockMapper::OnBlockProgress);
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
  mapper->SetReportNoData(from->GetReportNoData());
  double range[2];
  from->GetRange1(range);
  mapper->SetRange1(range[0], range[1]);
  from->GetRange2(range);
  mapper->SetRange2(range[0], range[1]);
  mapper->SetPolygons(from->GetPolygons());
  mapper->SetRenderSettings(from->GetRenderSettings());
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
    // The whole volume all ranks' blocks tile, in this block's index frame (empty: none).
    int whole[6];
    this->Tiling.WholeExtentOf(fibersurfaces::DescribeImageLattice(this->Blocks[b]), whole);
    this->Mappers[b]->SetWholeExtent(whole);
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
  os << indent << "MergeTilingBlocks: " << this->MergeTilingBlocks << "\n";
  os << indent << "DrawsMergedBlocks: " << (this->Merged ? 1 : 0) << "\n";
  os << indent
     << "BlocksTileOneVolume: " << (this->Tiling.Kind == fibersurfaces::BlockTiling::TILES) << "\n";
}
