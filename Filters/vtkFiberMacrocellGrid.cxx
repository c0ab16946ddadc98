// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberMacrocellGrid.h"

#include "FiberThreads.h"

#include "FiberFieldArrays.h"
#include "FiberMacrocellGrid.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkFiberMacrocellGrid);

vtkFiberMacrocellGrid::vtkFiberMacrocellGrid()
{
  // No names: the rule of FiberFieldArrays.h chooses (f1 and f2 when there are such arrays).
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
}

vtkFiberMacrocellGrid::~vtkFiberMacrocellGrid() = default;

int vtkFiberMacrocellGrid::FillInputPortInformation(int, vtkInformation* info)
{
  // Composite data of image blocks keeps its block structure: one grid per block.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObjectTree");
  return 1;
}

int vtkFiberMacrocellGrid::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

vtkTypeBool vtkFiberMacrocellGrid::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkFiberMacrocellGrid::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // An image for an image, a tree of the same kind (and shape) for a tree.
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  const bool tree = vtkDataObjectTree::SafeDownCast(input) != nullptr;
  if (tree && (!output || !output->IsA(input->GetClassName())))
  {
    vtkSmartPointer<vtkDataObject> made = vtk::TakeSmartPointer(input->NewInstance());
    outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
  }
  else if (!tree && !vtkImageData::SafeDownCast(output))
  {
    outInfo->Set(vtkDataObject::DATA_OBJECT(), vtkSmartPointer<vtkImageData>::New());
  }
  return 1;
}

int vtkFiberMacrocellGrid::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return 1; // composite input: each block has its own extent
  }
  int extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  const int dims[3] = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
    extent[5] - extent[4] + 1 };
  const auto layout = fibersurfaces::MacrocellLayout::Make(dims, this->MacrocellSize);
  const int outExtent[6] = { 0, layout.Cells[0], 0, layout.Cells[1], 0, layout.Cells[2] };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), outExtent, 6);
  return 1;
}

int vtkFiberMacrocellGrid::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Macrocells need the whole input (ranges of every block); ask for all of it.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

int vtkFiberMacrocellGrid::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Threads for this pass without changing the process's vtkSMPTools backend.
  return fibersurfaces::OnPreferredSMPBackend(
    [&] { return this->RequestDataOnPreferredBackend(request, inputVector, outputVector); });
}

int vtkFiberMacrocellGrid::RequestDataOnPreferredBackend(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkDataObject* output = vtkDataObject::GetData(outputVector);
  this->UpdateProgress(0.0); // so that ParaView's progress bar moves on large volumes
  // The arrays by the rule the representation uses (FiberFieldArrays.h), from the first block
  // that has point arrays.
  const std::vector<fibersurfaces::FieldBlock> blocks = fibersurfaces::CollectFieldBlocks(input);
  std::string names[2];
  int associations[2];
  fibersurfaces::ResolveFiberArrays(this, blocks, true, names, associations);

  auto inputTree = vtkDataObjectTree::SafeDownCast(input);
  if (!inputTree)
  {
    auto image = vtkImageData::SafeDownCast(input);
    auto grid = vtkImageData::SafeDownCast(output);
    if (!image || !grid)
    {
      vtkErrorMacro(<< "Input is not image data.");
      return 0;
    }
    std::string why;
    if (!this->ComputeGrid(image, names, associations, grid, why))
    {
      vtkErrorMacro(<< why << ".");
      return 0;
    }
    this->UpdateProgress(1.0);
    return 1;
  }

  // The same tree, with a grid for every image block that has both arrays; the other leaves
  // stay empty, and one warning names them.
  auto outputTree = vtkDataObjectTree::SafeDownCast(output);
  outputTree->CopyStructure(inputTree);
  std::vector<std::pair<std::string, std::string>> skipped;
  std::size_t total = 0, done = 0;
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(inputTree->NewTreeIterator());
  it->VisitOnlyLeavesOn();
  it->TraverseSubTreeOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkDataObject* leaf = it->GetCurrentDataObject();
    if (!leaf || vtkDataObjectTree::SafeDownCast(leaf))
    {
      continue;
    }
    ++total;
  }
  std::size_t index = 0;
  const std::vector<fibersurfaces::FieldBlock> named = fibersurfaces::CollectFieldBlocks(input);
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkDataObject* leaf = it->GetCurrentDataObject();
    if (!leaf || vtkDataObjectTree::SafeDownCast(leaf))
    {
      continue;
    }
    const std::string name = index < named.size() ? named[index].Name : std::string("block");
    ++index;
    auto image = vtkImageData::SafeDownCast(leaf);
    if (!image)
    {
      skipped.emplace_back(name, std::string("not image data but ") + leaf->GetClassName());
      continue;
    }
    vtkNew<vtkImageData> grid;
    std::string why;
    if (!this->ComputeGrid(image, names, associations, grid, why))
    {
      skipped.emplace_back(name, why);
      continue;
    }
    outputTree->SetDataSet(it, grid);
    this->UpdateProgress(static_cast<double>(++done) / total);
  }
  if (!skipped.empty())
  {
    vtkWarningMacro(<< "Fiber Macrocell Grid: "
                    << fibersurfaces::DescribeSkippedBlocks(skipped, total)
                    << "; their blocks are left empty.");
  }
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkFiberMacrocellGrid::ComputeGrid(vtkImageData* input, const std::string names[2],
  const int associations[2], vtkImageData* output, std::string& why)
{
  vtkDataArray* fields[2] = { nullptr, nullptr };
  for (int c = 0; c < 2; ++c)
  {
    fields[c] = fibersurfaces::FindFieldArray(input, names[c], associations[c], why);
    if (!fields[c])
    {
      why = "Array " + std::to_string(c + 1) + " for the macrocells: " + why;
      return false;
    }
  }
  int dims[3];
  input->GetDimensions(dims);
  const auto layout = fibersurfaces::MacrocellLayout::Make(dims, this->MacrocellSize);

  // The filter reports data units, so pack (f1, f2) as doubles rather than normalised floats.
  // Infinities become NaN, which the reduction ignores: a macrocell's box holds its finite
  // values only, as the renderer's does.
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<double> pair(2 * static_cast<std::size_t>(n));
  for (int c = 0; c < 2; ++c)
  {
    const auto values = vtk::DataArrayValueRange<1>(fields[c]);
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double v = values[i];
        pair[2 * i + c] = std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
      }
    });
  }
  vtkNew<vtkDoubleArray> ranges;
  ranges->SetName("MacrocellRange");
  ranges->SetNumberOfComponents(4);
  ranges->SetComponentName(0, "Min1");
  ranges->SetComponentName(1, "Max1");
  ranges->SetComponentName(2, "Min2");
  ranges->SetComponentName(3, "Max2");
  ranges->SetNumberOfTuples(static_cast<vtkIdType>(layout.NumberOfMacrocells()));
  fibersurfaces::ComputeMacrocellRanges(pair.data(), layout, ranges->GetPointer(0));

  double spacing[3];
  input->GetSpacing(spacing);
  for (double& s : spacing)
  {
    s *= this->MacrocellSize;
  }
  output->SetExtent(0, layout.Cells[0], 0, layout.Cells[1], 0, layout.Cells[2]);
  // The first point of the input extent (which need not start at 0) is the output's origin.
  int extent[6];
  input->GetExtent(extent);
  double origin[3];
  input->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], origin);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  output->GetCellData()->AddArray(ranges);
  return true;
}

void vtkFiberMacrocellGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MacrocellSize: " << this->MacrocellSize << "\n";
}
