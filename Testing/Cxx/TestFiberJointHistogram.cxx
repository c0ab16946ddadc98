// SPDX-License-Identifier: BSD-3-Clause
#include "FiberTestHelpers.h"
#include "vtkFiberJointHistogram.h"
#include "vtkFiberMacrocellGrid.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace
{
vtkSmartPointer<vtkImageData> TwoFieldImage(
  const std::vector<double>& a, const std::vector<double>& b)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(a.size()), 1, 1);
  vtkNew<vtkDoubleArray> f1, f2;
  f1->SetName("f1");
  f2->SetName("f2");
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    f1->InsertNextValue(a[i]);
    f2->InsertNextValue(b[i]);
  }
  image->GetPointData()->AddArray(f1);
  image->GetPointData()->AddArray(f2);
  return image;
}
}

TEST(JointHistogram, CountsMatchBruteForceBinning)
{
  std::mt19937 rng(3);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> a(5000), b(5000);
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    a[i] = gauss(rng);
    b[i] = 0.5 * a[i] + gauss(rng);
  }
  vtkNew<vtkFiberJointHistogram> histogram;
  histogram->SetInputData(TwoFieldImage(a, b));
  histogram->SetNumberOfBins(16, 8);
  histogram->Update();
  vtkImageData* out = histogram->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  ASSERT_EQ(dims[0], 16);
  ASSERT_EQ(dims[1], 8);

  const double lo1 = *std::min_element(a.begin(), a.end());
  const double hi1 = *std::max_element(a.begin(), a.end());
  const double lo2 = *std::min_element(b.begin(), b.end());
  const double hi2 = *std::max_element(b.begin(), b.end());
  // Bins [lo + k w, lo + (k + 1) w), the maximum in the last bin.
  std::vector<double> expected(16 * 8, 0.0);
  const double w1 = (hi1 - lo1) / 16, w2 = (hi2 - lo2) / 8;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const int x = a[i] == hi1 ? 15 : static_cast<int>(std::floor((a[i] - lo1) * (1.0 / w1)));
    const int y = b[i] == hi2 ? 7 : static_cast<int>(std::floor((b[i] - lo2) * (1.0 / w2)));
    expected[y * 16 + x] += 1;
  }
  vtkDataArray* count = out->GetPointData()->GetArray("Count");
  vtkDataArray* logCount = out->GetPointData()->GetArray("LogCount");
  ASSERT_NE(count, nullptr);
  ASSERT_NE(logCount, nullptr);
  double total = 0.0;
  int mismatches = 0;
  for (int i = 0; i < 16 * 8; ++i)
  {
    total += count->GetTuple1(i);
    mismatches += count->GetTuple1(i) != expected[i];
    EXPECT_NEAR(logCount->GetTuple1(i), std::log10(1.0 + count->GetTuple1(i)), 1e-12);
  }
  EXPECT_EQ(total, 5000.0);
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(histogram->GetMaximumCount(), *std::max_element(expected.begin(), expected.end()));
  EXPECT_STREQ(out->GetPointData()->GetScalars()->GetName(), "LogCount");

  // Points sit at bin centres in data units.
  EXPECT_NEAR(out->GetOrigin()[0], lo1 + 0.5 * (hi1 - lo1) / 16, 1e-12);
  EXPECT_NEAR(out->GetSpacing()[1], (hi2 - lo2) / 8, 1e-12);
  vtkDataArray* range = out->GetFieldData()->GetArray("FiberRange1");
  ASSERT_NE(range, nullptr);
  EXPECT_EQ(range->GetTuple1(1), hi1);
}

TEST(JointHistogram, NonFiniteSamplesAreSkippedAndConstantFieldsBinned)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  vtkNew<vtkFiberJointHistogram> histogram;
  histogram->SetInputData(TwoFieldImage(
    { 0.0, 1.0, nan, 0.5, std::numeric_limits<double>::infinity() }, { 2.0, 2.0, 2.0, 2.0, 2.0 }));
  histogram->SetNumberOfBins(4, 4);
  histogram->LogScaleOff();
  histogram->Update();
  EXPECT_EQ(histogram->GetNumberOfNonFinite(), 2);
  vtkDataArray* count = histogram->GetOutput()->GetPointData()->GetArray("Count");
  double total = 0.0;
  for (int i = 0; i < 16; ++i)
  {
    total += count->GetTuple1(i);
  }
  EXPECT_EQ(total, 3.0);
  // The constant field 2.0 sits in the middle of its widened range: rows 1|2 boundary,
  // so all samples fall in one row.
  int rowsUsed = 0;
  for (int y = 0; y < 4; ++y)
  {
    double row = 0.0;
    for (int x = 0; x < 4; ++x)
    {
      row += count->GetTuple1(y * 4 + x);
    }
    rowsUsed += row > 0;
  }
  EXPECT_EQ(rowsUsed, 1);
  EXPECT_STREQ(histogram->GetOutput()->GetPointData()->GetScalars()->GetName(), "Count");
}

TEST(JointHistogram, CustomRangeDropsOutsideValues)
{
  vtkNew<vtkFiberJointHistogram> histogram;
  histogram->SetInputData(TwoFieldImage({ -5.0, 0.25, 0.75, 5.0 }, { 0.25, 0.25, 0.75, 0.75 }));
  histogram->SetNumberOfBins(2, 2);
  histogram->UseCustomRangesOn();
  histogram->SetRange1(0.0, 1.0);
  histogram->SetRange2(0.0, 1.0);
  histogram->Update();
  vtkDataArray* count = histogram->GetOutput()->GetPointData()->GetArray("Count");
  EXPECT_EQ(count->GetTuple1(0), 1.0); // (0.25, 0.25)
  EXPECT_EQ(count->GetTuple1(3), 1.0); // (0.75, 0.75)
  EXPECT_EQ(count->GetTuple1(1) + count->GetTuple1(2), 0.0);
}

TEST(JointHistogram, MissingArraysAreReported)
{
  vtkNew<vtkFiberJointHistogram> histogram;
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(histogram);
  histogram->SetInputData(TwoFieldImage({ 0.0, 1.0 }, { 0.0, 1.0 }));
  histogram->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "nope");
  histogram->Update();
  EXPECT_TRUE(messages->ErrorContains(
    "Array 2 for the joint histogram: the input has no point array named 'nope'"));
}

TEST(JointHistogram, ArraysShorterThanTheGridAreRefusedByBothFilters)
{
  // 64 points, 10 values: refused with both lengths, nothing read past the end.
  auto image = TwoFieldImage(std::vector<double>(10, 0.5), std::vector<double>(10, 0.25));
  image->SetDimensions(4, 4, 4);
  vtkNew<vtkFiberJointHistogram> histogram;
  vtkNew<vtkFiberMacrocellGrid> grid;
  for (vtkAlgorithm* filter :
    { static_cast<vtkAlgorithm*>(histogram), static_cast<vtkAlgorithm*>(grid) })
  {
    vtkNew<fibertest::MessageCollector> messages;
    messages->Attach(filter);
    filter->SetInputDataObject(image);
    filter->Update();
    EXPECT_TRUE(
      messages->ErrorContains("point array 'f1' holds 10 values but the dataset has 64 points"))
      << filter->GetClassName();
  }
}

// ParaView's progress bar follows vtkAlgorithm progress: both filters report it, from 0 to 1.
TEST(JointHistogram, BothFiltersReportProgressFromZeroToOne)
{
  vtkNew<vtkFiberJointHistogram> histogram;
  vtkNew<vtkFiberMacrocellGrid> grid;
  std::vector<double> a(27), b(27);
  for (int i = 0; i < 27; ++i)
  {
    a[i] = i;
    b[i] = 27 - i;
  }
  vtkSmartPointer<vtkImageData> image = TwoFieldImage(a, b);
  image->SetDimensions(3, 3, 3);
  for (vtkAlgorithm* filter :
    { static_cast<vtkAlgorithm*>(histogram), static_cast<vtkAlgorithm*>(grid) })
  {
    std::vector<double> seen;
    vtkNew<vtkCallbackCommand> progress;
    progress->SetClientData(&seen);
    progress->SetCallback([](vtkObject* caller, unsigned long, void* clientData, void*) {
      static_cast<std::vector<double>*>(clientData)
        ->push_back(static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
    filter->AddObserver(vtkCommand::ProgressEvent, progress);
    filter->SetInputDataObject(image);
    filter->Update();
    ASSERT_GE(seen.size(), 3u) << filter->GetClassName();
    EXPECT_EQ(seen.front(), 0.0);
    EXPECT_EQ(seen.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  }
}
