// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberFieldPair.h"

#include "FiberFieldArrays.h"
#include "FiberRangeGeometry.h"

#include "vtkArrayDispatch.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#if defined(__linux__)
#include <sys/mman.h> // madvise
#endif

namespace
{
/**
 * Asks Linux to back a large buffer that is about to be written with transparent huge pages
 * (where the system leaves them to madvise, as Debian does): the first write of a 512^3 pair
 * (1 GiB) otherwise takes a page fault every 4 KiB, most of its packing time in a virtual
 * machine. A hint: nothing changes where it is refused or elsewhere.
 */
void AdviseHugePages(void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = 2u << 20;
  if (bytes < 4 * huge)
  {
    return;
  }
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
#else
  (void)data;
  (void)bytes;
#endif
}

struct PackWorker
{
  // Both components in one pass: the interleaved output is written once, cache line by cache
  // line, and the values without data are counted on the way.
  float* Out = nullptr;
  double Min[2] = { 0.0, 0.0 };
  double HalfWidth[2] = { 0.5, 0.5 }; // see FiberRangeMap::HalfWidth: no overflow for huge ranges
  float NonFiniteValue = std::numeric_limits<float>::quiet_NaN();
  vtkIdType NonFinite[2] = { 0, 0 };

  template <typename Array1, typename Array2>
  void operator()(Array1* array1, Array2* array2)
  {
    const auto values1 = vtk::DataArrayValueRange<1>(array1);
    const auto values2 = vtk::DataArrayValueRange<1>(array2);
    struct Count
    {
      vtkIdType Bad[2] = { 0, 0 };
    };
    vtkSMPThreadLocal<Count> counts;
    vtkSMPTools::For(0, values1.size(), [&](vtkIdType begin, vtkIdType end) {
      Count& count = counts.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double v[2] = { static_cast<double>(values1[i]), static_cast<double>(values2[i]) };
        for (int c = 0; c < 2; ++c)
        {
          const bool finite = std::isfinite(v[c]);
          count.Bad[c] += !finite;
          this->Out[2 * i + c] = finite
            ? static_cast<float>((0.5 * v[c] - 0.5 * this->Min[c]) / this->HalfWidth[c])
            : this->NonFiniteValue;
        }
      }
    });
    for (const Count& count : counts)
    {
      this->NonFinite[0] += count.Bad[0];
      this->NonFinite[1] += count.Bad[1];
    }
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
  // A pass over both arrays follows (seconds on large volumes): observers can say so.
  this->InvokeEvent(vtkCommand::StartEvent);

  double* used[2] = { this->UsedRange1, this->UsedRange2 };
  const double* custom[2] = { this->Range1, this->Range2 };
  vtkIdType* nonFinite[2] = { &this->NumberOfNonFinite1, &this->NumberOfNonFinite2 };
  for (int c = 0; c < 2; ++c)
  {
    double range[2];
    if (this->UseCustomRanges)
    {
      // The caller's (global) ranges: no pass over the data for them; the values without
      // data are counted while packing.
      range[0] = custom[c][0];
      range[1] = custom[c][1];
    }
    else
    {
      *nonFinite[c] = fibersurfaces::ComputeFiniteRange(fields[c], range);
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
  AdviseHugePages(output->GetPointer(0), sizeof(float) * 2 * output->GetNumberOfTuples());
  PackWorker worker;
  worker.Out = output->GetPointer(0);
  for (int c = 0; c < 2; ++c)
  {
    worker.Min[c] = map.Min[c];
    worker.HalfWidth[c] = map.HalfWidth[c];
  }
  worker.NonFiniteValue = this->NonFiniteValue;
  // Typed loops for float and double (the usual fields); other types through vtkDataArray.
  using Reals =
    vtkArrayDispatch::Dispatch2ByValueType<vtkArrayDispatch::Reals, vtkArrayDispatch::Reals>;
  if (!Reals::Execute(this->Field1, this->Field2, worker))
  {
    worker(this->Field1.GetPointer(), this->Field2.GetPointer());
  }
  for (int c = 0; c < 2; ++c)
  {
    *nonFinite[c] = worker.NonFinite[c];
    if (*nonFinite[c] > 0 && this->ReportNonFinite)
    {
      vtkWarningMacro(<< "Field " << c + 1 << " has " << *nonFinite[c]
                      << " NaN or infinite values; they are treated as 'no data' (packed as "
                      << this->NonFiniteValue << ") and excluded from the range.");
    }
  }
  this->Output = output;
  this->PackTime = inputTime;
  this->InvokeEvent(vtkCommand::EndEvent);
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
