// SPDX-License-Identifier: BSD-3-Clause
#include "FiberTestHelpers.h"
#include "vtkFiberFieldPair.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace
{
template <typename ArrayT>
vtkSmartPointer<ArrayT> Make(std::vector<typename ArrayT::ValueType> values, const char* name = "x")
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  for (auto v : values)
  {
    array->InsertNextValue(v);
  }
  return array;
}
}

TEST(FieldPair, PacksAnyNumericTypeNormalised)
{
  vtkNew<vtkFiberFieldPair> pair;
  pair->SetField1(Make<vtkUnsignedCharArray>({ 0, 255, 51 }));
  pair->SetField2(Make<vtkIntArray>({ -10, 10, 0 }));
  ASSERT_TRUE(pair->Update());
  vtkFloatArray* out = pair->GetOutput();
  ASSERT_EQ(out->GetNumberOfComponents(), 2);
  EXPECT_STREQ(out->GetName(), "FiberFieldPair");
  EXPECT_FLOAT_EQ(out->GetTypedComponent(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(out->GetTypedComponent(1, 0), 1.0f);
  EXPECT_FLOAT_EQ(out->GetTypedComponent(2, 0), 0.2f);
  EXPECT_FLOAT_EQ(out->GetTypedComponent(0, 1), 0.0f);
  EXPECT_FLOAT_EQ(out->GetTypedComponent(2, 1), 0.5f);
  EXPECT_EQ(pair->GetUsedRange2()[0], -10.0);
}

TEST(FieldPair, KeepsPrecisionOfLargeOffsets)
{
  // 1e6 + 1e-3 * noise: float32 of the raw values would quantise to steps of 0.0625.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(0.0, 1.0);
  std::vector<double> raw(1000);
  for (double& v : raw)
  {
    v = 1e6 + 1e-3 * noise(rng);
  }
  raw[0] = 1e6; // pin the range to [1e6, 1e6 + 1e-3]
  raw[1] = 1e6 + 1e-3;
  vtkNew<vtkFiberFieldPair> pair;
  pair->SetField1(Make<vtkDoubleArray>(raw));
  pair->SetField2(Make<vtkDoubleArray>(raw));
  ASSERT_TRUE(pair->Update());
  const double lo = pair->GetUsedRange1()[0];
  const double width = pair->GetUsedRange1()[1] - lo;
  double worst = 0.0;
  for (std::size_t i = 0; i < raw.size(); ++i)
  {
    const double expected = (raw[i] - lo) / width;
    worst = std::max(worst, std::abs(pair->GetOutput()->GetTypedComponent(i, 0) - expected));
  }
  // Float rounding of a value in [0, 1], plus the double rounding of 1e6 + 1e-3 * x
  // (ulp(1e6) = 1.2e-10, i.e. 1.2e-7 of the 1e-3 range).
  EXPECT_LT(worst, 3e-7);
}

TEST(FieldPair, ConstantFieldPacksToHalfWithAWarning)
{
  vtkNew<vtkFiberFieldPair> pair;
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(pair);
  pair->SetField1(Make<vtkFloatArray>({ 3.0f, 3.0f, 3.0f }));
  pair->SetField2(Make<vtkFloatArray>({ 0.0f, 1.0f, 2.0f }));
  ASSERT_TRUE(pair->Update());
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_FLOAT_EQ(pair->GetOutput()->GetTypedComponent(i, 0), 0.5f);
  }
  EXPECT_TRUE(messages->WarningContains("Field 1 is constant"));
}

TEST(FieldPair, NonFiniteValuesAreCountedExcludedAndMarked)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  vtkNew<vtkFiberFieldPair> pair;
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(pair);
  pair->SetField1(Make<vtkDoubleArray>({ 1.0, nan, 3.0, inf, -inf }));
  pair->SetField2(Make<vtkDoubleArray>({ 0.0, 1.0, 2.0, 3.0, 4.0 }));
  ASSERT_TRUE(pair->Update());
  EXPECT_EQ(pair->GetNumberOfNonFinite1(), 3);
  EXPECT_EQ(pair->GetNumberOfNonFinite2(), 0);
  EXPECT_EQ(pair->GetUsedRange1()[0], 1.0);
  EXPECT_EQ(pair->GetUsedRange1()[1], 3.0);
  vtkFloatArray* out = pair->GetOutput();
  EXPECT_TRUE(std::isnan(out->GetTypedComponent(1, 0)));
  EXPECT_TRUE(std::isnan(out->GetTypedComponent(3, 0)));
  EXPECT_TRUE(std::isnan(out->GetTypedComponent(4, 0)));
  EXPECT_FLOAT_EQ(out->GetTypedComponent(2, 0), 1.0f);
  EXPECT_TRUE(messages->WarningContains("3 NaN or infinite values"));

  // All non-finite: a warning and the fallback range.
  pair->SetField1(Make<vtkDoubleArray>({ nan, nan, nan, nan, nan }));
  ASSERT_TRUE(pair->Update());
  EXPECT_TRUE(messages->WarningContains("no finite values"));
}

TEST(FieldPair, HugeRangesDoNotOverflow)
{
  // [-1e308, 1e308] is wider than the largest double: (v - min) / width would be inf / inf.
  // (Found by the FuzzFieldPair libFuzzer target.)
  vtkNew<vtkFiberFieldPair> pair;
  pair->SetField1(Make<vtkDoubleArray>({ -1e308, 0.0, 1e308, 5e307 }));
  pair->SetField2(Make<vtkDoubleArray>({ 0.0, 1.0, 2.0, 3.0 }));
  ASSERT_TRUE(pair->Update());
  vtkFloatArray* out = pair->GetOutput();
  EXPECT_EQ(out->GetTypedComponent(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(out->GetTypedComponent(1, 0), 0.5f);
  EXPECT_EQ(out->GetTypedComponent(2, 0), 1.0f);
  EXPECT_FLOAT_EQ(out->GetTypedComponent(3, 0), 0.75f);
}

TEST(FieldPair, CustomGlobalRanges)
{
  vtkNew<vtkFiberFieldPair> pair;
  pair->SetField1(Make<vtkFloatArray>({ 0.0f, 5.0f }));
  pair->SetField2(Make<vtkFloatArray>({ 0.0f, 5.0f }));
  pair->UseCustomRangesOn();
  pair->SetRange1(0.0, 10.0);
  pair->SetRange2(-5.0, 5.0);
  ASSERT_TRUE(pair->Update());
  EXPECT_FLOAT_EQ(pair->GetOutput()->GetTypedComponent(1, 0), 0.5f);
  EXPECT_FLOAT_EQ(pair->GetOutput()->GetTypedComponent(1, 1), 1.0f);
  EXPECT_FLOAT_EQ(pair->GetOutput()->GetTypedComponent(0, 1), 0.5f);
}

TEST(FieldPair, RefusesBadInput)
{
  vtkNew<vtkFiberFieldPair> pair;
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(pair);
  EXPECT_FALSE(pair->Update());
  EXPECT_TRUE(messages->ErrorContains("Field 1 is not set"));

  auto vectors = vtkSmartPointer<vtkFloatArray>::New();
  vectors->SetName("velocity");
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(2);
  pair->SetField1(vectors);
  pair->SetField2(Make<vtkFloatArray>({ 0.0f, 1.0f }));
  EXPECT_FALSE(pair->Update());
  EXPECT_TRUE(messages->ErrorContains("'velocity') has 3 components"));

  pair->SetField1(Make<vtkFloatArray>({ 0.0f, 1.0f, 2.0f }));
  EXPECT_FALSE(pair->Update());
  EXPECT_TRUE(messages->ErrorContains("different lengths"));
  EXPECT_EQ(pair->GetOutput(), nullptr);
}

TEST(FieldPair, RepacksWhenAnArrayChanges)
{
  vtkNew<vtkFiberFieldPair> pair;
  auto a = Make<vtkFloatArray>({ 0.0f, 1.0f, 2.0f });
  pair->SetField1(a);
  pair->SetField2(Make<vtkFloatArray>({ 0.0f, 1.0f, 2.0f }));
  ASSERT_TRUE(pair->Update());
  vtkFloatArray* first = pair->GetOutput();
  ASSERT_TRUE(pair->Update());
  EXPECT_EQ(pair->GetOutput(), first); // nothing changed: same array
  a->SetValue(1, 2.0f);
  a->Modified();
  ASSERT_TRUE(pair->Update());
  EXPECT_FLOAT_EQ(pair->GetOutput()->GetTypedComponent(1, 0), 1.0f);
}
