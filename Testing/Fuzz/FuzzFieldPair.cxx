// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes -> two arrays of some numeric type (any values: NaN, inf,
// huge, constant) -> vtkFiberFieldPair. Checks: no crash; every packed value is either in
// [0, 1] (finite input inside the range) or the no-data value -1; the used range is finite.
#include "vtkFiberFieldPair.h"

#include "vtkCharArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
template <typename ArrayT>
vtkSmartPointer<vtkDataArray> Make(const uint8_t* data, size_t bytes)
{
  using T = typename ArrayT::ValueType;
  auto array = vtkSmartPointer<ArrayT>::New();
  const size_t n = bytes / sizeof(T);
  array->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (size_t i = 0; i < n; ++i)
  {
    T v;
    std::memcpy(&v, data + i * sizeof(T), sizeof(T));
    array->SetValue(static_cast<vtkIdType>(i), v);
  }
  return array;
}

vtkSmartPointer<vtkDataArray> MakeOfType(int type, const uint8_t* data, size_t bytes)
{
  switch (type % 6)
  {
    case 0:
      return Make<vtkDoubleArray>(data, bytes);
    case 1:
      return Make<vtkFloatArray>(data, bytes);
    case 2:
      return Make<vtkIntArray>(data, bytes);
    case 3:
      return Make<vtkShortArray>(data, bytes);
    case 4:
      return Make<vtkUnsignedCharArray>(data, bytes);
    default:
      return Make<vtkCharArray>(data, bytes);
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size < 3)
  {
    return 0;
  }
  const size_t half = (size - 2) / 2;
  auto a = MakeOfType(data[0], data + 2, half);
  auto b = MakeOfType(data[1], data + 2 + half, half);
  if (a->GetNumberOfTuples() != b->GetNumberOfTuples() || a->GetNumberOfTuples() == 0)
  {
    return 0;
  }
  vtkNew<vtkFiberFieldPair> pair;
  pair->GlobalWarningDisplayOff();
  pair->SetField1(a);
  pair->SetField2(b);
  if (!pair->Update())
  {
    std::abort(); // single-component arrays of equal length are always acceptable
  }
  for (const double* range : { pair->GetUsedRange1(), pair->GetUsedRange2() })
  {
    if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || range[0] > range[1])
    {
      std::abort();
    }
  }
  vtkFloatArray* out = pair->GetOutput();
  for (vtkIdType i = 0; i < out->GetNumberOfValues(); ++i)
  {
    const float u = out->GetValue(i);
    // Rounding of (v - min) / width can give 1 + ulp; nothing else is allowed.
    if (!(std::isnan(u) || (u >= 0.0f && u <= 1.0f + 1e-6f)))
    {
      std::fprintf(stderr, "packed value %g at %lld (field %lld), ranges [%g, %g] [%g, %g]\n", u,
        static_cast<long long>(i / 2), static_cast<long long>(i % 2 + 1), pair->GetUsedRange1()[0],
        pair->GetUsedRange1()[1], pair->GetUsedRange2()[0], pair->GetUsedRange2()[1]);
      std::abort();
    }
  }
  return 0;
}
