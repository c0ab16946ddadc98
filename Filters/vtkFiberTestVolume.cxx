// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberTestVolume.h"

#include "FiberThreads.h"

#include "FiberTestFunctions.h"
#include "vtkFiberPolygonSet.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

vtkStandardNewMacro(vtkFiberTestVolume);

vtkFiberTestVolume::vtkFiberTestVolume()
  : OutputScalarType(VTK_FLOAT)
{
  this->SetNumberOfInputPorts(0);
}

vtkFiberTestVolume::~vtkFiberTestVolume() = default;

bool vtkFiberTestVolume::SetPresetByName(const char* name)
{
  fibersurfaces::TestPreset preset;
  if (!name || !fibersurfaces::TestPresetFromName(name, &preset))
  {
    vtkErrorMacro(<< "Unknown test volume preset '" << (name ? name : "(null)") << "'.");
    return false;
  }
  this->SetPreset(static_cast<int>(preset));
  return true;
}

const char* vtkFiberTestVolume::GetPresetName()
{
  return fibersurfaces::TestPresetName(static_cast<fibersurfaces::TestPreset>(this->Preset));
}

void vtkFiberTestVolume::GetDefaultPolygons(vtkFiberPolygonSet* polygons)
{
  if (!polygons)
  {
    return;
  }
  std::string error;
  if (!polygons->ReadFromString(fibersurfaces::TestPresetDefaultPolygons(
                                  static_cast<fibersurfaces::TestPreset>(this->Preset)),
        &error))
  {
    vtkErrorMacro(<< "Built-in polygons of preset " << this->GetPresetName() << ": " << error);
  }
}

void vtkFiberTestVolume::GetGeometry(double origin[3], double spacing[3]) const
{
  for (int a = 0; a < 3; ++a)
  {
    const int n = std::max(1, this->Dimensions[a]);
    origin[a] = n > 1 ? -1.0 : 0.0;
    spacing[a] = n > 1 ? 2.0 / (n - 1) : 1.0;
  }
}

int vtkFiberTestVolume::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6];
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = 0;
    extent[2 * a + 1] = std::max(1, this->Dimensions[a]) - 1;
  }
  double origin[3], spacing[3];
  this->GetGeometry(origin, spacing);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

namespace
{
/// Adds point arrays "f1" and "f2" of type ArrayT with the preset sampled at every point.
template <typename ArrayT>
void AddFields(vtkImageData* image, fibersurfaces::TestPreset preset)
{
  vtkNew<ArrayT> f1, f2;
  f1->SetName("f1");
  f2->SetName("f2");
  f1->SetNumberOfTuples(image->GetNumberOfPoints());
  f2->SetNumberOfTuples(image->GetNumberOfPoints());
  int extent[6];
  image->GetExtent(extent);
  const vtkIdType nx = extent[1] - extent[0] + 1;
  const vtkIdType ny = extent[3] - extent[2] + 1;
  const vtkIdType nz = extent[5] - extent[4] + 1;
  vtkSMPTools::For(0, nz, [&](vtkIdType zBegin, vtkIdType zEnd) {
    for (vtkIdType k = zBegin; k < zEnd; ++k)
    {
      for (vtkIdType j = 0; j < ny; ++j)
      {
        for (vtkIdType i = 0; i < nx; ++i)
        {
          double p[3], f[2];
          image->TransformIndexToPhysicalPoint(static_cast<int>(extent[0] + i),
            static_cast<int>(extent[2] + j), static_cast<int>(extent[4] + k), p);
          fibersurfaces::EvaluateTestPreset(preset, p, f);
          const vtkIdType id = (k * ny + j) * nx + i;
          f1->SetValue(id, static_cast<typename ArrayT::ValueType>(f[0]));
          f2->SetValue(id, static_cast<typename ArrayT::ValueType>(f[1]));
        }
      }
    }
  });
  image->GetPointData()->AddArray(f1);
  image->GetPointData()->AddArray(f2);
}
}

int vtkFiberTestVolume::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Threads for this pass without changing the process's vtkSMPTools backend.
  return fibersurfaces::OnPreferredSMPBackend(
    [&] { return this->RequestDataOnPreferredBackend(request, inputVector, outputVector); });
}

int vtkFiberTestVolume::RequestDataOnPreferredBackend(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  double origin[3], spacing[3];
  this->GetGeometry(origin, spacing);
  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  const auto preset = static_cast<fibersurfaces::TestPreset>(this->Preset);
  if (this->OutputScalarType == VTK_DOUBLE)
  {
    AddFields<vtkDoubleArray>(output, preset);
  }
  else
  {
    if (this->OutputScalarType != VTK_FLOAT)
    {
      vtkWarningMacro(<< "OutputScalarType must be VTK_FLOAT or VTK_DOUBLE; using float.");
    }
    AddFields<vtkFloatArray>(output, preset);
  }
  output->GetPointData()->SetActiveScalars("f1");
  return 1;
}

void vtkFiberTestVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Preset: " << this->GetPresetName() << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "OutputScalarType: " << this->OutputScalarType << "\n";
}
