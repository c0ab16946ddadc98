// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberFieldPair.h"

#include "FiberFieldArrays.h"
#include "FiberRangeGeometry.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <limits>

namespace
{
struct PackWorker
{
  float* Out = nullptr;
  int Component = 0;
  double Min = 0.0;
  double HalfWidth = 0.5; // see FiberRangeMap::HalfWidth: no overflow for huge ranges
  float NonFiniteValue = std::numeric_limits<float>::quiet_NaN();

  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto values = vtk::DataArrayValueRange<1>(array);
    vtkSMPTools::For(0, values.size(), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double v = static_cast<double>(values[i]);
        this->Out[2 * i + this->Component] = std::isfinite(v)
          ? static_cast<float>((0.5 * v - 0.5 * this->Min) / this->HalfWidth)
          : this->NonFiniteValue;
      }
    });
  }
};
}

vtkStandardNewMacro(vtkFiberFieldPair);

vtkFiberFieldPair::vtkFiberFieldPair() = default;
vtkFiberFieldPair::~vtkFiberFieldPair() = default;

void vtkFiberFieldPair::SetField1(vtkDataArray* array)
{
  if (this->Field1 != array)
  {
    this->Field1 = array;
    this->Modified();
  }
}

void vtkFiberFieldPair::SetField2(vtkDataArray* array)
{
  if (this->Field2 != array)
  {
    this->Field2 = array;
    this->Modified();
  }
}

vtkDataArray* vtkFiberFieldPair::GetField1()
{
  return this->Field1;
}

vtkDataArray* vtkFiberFieldPair::GetField2()
{
  return this->Field2;
}

vtkFloatArray* vtkFiberFieldPair::GetOutput()
{
  return this->Output;
}

bool vtkFiberFieldPair::Update()
{
  vtkDataArray* fields[2] = { this->Field1, this->Field2 };
  vtkMTimeType inputTime = this->GetMTime();
  for (int c = 0; c < 2; ++c)
  {
    if (!fields[c])
    {
      vtkErrorMacro(<< "Field " << c + 1 << " is not set: a fiber surface needs two point arrays.");
      return false;
    }
    if (fields[c]->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro(<< "Field " << c + 1 << " ('"
                    << (fields[c]->GetName() ? fields[c]->GetName() : "") << "') has "
                    << fields[c]->GetNumberOfComponents()
                    << " components; fiber surfaces need single-component scalar arrays "
                       "(e.g. extract a magnitude or one component first).");
      return false;
    }
    inputTime = std::max(inputTime, fields[c]->GetMTime());
  }
  if (this->Field1->GetNumberOfTuples() != this->Field2->GetNumberOfTuples())
  {
    vtkErrorMacro(<< "The fields have different lengths (" << this->Field1->GetNumberOfTuples()
                  << " and " << this->Field2->GetNumberOfTuples() << " values).");
    return false;
  }
  if (this->Output && inputTime <= this->PackTime)
  {
    return true;
  }

  double* used[2] = { this->UsedRange1, this->UsedRange2 };
  const double* custom[2] = { this->Range1, this->Range2 };
  vtkIdType* nonFinite[2] = { &this->NumberOfNonFinite1, &this->NumberOfNonFinite2 };
  for (int c = 0; c < 2; ++c)
  {
    double range[2];
    *nonFinite[c] = fibersurfaces::ComputeFiniteRange(fields[c], range);
    if (*nonFinite[c] > 0)
    {
      vtkWarningMacro(<< "Field " << c + 1 << " has " << *nonFinite[c]
                      << " NaN or infinite values; they are treated as 'no data' (packed as "
                      << this->NonFiniteValue << ") and excluded from the range.");
    }
    if (this->UseCustomRanges)
    {
      range[0] = custom[c][0];
      range[1] = custom[c][1];
    }
    if (!(range[0] <= range[1]))
    {
      vtkWarningMacro(<< "Field " << c + 1 << " has no finite values; using the range [0, 1].");
      range[0] = 0.0;
      range[1] = 1.0;
    }
    else if (fibersurfaces::FiberRangeMap::IsConstantRange(range))
    {
      vtkWarningMacro(<< "Field " << c + 1 << " is constant (" << range[0]
                      << "): it packs to 0.5, and only polygons whose boundary passes through "
                         "that value give a surface.");
    }
    used[c][0] = range[0];
    used[c][1] = range[1];
  }

  const fibersurfaces::FiberRangeMap map =
    fibersurfaces::FiberRangeMap::FromDataRange(this->UsedRange1, this->UsedRange2);
  auto output = vtkSmartPointer<vtkFloatArray>::New();
  output->SetName("FiberFieldPair");
  output->SetNumberOfComponents(2);
  output->SetNumberOfTuples(this->Field1->GetNumberOfTuples());
  for (int c = 0; c < 2; ++c)
  {
    PackWorker worker;
    worker.Out = output->GetPointer(0);
    worker.Component = c;
    worker.Min = map.Min[c];
    worker.HalfWidth = map.HalfWidth[c];
    worker.NonFiniteValue = this->NonFiniteValue;
    if (!vtkArrayDispatch::Dispatch::Execute(fields[c], worker))
    {
      worker(fields[c]);
    }
  }
  this->Output = output;
  this->PackTime = inputTime;
  return true;
}

void vtkFiberFieldPair::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseCustomRanges: " << this->UseCustomRanges << "\n";
  os << indent << "Range1: " << this->Range1[0] << " " << this->Range1[1] << "\n";
  os << indent << "Range2: " << this->Range2[0] << " " << this->Range2[1] << "\n";
  os << indent << "UsedRange1: " << this->UsedRange1[0] << " " << this->UsedRange1[1] << "\n";
  os << indent << "UsedRange2: " << this->UsedRange2[0] << " " << this->UsedRange2[1] << "\n";
  os << indent << "NonFiniteValue: " << this->NonFiniteValue << "\n";
  os << indent << "NumberOfNonFinite1: " << this->NumberOfNonFinite1 << "\n";
  os << indent << "NumberOfNonFinite2: " << this->NumberOfNonFinite2 << "\n";
}
