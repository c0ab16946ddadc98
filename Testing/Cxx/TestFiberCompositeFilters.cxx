// SPDX-License-Identifier: BSD-3-Clause
// Composite inputs to the two filters: one joint histogram over all blocks, macrocells block by
// block with the block structure kept, and blocks without the arrays (or not images) skipped
// with one warning that names them.
#include "FiberTestHelpers.h"
#include "vtkFiberJointHistogram.h"
#include "vtkFiberMacrocellGrid.h"

#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
/// An n^3 image with f1 = x + offset, f2 = y * z (point index units), named arrays f1, f2.
vtkSmartPointer<vtkImageData> Block(int n, double offset)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  vtkNew<vtkDoubleArray> f1, f2;
  f1->SetName("f1");
  f2->SetName("f2");
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        f1->InsertNextValue(i + offset);
        f2->InsertNextValue(j * k);
      }
    }
  }
  image->GetPointData()->AddArray(f1);
  image->GetPointData()->AddArray(f2);
  return image;
}

/// Two image blocks, a polydata block named "sphere" and an image without the arrays.
vtkSmartPointer<vtkMultiBlockDataSet> Blocks()
{
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  blocks->SetBlock(0, Block(5, 0.0));
  blocks->SetBlock(1, Block(4, 10.0));
  vtkNew<vtkPolyData> sphere;
  blocks->SetBlock(2, sphere);
  blocks->GetMetaData(2u)->Set(vtkCompositeDataSet::NAME(), "sphere");
  vtkNew<vtkImageData> bare;
  bare->SetDimensions(3, 3, 3);
  blocks->SetBlock(3, bare);
  blocks->GetMetaData(3u)->Set(vtkCompositeDataSet::NAME(), "bare");
  return blocks;
}
}

TEST(CompositeFilters, OneJointHistogramOverAllBlocks)
{
  vtkNew<vtkFiberJointHistogram> histogram;
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(histogram);
  histogram->SetInputData(Blocks());
  histogram->SetNumberOfBins(7, 5);
  histogram->Update();
  vtkImageData* output = histogram->GetOutput();
  ASSERT_NE(output, nullptr);
  ASSERT_TRUE(messages->Errors.empty());
  vtkDataArray* count = output->GetPointData()->GetArray("Count");
  ASSERT_NE(count, nullptr);

  // The ranges cover both blocks: f1 in [0, 13], f2 in [0, 16].
  vtkDataArray* range1 = output->GetFieldData()->GetArray("FiberRange1");
  vtkDataArray* range2 = output->GetFieldData()->GetArray("FiberRange2");
  EXPECT_EQ(range1->GetTuple1(0), 0.0);
  EXPECT_EQ(range1->GetTuple1(1), 13.0);
  EXPECT_EQ(range2->GetTuple1(1), 16.0);
  // Every point of both image blocks is counted once, and each bin holds the points that
  // fall into it, summed over the blocks (brute force).
  std::vector<double> expected(7 * 5, 0.0);
  const vtkSmartPointer<vtkImageData> images[2] = { Block(5, 0.0), Block(4, 10.0) };
  for (vtkImageData* block : images)
  {
    vtkDataArray* a = block->GetPointData()->GetArray("f1");
    vtkDataArray* b = block->GetPointData()->GetArray("f2");
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      const int i1 = std::min(6, static_cast<int>(a->GetTuple1(i) / 13.0 * 7));
      const int i2 = std::min(4, static_cast<int>(b->GetTuple1(i) / 16.0 * 5));
      expected[i1 + 7 * i2] += 1.0;
    }
  }
  double total = 0.0;
  for (vtkIdType i = 0; i < count->GetNumberOfTuples(); ++i)
  {
    EXPECT_EQ(count->GetTuple1(i), expected[i]) << "bin " << i;
    total += count->GetTuple1(i);
  }
  EXPECT_EQ(total, 125.0 + 64.0);
  // One warning naming both skipped blocks and why.
  ASSERT_EQ(messages->Warnings.size(), 1u);
  EXPECT_TRUE(messages->WarningContains(
    "2 of 4 blocks are skipped: 'sphere' (Array 1: the input has no point arrays at all"));
  EXPECT_TRUE(messages->WarningContains("'bare' (Array 1: the input has no point arrays at all"));
  EXPECT_STREQ(histogram->GetUsedArray1(), "f1");
  EXPECT_STREQ(histogram->GetUsedArray2(), "f2");
}

TEST(CompositeFilters, MacrocellGridKeepsTheBlockStructure)
{
  vtkNew<vtkFiberMacrocellGrid> grid;
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(grid);
  grid->SetMacrocellSize(2);
  grid->SetInputData(Blocks());
  grid->Update();
  auto output = vtkMultiBlockDataSet::SafeDownCast(grid->GetOutputDataObject(0));
  ASSERT_NE(output, nullptr);
  ASSERT_EQ(output->GetNumberOfBlocks(), 4u);
  EXPECT_EQ(output->GetBlock(2), nullptr);
  EXPECT_EQ(output->GetBlock(3), nullptr);
  // Each image block's grid is the grid of that image alone.
  for (unsigned int b = 0; b < 2; ++b)
  {
    auto cells = vtkImageData::SafeDownCast(output->GetBlock(b));
    ASSERT_NE(cells, nullptr);
    vtkNew<vtkFiberMacrocellGrid> alone;
    alone->SetMacrocellSize(2);
    alone->SetInputData(b == 0 ? Block(5, 0.0) : Block(4, 10.0));
    alone->Update();
    vtkDataArray* got = cells->GetCellData()->GetArray("MacrocellRange");
    vtkDataArray* want = alone->GetOutput()->GetCellData()->GetArray("MacrocellRange");
    ASSERT_NE(got, nullptr);
    ASSERT_EQ(got->GetNumberOfTuples(), want->GetNumberOfTuples());
    for (vtkIdType i = 0; i < got->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < 4; ++c)
      {
        EXPECT_EQ(got->GetComponent(i, c), want->GetComponent(i, c));
      }
    }
  }
  ASSERT_EQ(messages->Warnings.size(), 1u);
  EXPECT_TRUE(messages->WarningContains("'sphere' (not image data but vtkPolyData)"));
  EXPECT_TRUE(messages->WarningContains(
    "'bare' (Array 1 for the macrocells: the input has no point arrays at all"));

  // A partitioned dataset stays one.
  vtkNew<vtkPartitionedDataSet> partitions;
  partitions->SetPartition(0, Block(3, 0.0));
  partitions->SetPartition(1, Block(3, 1.0));
  grid->SetInputData(partitions);
  grid->Update();
  auto parts = vtkPartitionedDataSet::SafeDownCast(grid->GetOutputDataObject(0));
  ASSERT_NE(parts, nullptr);
  EXPECT_EQ(parts->GetNumberOfPartitions(), 2u);
  EXPECT_NE(vtkImageData::SafeDownCast(parts->GetPartition(1)), nullptr);
}
