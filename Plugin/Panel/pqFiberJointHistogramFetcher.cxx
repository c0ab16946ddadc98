// SPDX-License-Identifier: BSD-3-Clause
#include "pqFiberJointHistogramFetcher.h"

#include "FiberArrayInformation.h"
#include "vtkFiberJointHistogram.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkPointData.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"

#include <cmath>
#include <string>
#include <vector>

pqFiberJointHistogramFetcher::pqFiberJointHistogramFetcher() = default;

pqFiberJointHistogramFetcher::~pqFiberJointHistogramFetcher() = default;

void pqFiberJointHistogramFetcher::Release()
{
  this->Mover = nullptr;
  this->Reduction = nullptr;
  this->Histogram = nullptr;
  this->Input = nullptr;
}

bool pqFiberJointHistogramFetcher::ResolveArrays(vtkPVDataInformation* info,
  const std::string requested[2], const int associations[2], std::string resolved[2],
  std::string& error)
{
  // The representation's rule and words (FiberFieldArrays.h), on the data information.
  const fibersurfaces::FieldArraysInfo arrays = fibersurfaces::DescribeFieldArrays(info);
  std::string names[2] = { requested[0], requested[1] };
  fibersurfaces::ChooseFiberArrays(fibersurfaces::FieldCandidates(arrays), names);
  for (int c = 0; c < 2; ++c)
  {
    const int association =
      requested[c].empty() ? vtkDataObject::FIELD_ASSOCIATION_POINTS : associations[c];
    const std::string why = fibersurfaces::CheckFieldArray(arrays, names[c], association);
    if (!why.empty())
    {
      error = "FiberArray" + std::to_string(c + 1) + ": " + why + ".";
      return false;
    }
    resolved[c] = names[c];
  }
  return true;
}

vtkSmartPointer<vtkImageData> pqFiberJointHistogramFetcher::Fetch(
  vtkSMProxy* representation, int bins, std::string names[2], std::string& error)
{
  error.clear();
  if (!representation || !representation->GetProperty("Input") ||
    !representation->GetProperty("FiberArray1") || !representation->GetProperty("FiberArray2"))
  {
    error = "not a Fiber Surface representation (no Input / FiberArray1 / FiberArray2).";
    return nullptr;
  }
  vtkSMPropertyHelper inputHelper(representation, "Input");
  auto input = vtkSMSourceProxy::SafeDownCast(inputHelper.GetAsProxy());
  const unsigned int port = inputHelper.GetOutputPort();
  if (!input)
  {
    error = "the representation has no input.";
    return nullptr;
  }
  vtkPVDataInformation* info = input->GetDataInformation(port);
  if (!info || !info->DataSetTypeIsA("vtkImageData"))
  {
    error = "the input is not image data.";
    return nullptr;
  }

  std::string requested[2];
  int associations[2];
  for (int c = 0; c < 2; ++c)
  {
    vtkSMPropertyHelper helper(representation, c == 0 ? "FiberArray1" : "FiberArray2");
    const char* name = helper.GetInputArrayNameToProcess();
    requested[c] = name ? name : "";
    associations[c] = helper.GetInputArrayAssociation();
  }
  if (!ResolveArrays(info, requested, associations, names, error))
  {
    return nullptr;
  }

  // Global finite ranges: every rank bins over the same range, so the counts can be summed.
  double ranges[2][2];
  for (int c = 0; c < 2; ++c)
  {
    vtkPVArrayInformation* array =
      info->GetArrayInformation(names[c].c_str(), vtkDataObject::FIELD_ASSOCIATION_POINTS);
    array->GetComponentFiniteRange(0, ranges[c]);
    if (!(ranges[c][0] <= ranges[c][1]))
    {
      error = "'" + names[c] + "' has no finite values.";
      return nullptr;
    }
  }

  if (this->Input != input || this->InputPort != port || !this->Mover)
  {
    this->Release();
    vtkSMSessionProxyManager* pxm = representation->GetSessionProxyManager();
    this->Histogram.TakeReference(
      vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "FiberJointHistogram")));
    this->Reduction.TakeReference(
      vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "ReductionFilter")));
    this->Mover.TakeReference(
      vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("filters", "ClientServerMoveData")));
    if (!this->Histogram || !this->Reduction || !this->Mover)
    {
      this->Release();
      error = "could not create the histogram proxies (is the FiberSurfaces plugin loaded on "
              "the server?).";
      return nullptr;
    }
    vtkSMPropertyHelper(this->Histogram, "Input").Set(input, port);
    vtkSMPropertyHelper(this->Histogram, "LogScale").Set(0);
    vtkSMPropertyHelper(this->Histogram, "UseCustomRanges").Set(1);
    vtkSMPropertyHelper(this->Reduction, "Input").Set(this->Histogram);
    vtkSMPropertyHelper(this->Reduction, "PostGatherHelperName").Set("vtkImageMathematics");
    vtkSMPropertyHelper(this->Mover, "Input").Set(this->Reduction);
    vtkSMPropertyHelper(this->Mover, "OutputDataType").Set(VTK_IMAGE_DATA);
    this->Input = input;
    this->InputPort = port;
  }
  vtkSMPropertyHelper(this->Histogram, "Array1")
    .SetInputArrayToProcess(vtkDataObject::FIELD_ASSOCIATION_POINTS, names[0].c_str());
  vtkSMPropertyHelper(this->Histogram, "Array2")
    .SetInputArrayToProcess(vtkDataObject::FIELD_ASSOCIATION_POINTS, names[1].c_str());
  const int numberOfBins[2] = { bins, bins };
  vtkSMPropertyHelper(this->Histogram, "NumberOfBins").Set(numberOfBins, 2);
  vtkSMPropertyHelper(this->Histogram, "Range1").Set(ranges[0], 2);
  vtkSMPropertyHelper(this->Histogram, "Range2").Set(ranges[1], 2);
  this->Histogram->UpdateVTKObjects();
  this->Reduction->UpdateVTKObjects();
  this->Mover->UpdateVTKObjects();
  this->Mover->UpdatePipeline();

  auto mover = vtkAlgorithm::SafeDownCast(this->Mover->GetClientSideObject());
  auto moved = vtkImageData::SafeDownCast(mover ? mover->GetOutputDataObject(0) : nullptr);
  vtkDataArray* counts = moved ? moved->GetPointData()->GetScalars() : nullptr;
  if (!counts)
  {
    counts = moved ? moved->GetPointData()->GetArray("Count") : nullptr;
  }
  int dims[3] = { 0, 0, 0 };
  if (moved)
  {
    moved->GetDimensions(dims);
  }
  if (!counts || dims[0] != bins || dims[1] != bins ||
    counts->GetNumberOfTuples() != static_cast<vtkIdType>(bins) * bins)
  {
    error = "the server produced no histogram (see the output messages).";
    return nullptr;
  }

  // A clean copy in vtkFiberJointHistogram's layout (the reduction may have dropped the
  // other arrays and the field data).
  return vtkFiberJointHistogram::FromCounts(moved);
}
