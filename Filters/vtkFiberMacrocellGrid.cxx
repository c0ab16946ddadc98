// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberMacrocellGrid.h"

#include "FiberFieldArrays.h"
#include "FiberMacrocellGrid.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <limits>
#include <string>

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
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkFiberMacrocellGrid::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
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
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

int vtkFiberMacrocellGrid::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input)
  {
    vtkErrorMacro(<< "Input is not image data.");
    return 0;
  }
  // The arrays by the rule the representation uses (FiberFieldArrays.h).
  std::string names[2];
  int associations[2] = { vtkDataObject::FIELD_ASSOCIATION_POINTS,
    vtkDataObject::FIELD_ASSOCIATION_POINTS };
  for (int c = 0; c < 2; ++c)
  {
    vtkInformation* info = this->GetInputArrayInformation(c);
    if (info && info->Has(vtkDataObject::FIELD_NAME()))
    {
      names[c] = info->Get(vtkDataObject::FIELD_NAME());
    }
    if (info && info->Has(vtkDataObject::FIELD_ASSOCIATION()))
    {
      associations[c] = info->Get(vtkDataObject::FIELD_ASSOCIATION());
    }
  }
  fibersurfaces::ChooseFiberArrays(
    fibersurfaces::FieldCandidates(fibersurfaces::DescribeFieldArrays(input)), names);
  vtkDataArray* fields[2] = { nullptr, nullptr };
  for (int c = 0; c < 2; ++c)
  {
    std::string why;
    fields[c] = fibersurfaces::FindFieldArray(input, names[c], associations[c], why);
    if (!fields[c])
    {
      vtkErrorMacro(<< "Array " << c + 1 << " for the macrocells: " << why << ".");
      return 0;
    }
  }
  int dims[3];
  input->GetDimensions(dims);
  const auto layout = fibersurfaces::MacrocellLayout::Make(dims, this->MacrocellSize);

  // The filter reports data units, so pack (f1, f2) as doubles rather than normalised floats.
  // Infinities become NaN, which the reduction ignores: a macrocell's box holds its finite
  // values only, as the renderer's does.
  this->UpdateProgress(0.0); // so that ParaView's progress bar moves on large volumes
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
  this->UpdateProgress(0.4);
  fibersurfaces::ComputeMacrocellRanges(pair.data(), layout, ranges->GetPointer(0));
  this->UpdateProgress(0.9);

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
  this->UpdateProgress(1.0);
  return 1;
}

void vtkFiberMacrocellGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MacrocellSize: " << this->MacrocellSize << "\n";
}
