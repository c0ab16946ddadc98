// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceRepresentation.h"

#include "FiberThreads.h"

#include "FiberBlockTiling.h"
#include "FiberDefaultPolygon.h"
#include "FiberFieldArrays.h"
#include "vtkCommand.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkBoundingBox.h"
#include "vtkDataObjectTree.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceBlockMapper.h"
#include "vtkFiberSurfaceExtract.h"
#include "vtkFiberSurfaceLODVolume.h"
#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkOutlineSource.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkColorTransferFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace
{
/// The controller the data is split over, or null when there is one process.
vtkMultiProcessController* ParallelController()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}

/// The world bounds of the points of `image` in `extent` (all eight corners, for a direction
/// matrix that is not diagonal), added to `box`.
void AddExtentBounds(vtkImageData* image, const int extent[6], vtkBoundingBox& box)
{
  for (int c = 0; c < 8; ++c)
  {
    const int corner[3] = { extent[(c & 1) ? 1 : 0], extent[(c & 2) ? 3 : 2],
      extent[(c & 4) ? 5 : 4] };
    double p[3];
    image->TransformIndexToPhysicalPoint(corner, p);
    box.AddPoint(p);
  }
}
}

vtkStandardNewMacro(vtkFiberSurfaceRepresentation);

vtkFiberSurfaceRepresentation::vtkFiberSurfaceRepresentation()
{
  vtkNew<vtkFiberSurfaceVolumeMapper> mapper;
  mapper->SetPolygons(this->Polygons);
  // The values without data are reported here, counted once over all pieces and ranks
  // (a piece's own pack also sees its ghost points, which are other pieces' points).
  mapper->SetReportNoData(false);
  this->VolumeMapper = mapper;
  this->BlockMapper->SetPrototype(mapper);
  // The fiber mapper shades with the volume property's ambient/diffuse/specular and ignores
  // the transfer functions; keep the property in a fixed, simple mode so that nothing flips it
  // (each flip would rebuild the shader). UseTransfer2D stays off: the base class's 2D branch
  // is never run, since UpdateMapperParameters is replaced.
  this->Property->SetIndependentComponents(true);
  this->Property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  this->Property->SetInterpolationTypeToLinear();
  // A vtkPVLODVolume draws the fiber mapper (its LOD, the outline, shows during interaction
  // when ParaView asks for LODs), so picking and selection work as usual. Ours draws opaque
  // fiber surfaces with the opaque geometry, before the view's FXAA (vtkFiberSurfaceLODVolume).
  vtkNew<vtkFiberSurfaceLODVolume> actor;
  actor->SetProperty(this->Property);
  actor->SetLODMapper(this->OutlineMapper);
  actor->SetFiberMapper(mapper);
  this->Actor = actor.Get();
  this->Actor->SetMapper(mapper);
  for (vtkAlgorithm* drawing : { static_cast<vtkAlgorithm*>(mapper.Get()),
         static_cast<vtkAlgorithm*>(this->BlockMapper.Get()) })
  {
    drawing->AddObserver(
      vtkCommand::ProgressEvent, this, &vtkFiberSurfaceRepresentation::OnMapperProgress);
  }
}

void vtkFiberSurfaceRepresentation::OnMapperProgress(vtkObject* caller, unsigned long, void*)
{
  if (auto* drawing = vtkAlgorithm::SafeDownCast(caller))
  {
    this->SetProgressText(drawing->GetProgressText());
    this->UpdateProgress(drawing->GetProgress());
  }
}

void vtkFiberSurfaceRepresentation::SetVisibility(bool visible)
{
  this->Superclass::SetVisibility(visible);
  this->Actor->SetVisibility(visible && this->InputValid);
}

vtkFiberSurfaceRepresentation::~vtkFiberSurfaceRepresentation() = default;

vtkFiberSurfaceVolumeMapper* vtkFiberSurfaceRepresentation::GetFiberMapper()
{
  return vtkFiberSurfaceVolumeMapper::SafeDownCast(this->VolumeMapper);
}

vtkFiberPolygonSet* vtkFiberSurfaceRepresentation::GetFiberPolygonSet()
{
  return this->Polygons;
}

void vtkFiberSurfaceRepresentation::SetFiberArray1(
  int, int, int, int fieldAssociation, const char* name)
{
  this->SetFiberArray(0, fieldAssociation, name);
}

void vtkFiberSurfaceRepresentation::SetFiberArray2(
  int, int, int, int fieldAssociation, const char* name)
{
  this->SetFiberArray(1, fieldAssociation, name);
}

void vtkFiberSurfaceRepresentation::SetFiberArray(int which, int fieldAssociation, const char* name)
{
  const std::string text = name ? name : "";
  if (this->ArrayNames[which] == text && this->ArrayAssociations[which] == fieldAssociation)
  {
    return;
  }
  this->ArrayNames[which] = text;
  this->ArrayAssociations[which] = fieldAssociation;
  // The arrays are data work (choice, checks, ranges, the default polygon): RequestData.
  this->MarkModified();
}

void vtkFiberSurfaceRepresentation::ClearFiberPolygons()
{
  this->Triplets.clear();
}

void vtkFiberSurfaceRepresentation::AddFiberPolygonValue(double value)
{
  this->Triplets.push_back(value);
}

void vtkFiberSurfaceRepresentation::ClearFiberPolygonColors()
{
  this->Colors.clear();
}

void vtkFiberSurfaceRepresentation::AddFiberPolygonColorValue(double component)
{
  this->Colors.push_back(component);
}

void vtkFiberSurfaceRepresentation::ClearFiberPolygonClosed()
{
  this->Closed.clear();
}

void vtkFiberSurfaceRepresentation::AddFiberPolygonClosed(int closed)
{
  this->Closed.push_back(closed != 0 ? 1 : 0);
}

void vtkFiberSurfaceRepresentation::SetFiberSegmentSize(double voxels)
{
  vtkFiberSurfaceVolumeMapper* mapper = this->GetFiberMapper();
  mapper->SetSegmentSize(voxels); // a uniform: no Modified
  if (mapper->GetSegmentSize() != voxels)
  {
    using Limits = fibersurfaces::FiberRenderSettings;
    vtkWarningMacro(<< "FiberSegmentSize " << voxels << " is outside ["
                    << Limits::MinimumSegmentSize << ", " << Limits::MaximumSegmentSize
                    << "] voxels: "
                    << "the segment is clamped to " << mapper->GetSegmentSize() << " voxels.");
  }
}

void vtkFiberSurfaceRepresentation::SetFiberInteractiveSubsampling(int subsample)
{
  this->GetFiberMapper()->SetInteractiveSubsampling(subsample != 0); // no shader change
}

void vtkFiberSurfaceRepresentation::SetFiberInterpolateBetweenHits(int interpolate)
{
  this->GetFiberMapper()->SetInterpolateBetweenHits(interpolate != 0); // no shader change
}

void vtkFiberSurfaceRepresentation::SetFiberInteractiveFrameTime(double seconds)
{
  this->GetFiberMapper()->SetInteractiveFrameTime(seconds); // no shader change
}

void vtkFiberSurfaceRepresentation::SetFiberMergeBlocks(int merge)
{
  this->BlockMapper->SetMergeTilingBlocks(merge != 0); // read at the next render
}

void vtkFiberSurfaceRepresentation::SetFiberBackend(int backend)
{
  if (backend < vtkFiberSurfaceVolumeMapper::BACKEND_AUTO ||
    backend > vtkFiberSurfaceVolumeMapper::BACKEND_CPU)
  {
    vtkErrorMacro(<< "FiberBackend must be 0 (Auto), 1 (GPU) or 2 (CPU), not " << backend << ".");
    return;
  }
  this->GetFiberMapper()->SetBackend(backend); // no shader change
}

void vtkFiberSurfaceRepresentation::SetFiberMacrocellSize(int voxels)
{
  vtkFiberSurfaceVolumeMapper* mapper = this->GetFiberMapper();
  mapper->SetMacrocellSize(voxels);
  if (mapper->GetMacrocellSize() != voxels)
  {
    vtkWarningMacro(<< "FiberMacrocellSize " << voxels << " is outside [1, "
                    << fibersurfaces::FiberRenderSettings::MaximumMacrocellSize << "] voxels: "
                    << "the macrocells are " << mapper->GetMacrocellSize() << " voxels wide.");
  }
}

void vtkFiberSurfaceRepresentation::SetFiberInterpolation(int interpolation)
{
  if (interpolation != vtkFiberSurfaceVolumeMapper::LINEAR &&
    interpolation != vtkFiberSurfaceVolumeMapper::CUBIC_BSPLINE)
  {
    vtkErrorMacro(<< "FiberInterpolation must be 0 (Linear) or 1 (Cubic B-Spline), not "
                  << interpolation << ".");
    return;
  }
  this->GetFiberMapper()->SetInterpolation(interpolation);
}

void vtkFiberSurfaceRepresentation::SetFiberGuaranteedHits(int guaranteed)
{
  this->GetFiberMapper()->SetGuaranteedHits(guaranteed != 0);
}

int vtkFiberSurfaceRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request_type != vtkPVView::REQUEST_RENDER())
  {
    return this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo);
  }
  // The render pass of vtkImageVolumeRepresentation, without its unconditional reconnection.
  if (!this->vtkVolumeRepresentation::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  // An image goes to the fiber mapper itself, composite data to the block mapper, which
  // draws it block by block with the fiber mapper's settings.
  vtkAlgorithmOutput* volumeProducer = vtkPVRenderView::GetPieceProducer(inInfo, this, 0);
  vtkAbstractVolumeMapper* mapper = this->Analysis.Composite
    ? static_cast<vtkAbstractVolumeMapper*>(this->BlockMapper.Get())
    : static_cast<vtkAbstractVolumeMapper*>(this->VolumeMapper.Get());
  if (mapper->GetNumberOfInputConnections(0) != 1 ||
    mapper->GetInputConnection(0, 0) != volumeProducer)
  {
    mapper->SetInputConnection(volumeProducer);
  }
  this->UpdateMapperParameters();
  this->OutlineMapper->SetInputConnection(vtkPVRenderView::GetPieceProducer(inInfo, this, 1));
  return 1;
}

int vtkFiberSurfaceRepresentation::GetGhostLevels()
{
  // Shading's central differences reach one point past the owned box; the cubic B-spline's
  // support (-1 .. +2) and its gradient reach three. Three whatever the filter: asking for
  // more when the filter changed updated the servers' pieces without the client (only the
  // servers know they are split), and a 2-rank pvserver then crashed at the next frame; two
  // more layers of points per piece face cost little.
  return 3;
}

int vtkFiberSurfaceRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The base asks for this rank's piece with no ghost levels; a piece drawn alone would then
  // shade and interpolate differently within a few voxels of its borders than the whole volume
  // does. Ask for the ghost points the mapper samples (it draws only the owned points).
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  if (ParallelController())
  {
    for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
    {
      inputVector[0]->GetInformationObject(i)->Set(
        vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), GetGhostLevels());
    }
  }
  return 1;
}

void vtkFiberSurfaceRepresentation::CacheGhostedPiece(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, vtkImageData* piece,
  const int ownedExtent[6])
{
  // What vtkImageVolumeRepresentation::RequestData does for an image, without cropping the
  // ghosts: the cache is the piece as it came, ghosts included; the bounds given to the view
  // (and to IceT's ordered compositing, vtkPVRenderView::SetGeometryBounds) and the outline
  // are those of the owned points, so that the ranks' boxes do not overlap.
  this->vtkVolumeRepresentation::RequestData(request, inputVector, outputVector);
  vtkNew<vtkImageData> cache;
  cache->ShallowCopy(piece);
  vtkBoundingBox box;
  AddExtentBounds(piece, ownedExtent, box);
  box.GetBounds(this->DataBounds);
  this->OutlineSource->SetBounds(this->DataBounds);
  this->OutlineSource->Update();
  this->Actor->SetEnableLOD(0);
  this->DataSize = cache->GetActualMemorySize();
  vtkStreamingDemandDrivenPipeline::GetWholeExtent(
    inputVector[0]->GetInformationObject(0), this->WholeExtent);
  this->Cache = cache.Get();
}

int vtkFiberSurfaceRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Threads for this pass without changing the process's vtkSMPTools backend.
  return fibersurfaces::OnPreferredSMPBackend(
    [&] { return this->RequestDataOnPreferredBackend(request, inputVector, outputVector); });
}

int vtkFiberSurfaceRepresentation::RequestDataOnPreferredBackend(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* given = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkDataObject::GetData(inputVector[0], 0)
    : nullptr;
  // A piece of a split image with the ghost points RequestUpdateExtent asked for: the base
  // class would crop them off (a copy of the piece); the mapper samples them and draws the
  // owned points only (fibersurfaces::OwnedPointExtent).
  int ownedExtent[6] = { 0, -1, 0, -1, 0, -1 };
  auto ghosted = vtkImageData::SafeDownCast(given);
  ghosted = ghosted && fibersurfaces::OwnedPointExtent(ghosted, ownedExtent) ? ghosted : nullptr;
  if (ghosted)
  {
    this->CacheGhostedPiece(request, inputVector, outputVector, ghosted, ownedExtent);
  }
  else if (!vtkDataObjectTree::SafeDownCast(given))
  {
    // An image (or nothing, on the client): the base class caches and outlines it.
    if (!this->Superclass::RequestData(request, inputVector, outputVector))
    {
      return 0;
    }
  }
  else
  {
    // Composite data: the base class would warn for a vtkPartitionedDataSet (its mapper is not
    // a vtkMultiBlockVolumeMapper). Its bounds and outline are those of the whole tree's
    // owned points (ghost cells, which reach a block split over ranks, left out, so that the
    // ranks' boxes in IceT's ordered compositing do not overlap); the cache, the blocks that
    // can be drawn, is made below.
    if (!this->vtkVolumeRepresentation::RequestData(request, inputVector, outputVector))
    {
      return 0;
    }
    vtkMath::UninitializeBounds(this->DataBounds);
    vtkBoundingBox box;
    for (const fibersurfaces::FieldBlock& block : fibersurfaces::CollectFieldBlocks(given))
    {
      auto image = vtkImageData::SafeDownCast(block.Data);
      int owned[6];
      if (image && image->GetNumberOfPoints() > 0 && fibersurfaces::OwnedPointExtent(image, owned))
      {
        if (owned[0] <= owned[1] && owned[2] <= owned[3] && owned[4] <= owned[5])
        {
          AddExtentBounds(image, owned, box);
        }
      }
      else if (image && image->GetNumberOfPoints() > 0)
      {
        box.AddBounds(image->GetBounds());
      }
    }
    if (box.IsValid())
    {
      box.GetBounds(this->DataBounds);
      this->OutlineSource->SetBounds(this->DataBounds);
      this->OutlineSource->Update();
    }
    this->Actor->SetEnableLOD(0);
    this->DataSize = given->GetActualMemorySize();
  }
  // Progress at each pass over the data (ranges, then the default polygon's histogram), so
  // that ParaView's progress bar moves on large volumes.
  this->SetProgressText("Fiber Surface: the two fields' ranges");
  this->UpdateProgress(0.0);
  DataAnalysis analysis;
  analysis.Generation = this->Analysis.Generation + 1;
  vtkDataObject* input = nullptr;
  int wholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  if (inputVector[0]->GetNumberOfInformationObjects() == 1)
  {
    input = vtkDataObject::GetData(inputVector[0], 0);
    vtkStreamingDemandDrivenPipeline::GetWholeExtent(
      inputVector[0]->GetInformationObject(0), wholeExtent);
  }
  analysis.Composite = vtkDataObjectTree::SafeDownCast(input) != nullptr;
  // An image may be one piece of a split volume: the mapper marches the whole volume's grid.
  this->GetFiberMapper()->SetWholeExtent(wholeExtent);

  // This rank's image blocks (a plain image is one block). Empty ones are a rank without data,
  // or the client; blocks that are not images or lack the arrays are skipped and named.
  std::vector<vtkImageData*> images;
  std::vector<std::pair<std::string, std::string>> skipped;
  const std::vector<fibersurfaces::FieldBlock> blocks = fibersurfaces::CollectFieldBlocks(input);
  std::vector<const fibersurfaces::FieldBlock*> imageBlocks;
  for (const fibersurfaces::FieldBlock& block : blocks)
  {
    auto image = vtkImageData::SafeDownCast(block.Data);
    if (!image)
    {
      skipped.emplace_back(
        block.Name, std::string("not image data but ") + block.Data->GetClassName());
    }
    else if (image->GetNumberOfPoints() > 0)
    {
      imageBlocks.push_back(&block);
    }
  }
  // The arrays: chosen on the first image block that has point arrays, checked on each.
  vtkImageData* chooser = nullptr;
  for (const fibersurfaces::FieldBlock* block : imageBlocks)
  {
    auto image = vtkImageData::SafeDownCast(block->Data);
    chooser = chooser ? chooser : image;
    if (image->GetPointData()->GetNumberOfArrays() > 0)
    {
      chooser = image;
      break;
    }
  }
  if (chooser)
  {
    this->ChooseArrays(chooser, analysis.Arrays);
  }
  for (const fibersurfaces::FieldBlock* block : imageBlocks)
  {
    auto image = vtkImageData::SafeDownCast(block->Data);
    const std::string why = this->CheckArrays(image, analysis.Arrays);
    if (why.empty())
    {
      images.push_back(image);
    }
    else if (analysis.Composite)
    {
      skipped.emplace_back(block->Name, why);
    }
    else
    {
      analysis.InputError = why;
    }
  }
  analysis.HasData = !imageBlocks.empty();
  analysis.Usable = !images.empty();
  if (analysis.Composite && !skipped.empty())
  {
    const std::string text = fibersurfaces::DescribeSkippedBlocks(skipped, blocks.size());
    if (analysis.Usable && text != this->SkippedBlocksWarned)
    {
      vtkWarningMacro(<< "Fiber Surface: " << text << ".");
    }
    else if (!analysis.Usable)
    {
      analysis.InputError = "Fiber Surface: no block can be drawn: " + text + ".";
    }
    this->SkippedBlocksWarned = text;
  }
  else
  {
    this->SkippedBlocksWarned.clear();
  }
  if (analysis.Usable)
  {
    this->WarnAboutTheSameArray(images.front(), analysis.Arrays);
  }
  if (analysis.Composite)
  {
    // The blocks the mapper draws: only those with both arrays, block by block.
    vtkNew<vtkPartitionedDataSet> drawn;
    for (unsigned int b = 0; b < images.size(); ++b)
    {
      drawn->SetPartition(b, images[b]);
    }
    this->Cache = drawn.Get();
  }
  this->Actor->SetMapper(analysis.Composite
      ? static_cast<vtkAbstractVolumeMapper*>(this->BlockMapper.Get())
      : static_cast<vtkAbstractVolumeMapper*>(this->VolumeMapper.Get()));

  // Composite data has no whole extent: the drawn blocks of all ranks say whether they are
  // pieces of one volume, and which (collective, on every rank whatever its input). Each
  // block's whole extent, in its own index frame, is what the block mappers march and what
  // its points are counted against; blocks that are not such pieces get none (each its own
  // volume, its owned points counted whole).
  int ranksWithBlocks = 0;
  const fibersurfaces::BlockTiling tiling = fibersurfaces::GatherBlockTiling(ParallelController(),
    analysis.Composite ? images : std::vector<vtkImageData*>(), &ranksWithBlocks);
  this->BlockMapper->SetBlockTiling(tiling);
  if (analysis.Composite)
  {
    this->WarnAboutBlocksOverRanks(tiling, ranksWithBlocks);
  }
  std::vector<std::array<int, 6>> wholeExtents(images.size());
  for (std::size_t b = 0; b < images.size(); ++b)
  {
    if (analysis.Composite)
    {
      tiling.WholeExtentOf(fibersurfaces::DescribeImageLattice(images[b]), wholeExtents[b].data());
    }
    else
    {
      std::copy(wholeExtent, wholeExtent + 6, wholeExtents[b].data());
    }
  }

  // This rank's finite ranges, then the whole dataset's (all blocks, all ranks): every block
  // and rank must normalise alike and place the same default polygon, or they would disagree
  // at their borders. Collective: every rank gets here whenever the representation executes,
  // data or not.
  for (std::size_t b = 0; b < images.size(); ++b)
  {
    // A ghosted piece's ghost points are other pieces' points: they leave the extremes
    // alone, and the values without data are counted at the points each piece or block
    // counts once (fibersurfaces::CountedPointExtent: its owned points less an upper border
    // plane shared with the next piece, without the points marked duplicate or hidden), so
    // that the ranks' counts sum to one process's.
    vtkImageData* image = images[b];
    analysis.Ranges.Include(image->GetPointData()->GetArray(analysis.Arrays[0].c_str()),
      image->GetPointData()->GetArray(analysis.Arrays[1].c_str()), image, wholeExtents[b].data());
  }
  if (vtkMultiProcessController* controller = ParallelController())
  {
    double local[4], global[4];
    analysis.Ranges.GetMaximumReducible(local);
    controller->AllReduce(local, global, 4, vtkCommunicator::MAX_OP);
    analysis.Ranges.SetFromMaximumReducible(global);
    double counts[2] = { analysis.Ranges.NonFinite[0], analysis.Ranges.NonFinite[1] };
    controller->AllReduce(counts, analysis.Ranges.NonFinite, 2, vtkCommunicator::SUM_OP);
  }
  this->Analysis = analysis;
  this->WarnAboutValuesWithoutData();
  this->SetProgressText("Fiber Surface: joint histogram for the default polygon");
  this->UpdateProgress(0.5);
  // The same points as the counts above (CountedPointExtent of each block's whole extent).
  this->PlaceDefaultPolygon(images, wholeExtents);
  this->ReportError(this->Analysis.InputError);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkFiberSurfaceRepresentation::WarnAboutBlocksOverRanks(
  const fibersurfaces::BlockTiling& tiling, int ranksWithBlocks)
{
  using Tiling = fibersurfaces::BlockTiling;
  std::string text;
  if (ranksWithBlocks > 1 &&
    (tiling.Kind == Tiling::OTHER_LATTICES || tiling.Kind == Tiling::NOT_TILING))
  {
    text = std::string("Fiber Surface: the image blocks spread over ") +
      std::to_string(ranksWithBlocks) + " ranks are not pieces of one volume (" +
      (tiling.Kind == Tiling::OTHER_LATTICES
          ? "they lie on different lattices: spacing, direction or origins off by a fraction "
            "of a spacing"
          : "their owned cells leave gaps or overlap") +
      "): each block is drawn as a volume of its own, so the surfaces can show seams where "
      "blocks meet, and a point two blocks share is counted by both in the default polygon's "
      "histogram.";
  }
  vtkMultiProcessController* controller = ParallelController();
  const bool first = !controller || controller->GetLocalProcessId() == 0;
  if (!text.empty() && text != this->BlocksOverRanksWarned && first)
  {
    vtkWarningMacro(<< text);
  }
  this->BlocksOverRanksWarned = text;
}

void vtkFiberSurfaceRepresentation::ChooseArrays(vtkImageData* image, std::string names[2]) const
{
  names[0] = this->ArrayNames[0];
  names[1] = this->ArrayNames[1];
  fibersurfaces::ChooseFiberArrays(
    fibersurfaces::FieldCandidates(fibersurfaces::DescribeFieldArrays(image)), names);
}

std::string vtkFiberSurfaceRepresentation::CheckArrays(
  vtkImageData* image, const std::string names[2]) const
{
  const fibersurfaces::FieldArraysInfo arrays = fibersurfaces::DescribeFieldArrays(image);
  for (int c = 0; c < 2; ++c)
  {
    const int association = this->ArrayNames[c].empty() ? vtkDataObject::FIELD_ASSOCIATION_POINTS
                                                        : this->ArrayAssociations[c];
    const std::string why = fibersurfaces::CheckFieldArray(arrays, names[c], association);
    if (!why.empty())
    {
      return "FiberArray" + std::to_string(c + 1) + ": " + why + ".";
    }
  }
  return std::string();
}

void vtkFiberSurfaceRepresentation::WarnAboutTheSameArray(
  vtkImageData* image, const std::string names[2])
{
  if (names[0] != names[1])
  {
    this->SameArrayWarned.clear();
    return;
  }
  // Allowed (the range is the diagonal, so the surfaces are isosurfaces where a polygon
  // crosses it), but rarely meant: say so once.
  if (this->SameArrayWarned != names[0])
  {
    const bool oneField =
      fibersurfaces::FieldCandidates(fibersurfaces::DescribeFieldArrays(image)).size() < 2;
    vtkWarningMacro(<< "FiberArray1 and FiberArray2 both use '" << names[0]
                    << "': the fiber surfaces of one field against itself are its "
                       "isosurfaces. "
                    << (oneField
                           ? "Add a second field, e.g. with the Calculator or Gradient filter."
                           : "Choose another FiberArray2 for a second field."));
  }
  this->SameArrayWarned = names[0];
}

void vtkFiberSurfaceRepresentation::PlaceDefaultPolygon(
  const std::vector<vtkImageData*>& images, const std::vector<std::array<int, 6>>& wholeExtents)
{
  // A box around the densest region of a coarse joint histogram of the whole dataset (all
  // ranks), so that a surface shows at once. Each rank bins only the points it counts once
  // (CountedPointExtent): pieces share their border planes, and a plane counted twice can tip
  // the densest bin of a nearly flat histogram. Collective (the SUM below) on every rank,
  // data or not.
  const fibersurfaces::FiberFieldRanges& ranges = this->Analysis.Ranges;
  std::vector<double> counts(
    fibersurfaces::DefaultPolygonBins * fibersurfaces::DefaultPolygonBins, 0.0);
  fibersurfaces::RangeCornerCounts corners; // degenerate mass (FiberDefaultPolygon.h)
  for (std::size_t b = 0; b < images.size() && ranges.HasValues(); ++b)
  {
    vtkImageData* image = images[b];
    vtkDataArray* a1 = image->GetPointData()->GetArray(this->Analysis.Arrays[0].c_str());
    vtkDataArray* a2 = image->GetPointData()->GetArray(this->Analysis.Arrays[1].c_str());
    int extent[6], counted[6];
    image->GetExtent(extent);
    fibersurfaces::CountedPointExtent(image, wholeExtents[b].data(), counted);
    fibersurfaces::AddToJointCounts(a1, a2, extent, counted, ranges.Range[0], ranges.Range[1],
      fibersurfaces::DefaultPolygonBins, counts.data(), corners.Count);
    this->UpdateProgress(0.5 + 0.5 * (b + 1.0) / images.size());
  }
  if (vtkMultiProcessController* controller = ParallelController())
  {
    // The corner counts travel with the bins, in one reduction.
    counts.insert(counts.end(), corners.Count, corners.Count + 4);
    std::vector<double> total(counts.size(), 0.0);
    controller->AllReduce(
      counts.data(), total.data(), static_cast<vtkIdType>(counts.size()), vtkCommunicator::SUM_OP);
    std::copy(total.end() - 4, total.end(), corners.Count);
    total.resize(total.size() - 4);
    counts.swap(total);
  }
  this->Analysis.DefaultTriplets.clear();
  if (!ranges.HasValues())
  {
    return;
  }
  const auto box = fibersurfaces::DensestRegionBox(counts.data(), fibersurfaces::DefaultPolygonBins,
    fibersurfaces::DefaultPolygonBins, ranges.Range[0], ranges.Range[1],
    fibersurfaces::DefaultPolygonHalfWidthBins, corners.Count);
  for (const auto& v : box)
  {
    this->Analysis.DefaultTriplets.insert(
      this->Analysis.DefaultTriplets.end(), { 0.0, v[0], v[1] });
  }
}

bool vtkFiberSurfaceRepresentation::UpdatePolygons(std::string& error)
{
  const bool useDefault = this->Triplets.empty();
  if (this->Built && this->Triplets == this->BuiltTriplets && this->Colors == this->BuiltColors &&
    this->Closed == this->BuiltClosed && this->Opacity == this->BuiltOpacity &&
    !(useDefault && this->Analysis.Generation != this->BuiltGeneration))
  {
    error = this->BuiltError;
    return error.empty();
  }
  this->Built = true;
  this->BuiltTriplets = this->Triplets;
  this->BuiltColors = this->Colors;
  this->BuiltClosed = this->Closed;
  this->BuiltGeneration = this->Analysis.Generation;
  this->BuiltOpacity = this->Opacity;
  this->Polygons->RemoveAllPolygons();
  this->BuiltError =
    this->BuildPolygons(useDefault ? this->Analysis.DefaultTriplets : this->Triplets, !useDefault);
  error = this->BuiltError;
  if (error.empty() && !useDefault)
  {
    this->WarnAboutPolygonsOutsideTheRanges();
  }
  return error.empty();
}

void vtkFiberSurfaceRepresentation::WarnAboutPolygonsOutsideTheRanges()
{
  const fibersurfaces::FiberFieldRanges& ranges = this->Analysis.Ranges;
  if (!ranges.HasValues())
  {
    return;
  }
  for (int p = 0; p < this->Polygons->GetNumberOfPolygons(); ++p)
  {
    // Its boundary never meets a value pair the data has: an empty image otherwise unexplained.
    const std::string why = this->Polygons->IsValid(p)
      ? this->Polygons->DescribeMissedRanges(
          p, ranges.Range[0], ranges.Range[1], this->Analysis.Arrays[0], this->Analysis.Arrays[1])
      : std::string();
    if (!why.empty())
    {
      vtkWarningMacro(<< "FiberPolygons: polygon " << p << " " << why
                      << ": its boundary meets no value pair of the data, so it draws nothing.");
    }
  }
}

std::string vtkFiberSurfaceRepresentation::BuildPolygons(
  const std::vector<double>& triplets, bool listNotes)
{
  // The one codec of the three properties, shared with the editor and the panel.
  std::string error;
  std::vector<std::string> notes;
  if (!this->Polygons->SetFromProperties(triplets, this->Colors, this->Closed, &error, &notes))
  {
    return error;
  }
  for (const std::string& note : notes)
  {
    if (listNotes)
    {
      vtkWarningMacro(<< note);
    }
  }
  // The display's Opacity scales every polygon's own alpha.
  for (int p = 0; p < this->Polygons->GetNumberOfPolygons() && this->Opacity != 1.0; ++p)
  {
    double rgba[4];
    this->Polygons->GetColor(p, rgba);
    this->Polygons->SetColor(p, rgba[0], rgba[1], rgba[2], rgba[3] * this->Opacity);
  }
  return std::string();
}

void vtkFiberSurfaceRepresentation::SetOpacity(double opacity)
{
  // Not Modified(): the polygons are rebuilt at the next render (no data work).
  this->Opacity = std::min(1.0, std::max(0.0, std::isfinite(opacity) ? opacity : 1.0));
}

std::string vtkFiberSurfaceRepresentation::ColorByArray(int& association)
{
  // ParaView's Color By: ColorArrayName is input array 0 of this representation.
  std::string name;
  association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkInformation* info = this->GetInputArrayInformation(0);
  if (info && info->Has(vtkDataObject::FIELD_NAME()) && info->Get(vtkDataObject::FIELD_NAME()))
  {
    name = info->Get(vtkDataObject::FIELD_NAME());
    if (info->Has(vtkDataObject::FIELD_ASSOCIATION()))
    {
      association = info->Get(vtkDataObject::FIELD_ASSOCIATION());
    }
  }
  return name;
}

void vtkFiberSurfaceRepresentation::UpdateColorBy(vtkFiberSurfaceVolumeMapper* mapper)
{
  // The display's lookup table reaches the volume property as its colour function (SetColor).
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name = this->ColorByArray(association);
  if (!name.empty() && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    if (this->ColorByWarned != name)
    {
      vtkWarningMacro(<< "Color By '" << name << "': a cell array cannot colour a fiber surface, "
                      << "which lies between the points; the polygons' colours are used (apply "
                      << "Cell Data to Point Data to colour by it).");
    }
    this->ColorByWarned = name;
    name.clear();
  }
  else
  {
    this->ColorByWarned.clear();
  }
  if (name != mapper->GetColorArray())
  {
    mapper->SetColorArray(name.c_str()); // starting or stopping rebuilds the shader once
  }
  vtkScalarsToColors* table = name.empty() ? nullptr : this->Property->GetRGBTransferFunction(0);
  if (mapper->GetColorLookupTable() != table)
  {
    mapper->SetColorLookupTable(table);
  }
}

vtkDataObject* vtkFiberSurfaceRepresentation::GetRenderedDataObject(int port)
{
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  const std::string color = this->ColorByArray(association);
  std::string polygonError;
  if (color.empty() || association != vtkDataObject::FIELD_ASSOCIATION_POINTS ||
    !this->Analysis.Usable || !this->Cache || !this->UpdatePolygons(polygonError))
  {
    return this->GetRenderedGrid(port);
  }
  // The drawn polygons: those that a zero alpha does not hide.
  vtkNew<vtkFiberPolygonSet> drawn;
  for (int p = 0; p < this->Polygons->GetNumberOfPolygons(); ++p)
  {
    double rgba[4];
    this->Polygons->GetColor(p, rgba);
    const auto& vertices = this->Polygons->GetVertices(p);
    if (rgba[3] > 0.0 && this->Polygons->IsValid(p) && !vertices.empty())
    {
      drawn->AddPolygon(&vertices.front()[0], static_cast<int>(vertices.size()),
        this->Polygons->GetClosed(p), rgba);
    }
  }
  // Made again only when the drawn shapes change: a colour or the display's Opacity (an
  // Opacity slider drag sends many) changes no vertex, and an extraction of a large volume
  // takes seconds.
  std::vector<double> key = drawn->GetTriplets();
  for (int p = 0; p < drawn->GetNumberOfPolygons(); ++p)
  {
    key.push_back(drawn->GetClosed(p) ? 1.0 : 0.0);
  }
  if (this->SurfaceSamples && this->SamplesGeneration == this->Analysis.Generation &&
    this->SamplesKey == key && this->SamplesColorArray == color)
  {
    return this->SurfaceSamples;
  }
  vtkNew<vtkPolyData> samples;
  if (drawn->GetNumberOfPolygons() > 0)
  {
    // This rank's data alone: ParaView gathers the rendered data rank by rank and reduces
    // the information itself, so no collective may run here.
    vtkNew<vtkFiberSurfaceExtract> extract;
    extract->SetInputDataObject(this->Cache);
    for (int c = 0; c < 2; ++c)
    {
      extract->SetInputArrayToProcess(
        c, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, this->Analysis.Arrays[c].c_str());
    }
    extract->SetPolygons(drawn);
    extract->ComputeVolumesOff();
    extract->SetReduceOverRanks(false);
    extract->Update();
    vtkPolyData* mesh = extract->GetOutput();
    if (vtkDataArray* values = mesh->GetPointData()->GetArray(color.c_str()))
    {
      samples->SetPoints(mesh->GetPoints());
      samples->GetPointData()->AddArray(values);
    }
  }
  this->SurfaceSamples = samples;
  this->SamplesGeneration = this->Analysis.Generation;
  this->SamplesKey = key;
  this->SamplesColorArray = color;
  return this->SurfaceSamples;
}

vtkDataObject* vtkFiberSurfaceRepresentation::GetRenderedGrid(int port)
{
  // ParaView computes the range of every array of the rendered data at each data update (the
  // represented-data information, for the Color By list): part of a 512^3 pair's first frame
  // (BENCHMARKS.md, "The first frame of a large volume"). The grid's geometry is all that is
  // drawn on it without Color By, and the Color By list takes the input's arrays anyway.
  vtkDataObject* input = this->Cache ? this->Cache.Get() : nullptr;
  if (!input)
  {
    return this->Superclass::GetRenderedDataObject(port);
  }
  if (this->RenderedGrid && this->RenderedGridSource == input &&
    this->RenderedGridTime == input->GetMTime())
  {
    return this->RenderedGrid;
  }
  vtkSmartPointer<vtkDataObject> grid;
  if (auto image = vtkImageData::SafeDownCast(input))
  {
    auto copy = vtkSmartPointer<vtkImageData>::New();
    copy->CopyStructure(image);
    grid = copy;
  }
  else if (auto blocks = vtkPartitionedDataSet::SafeDownCast(input))
  {
    auto copy = vtkSmartPointer<vtkPartitionedDataSet>::New();
    for (unsigned int b = 0; b < blocks->GetNumberOfPartitions(); ++b)
    {
      if (auto block = vtkImageData::SafeDownCast(blocks->GetPartition(b)))
      {
        vtkNew<vtkImageData> structure;
        structure->CopyStructure(block);
        copy->SetPartition(b, structure);
      }
    }
    grid = copy;
  }
  else
  {
    return this->Superclass::GetRenderedDataObject(port);
  }
  this->RenderedGrid = grid;
  this->RenderedGridSource = input;
  this->RenderedGridTime = input->GetMTime();
  return this->RenderedGrid;
}

void vtkFiberSurfaceRepresentation::WarnAboutValuesWithoutData()
{
  // The counts are global (reduced over the ranks): one warning, from the first rank.
  vtkMultiProcessController* controller = ParallelController();
  const fibersurfaces::FiberFieldRanges& ranges = this->Analysis.Ranges;
  std::string text;
  for (int c = 0; c < 2; ++c)
  {
    if (ranges.NonFinite[c] > 0.0)
    {
      text += std::string(text.empty() ? "" : " ") + "FiberArray" + std::to_string(c + 1) + " '" +
        this->Analysis.Arrays[c] + "' has " +
        std::to_string(static_cast<long long>(ranges.NonFinite[c])) +
        " NaN or infinite values (points without data): no surface passes there, and they are "
        "left out of its range.";
    }
  }
  if (!text.empty() && text != this->NoDataWarned &&
    (!controller || controller->GetLocalProcessId() == 0))
  {
    vtkWarningMacro(<< "Fiber Surface: " << text);
  }
  this->NoDataWarned = text;
}

double* vtkFiberSurfaceRepresentation::GetFiberNoDataCounts()
{
  for (int c = 0; c < 2; ++c)
  {
    this->PublishedNoData[c] = this->Analysis.Ranges.NonFinite[c];
  }
  return this->PublishedNoData;
}

double* vtkFiberSurfaceRepresentation::GetFiberRanges()
{
  for (int c = 0; c < 2; ++c)
  {
    const bool known = this->Analysis.Ranges.HasValues(c);
    for (int e = 0; e < 2; ++e)
    {
      this->PublishedRanges[2 * c + e] = known ? this->Analysis.Ranges.Range[c][e] : std::nan("");
    }
  }
  return this->PublishedRanges;
}

double* vtkFiberSurfaceRepresentation::GetFiberDefaultPolygon()
{
  const std::vector<double>& box = this->Analysis.DefaultTriplets;
  for (std::size_t i = 0; i < 12; ++i)
  {
    this->PublishedDefaultPolygon[i] = box.size() == 12 ? box[i] : std::nan("");
  }
  return this->PublishedDefaultPolygon;
}

const char* vtkFiberSurfaceRepresentation::GetFiberPolygonsProblems()
{
  vtkNew<vtkFiberPolygonSet> polygons;
  std::string error;
  std::vector<std::string> notes;
  this->PolygonsProblems.clear();
  if (!polygons->SetFromProperties(this->Triplets, this->Colors, this->Closed, &error, &notes))
  {
    this->PolygonsProblems = error;
    return this->PolygonsProblems.c_str();
  }
  if (this->Triplets.empty())
  {
    notes.clear(); // the default polygon is drawn: leftover colours and flags are no problem
  }
  for (int p = 0; p < polygons->GetNumberOfPolygons(); ++p)
  {
    std::string reason;
    if (!polygons->IsValid(p, &reason))
    {
      notes.push_back("polygon " + std::to_string(p) + ": " + reason + ".");
    }
  }
  const int drawable = vtkFiberSurfaceVolumeMapper::MaximumNumberOfPolygons;
  if (polygons->GetNumberOfPolygons() > drawable)
  {
    const int total = polygons->GetNumberOfPolygons();
    notes.push_back("FiberPolygons holds " + std::to_string(total) +
      " polygons; a Fiber Surface display draws at most " + std::to_string(drawable) + ": " +
      vtkFiberSurfaceVolumeMapper::DescribePolygonsLeftOut(total) + " not drawn.");
  }
  for (const std::string& note : notes)
  {
    this->PolygonsProblems += (this->PolygonsProblems.empty() ? "" : "\n") + note;
  }
  return this->PolygonsProblems.c_str();
}

void vtkFiberSurfaceRepresentation::ReportError(const std::string& error)
{
  if (error != this->LastError)
  {
    this->LastError = error;
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
    }
  }
}

void vtkFiberSurfaceRepresentation::UpdateMapperParameters()
{
  vtkFiberSurfaceVolumeMapper* mapper = this->GetFiberMapper();

  // Deliberately no SelectScalarArray/SetScalarMode (the mapper selects its packed field pair
  // itself) and no transfer-function changes on the property. Everything pushed here was
  // worked out in RequestData; the setters modify nothing when the value is unchanged.
  const DataAnalysis& analysis = this->Analysis;
  bool visible = false;
  if (analysis.Usable)
  {
    mapper->SetFiberArray1(analysis.Arrays[0].c_str());
    mapper->SetFiberArray2(analysis.Arrays[1].c_str());
    // The global ranges, also with one process: one rule for the normalisation everywhere.
    mapper->SetUseCustomRanges(true);
    mapper->SetRange1(analysis.Ranges.Range[0][0], analysis.Ranges.Range[0][1]);
    mapper->SetRange2(analysis.Ranges.Range[1][0], analysis.Ranges.Range[1][1]);
    std::string polygonError;
    visible = this->UpdatePolygons(polygonError);
    this->ReportError(polygonError);
    this->UpdateColorBy(mapper);
  }
  this->InputValid = visible;
  this->Actor->SetVisibility(visible && this->GetVisibility());

  if (mapper->GetCropping())
  {
    double planes[6];
    for (int i = 0; i < 6; ++i)
    {
      planes[i] = this->CroppingOrigin[i / 2] + this->DataBounds[i] * this->CroppingScale[i / 2];
    }
    mapper->SetCroppingRegionPlanes(planes);
  }
}

void vtkFiberSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FiberArray1: " << this->ArrayNames[0] << " (using " << this->Analysis.Arrays[0]
     << ")\n";
  os << indent << "FiberArray2: " << this->ArrayNames[1] << " (using " << this->Analysis.Arrays[1]
     << ")\n";
  os << indent << "Opacity: " << this->Opacity << "\n";
  os << indent << "Staged vertices: " << this->Triplets.size() / 3
     << ", colours: " << this->Colors.size() / 4 << ", closed flags: " << this->Closed.size()
     << "\n";
  os << indent << "Polygons:\n";
  this->Polygons->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Mapper:\n";
  this->VolumeMapper->PrintSelf(os, indent.GetNextIndent());
}
