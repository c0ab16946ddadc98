// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberJointHistogram.h"

#include "FiberThreads.h"

#include "FiberBlockTiling.h"
#include "FiberFieldArrays.h"
#include "FiberRangeGeometry.h"

#include "vtkDataArrayRange.h"
#include "vtkDataObjectTree.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkExtractHistogram2D.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>

vtkStandardNewMacro(vtkFiberJointHistogram);

vtkFiberJointHistogram::vtkFiberJointHistogram()
{
  // No names: the rule of FiberFieldArrays.h chooses (f1 and f2 when there are such arrays).
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
}

vtkFiberJointHistogram::~vtkFiberJointHistogram() = default;

int vtkFiberJointHistogram::FillInputPortInformation(int, vtkInformation* info)
{
  // Composite data is binned as a whole: one histogram over all its blocks.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObjectTree");
  return 1;
}

int vtkFiberJointHistogram::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, std::max(1, this->NumberOfBins[0]) - 1, 0,
    std::max(1, this->NumberOfBins[1]) - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkFiberJointHistogram::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

int vtkFiberJointHistogram::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Threads for this pass without changing the process's vtkSMPTools backend.
  return fibersurfaces::OnPreferredSMPBackend(
    [&] { return this->RequestDataOnPreferredBackend(request, inputVector, outputVector); });
}

int vtkFiberJointHistogram::RequestDataOnPreferredBackend(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  // Progress at each pass over the data, so that ParaView's progress bar moves on large volumes.
  this->UpdateProgress(0.0);
  // The arrays by the rule the representation uses (FiberFieldArrays.h): names that are
  // given are kept, empty ones (nothing chosen yet) are filled in from the input's arrays
  // (for composite data, from the first block that has point arrays).
  const bool composite = vtkDataObjectTree::SafeDownCast(input) != nullptr;
  int wholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!composite && inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent);
  }
  const std::vector<fibersurfaces::FieldBlock> blocks = fibersurfaces::CollectFieldBlocks(input);
  std::string names[2];
  int associations[2];
  fibersurfaces::ResolveFiberArrays(this, blocks, false, names, associations);
  // One histogram over every block that has both arrays; the others are skipped and named.
  struct Fields
  {
    vtkDataArray* Array[2];
    vtkImageData* Image; // the block, when it is an image
    // The volume the block is a piece of, in the block's index frame, when it is a piece of
    // a split image (the pipeline's WHOLE_EXTENT) or one of composite image blocks that tile
    // one volume; empty otherwise (the block is counted whole).
    std::array<int, 6> WholeExtent;
  };
  std::vector<Fields> usable;
  std::vector<std::pair<std::string, std::string>> skipped;
  std::string firstProblem;
  for (const fibersurfaces::FieldBlock& block : blocks)
  {
    vtkDataSet* data = vtkDataSet::SafeDownCast(block.Data);
    if (!data)
    {
      skipped.emplace_back(
        block.Name, std::string("not a dataset but ") + block.Data->GetClassName());
      continue;
    }
    Fields fields = { { nullptr, nullptr }, vtkImageData::SafeDownCast(data),
      { 0, -1, 0, -1, 0, -1 } };
    if (fields.Image && !composite)
    {
      std::copy(wholeExtent, wholeExtent + 6, fields.WholeExtent.begin());
    }
    std::string why;
    for (int c = 0; c < 2 && why.empty(); ++c)
    {
      fields.Array[c] = fibersurfaces::FindFieldArray(data, names[c], associations[c], why);
      if (!why.empty() && firstProblem.empty())
      {
        firstProblem = "Array " + std::to_string(c + 1) + " for the joint histogram: " + why;
      }
      if (!why.empty())
      {
        why = "Array " + std::to_string(c + 1) + ": " + why;
      }
    }
    if (!why.empty())
    {
      skipped.emplace_back(block.Name, why);
      continue;
    }
    usable.push_back(fields);
  }
  // Composite image blocks that are pieces of one volume (Extract Subset halves sharing a
  // plane, partitions of MPI pieces with their ghost cells) are counted as the pieces of a
  // split image: each point once over the blocks (and over the ranks when they are gathered),
  // against the volume's extent in each block's frame. Blocks that do not tile are counted
  // whole, as before. The gather is collective: before any return, on every rank, data or
  // not, and only where the caller says every rank executes this filter
  // (GatherBlocksOverRanks).
  std::vector<vtkImageData*> images;
  for (const Fields& fields : usable)
  {
    if (composite && fields.Image && fields.Image->GetNumberOfPoints() > 0)
    {
      images.push_back(fields.Image);
    }
  }
  const fibersurfaces::BlockTiling tiling = fibersurfaces::GatherBlockTiling(
    this->GatherBlocksOverRanks ? vtkMultiProcessController::GetGlobalController() : nullptr,
    images);
  if (tiling.Kind == fibersurfaces::BlockTiling::TILES)
  {
    for (Fields& fields : usable)
    {
      if (composite && fields.Image && fields.Image->GetNumberOfPoints() > 0)
      {
        tiling.WholeExtentOf(
          fibersurfaces::DescribeImageLattice(fields.Image), fields.WholeExtent.data());
      }
    }
  }
  if (usable.empty())
  {
    if (!composite)
    {
      vtkErrorMacro(<< (input ? firstProblem : std::string("There is no input")) << ".");
    }
    else
    {
      vtkErrorMacro(<< "No block can be binned: "
                    << fibersurfaces::DescribeSkippedBlocks(skipped, blocks.size()) << ".");
    }
    return 0;
  }
  if (!skipped.empty())
  {
    vtkWarningMacro(<< "Fiber Joint Histogram: "
                    << fibersurfaces::DescribeSkippedBlocks(skipped, blocks.size()) << ".");
  }
  this->SetUsedArrayNames(names[0], names[1]);
  const int bins[2] = { std::max(1, this->NumberOfBins[0]), std::max(1, this->NumberOfBins[1]) };

  // Ranges: custom, or the finite data ranges over all blocks, widened like the renderer's
  // for constant fields.
  double ranges[2][2];
  this->NumberOfNonFinite = 0;
  fibersurfaces::FiberFieldRanges found;
  for (const Fields& fields : usable)
  {
    found.Include(fields.Array[0], fields.Array[1]);
  }
  for (int c = 0; c < 2; ++c)
  {
    ranges[c][0] = found.Range[c][0];
    ranges[c][1] = found.Range[c][1];
    if (this->UseCustomRanges)
    {
      const double* custom = c == 0 ? this->Range1 : this->Range2;
      ranges[c][0] = custom[0];
      ranges[c][1] = custom[1];
    }
  }
  this->UpdateProgress(0.25);
  const auto map = fibersurfaces::FiberRangeMap::FromDataRange(ranges[0], ranges[1]);
  for (int c = 0; c < 2; ++c)
  {
    if (!std::isfinite(map.Width[c] / std::max(1, this->NumberOfBins[c])))
    {
      vtkErrorMacro(<< "The range of array " << c + 1 << " [" << map.Min[c] << ", " << map.Max[c]
                    << "] is too wide to bin (its width exceeds the largest double).");
      return 0;
    }
  }

  vtkNew<vtkDoubleArray> count;
  count->SetName("Count");
  count->SetNumberOfTuples(static_cast<vtkIdType>(bins[0]) * bins[1]);
  count->FillValue(0.0);
  for (std::size_t b = 0; b < usable.size(); ++b)
  {
    vtkDataArray* const* fields = usable[b].Array;
    const vtkIdType n = fields[0]->GetNumberOfTuples();
    // A piece of a split image (over MPI ranks, or composite blocks that tile one volume)
    // shares its upper border planes with the next piece, and the ghost points around it are
    // other pieces' points: it counts the points of CountedPointExtent, so that the pieces'
    // histograms sum to the whole image's. `counted` is that box in the block's own indices.
    int dims[3] = { 1, 1, 1 };
    int counted[6] = { 0, 0, 0, 0, 0, 0 };
    const int* pieceOf = usable[b].WholeExtent.data();
    const bool piece = usable[b].Image && pieceOf[0] <= pieceOf[1];
    if (piece)
    {
      int extent[6];
      usable[b].Image->GetExtent(extent);
      fibersurfaces::CountedPointExtent(usable[b].Image, pieceOf, counted);
      for (int a = 0; a < 3; ++a)
      {
        dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
        counted[2 * a] -= extent[2 * a];
        counted[2 * a + 1] -= extent[2 * a];
      }
    }
    // Rows with a NaN/inf in either field are masked: vtkExtractHistogram2D would otherwise
    // turn them into an invalid bin index.
    vtkNew<vtkUnsignedCharArray> mask;
    mask->SetNumberOfTuples(n);
    {
      const auto v1 = vtk::DataArrayValueRange<1>(fields[0]);
      const auto v2 = vtk::DataArrayValueRange<1>(fields[1]);
      for (vtkIdType i = 0; i < n; ++i)
      {
        if (piece)
        {
          const vtkIdType index[3] = { i % dims[0], (i / dims[0]) % dims[1],
            i / (static_cast<vtkIdType>(dims[0]) * dims[1]) };
          bool inside = true;
          for (int a = 0; a < 3; ++a)
          {
            inside = inside && index[a] >= counted[2 * a] && index[a] <= counted[2 * a + 1];
          }
          if (!inside)
          {
            mask->SetValue(i, 0);
            continue;
          }
        }
        const bool finite =
          std::isfinite(static_cast<double>(v1[i])) && std::isfinite(static_cast<double>(v2[i]));
        mask->SetValue(i, finite ? 1 : 0);
        this->NumberOfNonFinite += finite ? 0 : 1;
      }
    }

    // Columns under names of our own (shallow copies): the input arrays may be unnamed or
    // share one name, and vtkExtractHistogram2D selects columns by name.
    vtkNew<vtkTable> table;
    const char* columnNames[2] = { "FiberField1", "FiberField2" };
    for (int c = 0; c < 2; ++c)
    {
      auto column = vtkSmartPointer<vtkDataArray>::Take(fields[c]->NewInstance());
      column->ShallowCopy(fields[c]);
      column->SetName(columnNames[c]);
      table->AddColumn(column);
    }
    vtkNew<vtkExtractHistogram2D> histogram;
    histogram->SetInputData(table);
    histogram->AddColumnPair(columnNames[0], columnNames[1]);
    histogram->SetNumberOfBins(bins[0], bins[1]);
    histogram->SetUseCustomHistogramExtents(true);
    histogram->SetCustomHistogramExtents(map.Min[0], map.Max[0], map.Min[1], map.Max[1]);
    histogram->SetScalarTypeToDouble();
    histogram->SetRowMask(mask);
    histogram->SetLearnOption(true);
    histogram->Update();
    vtkImageData* image = histogram->GetOutputHistogramImage();
    vtkDataArray* counts = image ? image->GetPointData()->GetScalars() : nullptr;
    if (!counts || counts->GetNumberOfTuples() != count->GetNumberOfTuples())
    {
      vtkErrorMacro(<< "vtkExtractHistogram2D produced no histogram.");
      return 0;
    }
    for (vtkIdType i = 0; i < count->GetNumberOfTuples(); ++i)
    {
      count->SetValue(i, count->GetValue(i) + counts->GetTuple1(i));
    }
    this->UpdateProgress(0.25 + 0.65 * (b + 1.0) / usable.size());
  }

  vtkNew<vtkDoubleArray> logCount;
  logCount->SetName("LogCount");
  logCount->SetNumberOfTuples(count->GetNumberOfTuples());
  this->MaximumCount = 0.0;
  for (vtkIdType i = 0; i < count->GetNumberOfTuples(); ++i)
  {
    const double c = count->GetValue(i);
    this->MaximumCount = std::max(this->MaximumCount, c);
    logCount->SetValue(i, std::log10(1.0 + c));
  }

  const double width[2] = { map.Width[0] / bins[0], map.Width[1] / bins[1] };
  output->SetExtent(0, bins[0] - 1, 0, bins[1] - 1, 0, 0);
  output->SetOrigin(map.Min[0] + 0.5 * width[0], map.Min[1] + 0.5 * width[1], 0.0);
  output->SetSpacing(width[0], width[1], 1.0);
  output->GetPointData()->AddArray(count);
  output->GetPointData()->AddArray(logCount);
  output->GetPointData()->SetActiveScalars(this->LogScale ? "LogCount" : "Count");
  for (int c = 0; c < 2; ++c)
  {
    vtkNew<vtkDoubleArray> range;
    range->SetName(c == 0 ? "FiberRange1" : "FiberRange2");
    range->InsertNextValue(map.Min[c]);
    range->InsertNextValue(map.Max[c]);
    output->GetFieldData()->AddArray(range);
  }
  this->UpdateProgress(1.0);
  return 1;
}

vtkSmartPointer<vtkImageData> vtkFiberJointHistogram::FromCounts(vtkImageData* counts)
{
  vtkDataArray* values = counts ? counts->GetPointData()->GetArray("Count") : nullptr;
  if (!values && counts)
  {
    values = counts->GetPointData()->GetScalars();
  }
  int dims[3] = { 0, 0, 0 };
  if (counts)
  {
    counts->GetDimensions(dims);
  }
  if (!values || values->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    return nullptr;
  }
  auto histogram = vtkSmartPointer<vtkImageData>::New();
  histogram->CopyStructure(counts);
  vtkNew<vtkDoubleArray> count;
  count->DeepCopy(values);
  count->SetName("Count");
  vtkNew<vtkDoubleArray> logCount;
  logCount->SetName("LogCount");
  logCount->SetNumberOfTuples(count->GetNumberOfTuples());
  for (vtkIdType i = 0; i < count->GetNumberOfTuples(); ++i)
  {
    logCount->SetValue(i, std::log10(1.0 + count->GetValue(i)));
  }
  histogram->GetPointData()->AddArray(count);
  histogram->GetPointData()->AddArray(logCount);
  histogram->GetPointData()->SetActiveScalars("LogCount");
  double origin[3], spacing[3];
  histogram->GetOrigin(origin);
  histogram->GetSpacing(spacing);
  for (int c = 0; c < 2; ++c)
  {
    vtkNew<vtkDoubleArray> range;
    range->SetName(c == 0 ? "FiberRange1" : "FiberRange2");
    const double lo = origin[c] - 0.5 * spacing[c];
    range->InsertNextValue(lo);
    range->InsertNextValue(lo + dims[c] * spacing[c]);
    histogram->GetFieldData()->AddArray(range);
  }
  return histogram;
}

void vtkFiberJointHistogram::SetUsedArrayNames(const std::string& first, const std::string& second)
{
  this->UsedArrayNames[0] = first;
  this->UsedArrayNames[1] = second;
}

void vtkFiberJointHistogram::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBins: " << this->NumberOfBins[0] << " " << this->NumberOfBins[1] << "\n";
  os << indent << "UseCustomRanges: " << this->UseCustomRanges << "\n";
  os << indent << "Range1: " << this->Range1[0] << " " << this->Range1[1] << "\n";
  os << indent << "Range2: " << this->Range2[0] << " " << this->Range2[1] << "\n";
  os << indent << "LogScale: " << this->LogScale << "\n";
  os << indent << "GatherBlocksOverRanks: " << this->GatherBlocksOverRanks << "\n";
  os << indent << "MaximumCount: " << this->MaximumCount << "\n";
  os << indent << "UsedArrays: '" << this->UsedArrayNames[0] << "', '" << this->UsedArrayNames[1]
     << "'\n";
}
