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
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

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

/// A 9 x 7 x 6 volume (spacing 0.5, origin (1, -2, 0.25)) of two fields with few repeated
/// values, so that a point counted twice or left out changes some bin.
vtkSmartPointer<vtkImageData> Volume()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(0, 8, 0, 6, 0, 5);
  image->SetSpacing(0.5, 0.5, 0.5);
  image->SetOrigin(1.0, -2.0, 0.25);
  vtkNew<vtkDoubleArray> f1, f2;
  f1->SetName("f1");
  f2->SetName("f2");
  for (int k = 0; k <= 5; ++k)
  {
    for (int j = 0; j <= 6; ++j)
    {
      for (int i = 0; i <= 8; ++i)
      {
        f1->InsertNextValue(std::sin(0.9 * i + 0.4 * j) + 0.3 * k);
        f2->InsertNextValue(std::cos(0.7 * j - 0.5 * k) * (1.0 + 0.1 * i));
      }
    }
  }
  image->GetPointData()->AddArray(f1);
  image->GetPointData()->AddArray(f2);
  return image;
}

/// The points `extent` of `whole` (its indices kept), as Extract Subset cuts a block; the
/// cells outside the point box `owned` marked ghost cells (none when `owned` is empty), as
/// ParaView's ghost levels leave them. With `rebase`, the block's index 0 is its first point
/// (the origin moved there), as a block with its own origin.
vtkSmartPointer<vtkImageData> Piece(vtkImageData* whole, const std::array<int, 6>& extent,
  const std::vector<int>& owned = {}, bool rebase = false)
{
  auto piece = vtkSmartPointer<vtkImageData>::New();
  piece->DeepCopy(whole);
  piece->Crop(extent.data());
  if (!owned.empty())
  {
    fibertest::MarkGhostCellsOutside(piece, owned.data());
  }
  if (rebase)
  {
    double origin[3];
    const int first[3] = { extent[0], extent[2], extent[4] };
    piece->TransformIndexToPhysicalPoint(first, origin);
    piece->SetExtent(0, extent[1] - extent[0], 0, extent[3] - extent[2], 0, extent[5] - extent[4]);
    piece->SetOrigin(origin);
  }
  return piece;
}

/// The 8 x 8 counts of Fiber Joint Histogram over `input`, binned over the ranges of
/// Volume()'s fields (so that any inputs share their bins).
std::vector<double> JointCounts(vtkDataObject* input, bool gather = false)
{
  vtkSmartPointer<vtkImageData> whole = Volume();
  double r1[2], r2[2];
  whole->GetPointData()->GetArray("f1")->GetRange(r1);
  whole->GetPointData()->GetArray("f2")->GetRange(r2);
  vtkNew<vtkFiberJointHistogram> histogram;
  histogram->SetInputDataObject(input);
  histogram->SetNumberOfBins(8, 8);
  histogram->UseCustomRangesOn();
  histogram->SetRange1(r1);
  histogram->SetRange2(r2);
  histogram->SetGatherBlocksOverRanks(gather);
  histogram->Update();
  std::vector<double> counts;
  vtkDataArray* count = histogram->GetOutput()->GetPointData()->GetArray("Count");
  for (vtkIdType i = 0; count && i < count->GetNumberOfTuples(); ++i)
  {
    counts.push_back(count->GetTuple1(i));
  }
  return counts;
}

double Total(const std::vector<double>& counts)
{
  double total = 0.0;
  for (double c : counts)
  {
    total += c;
  }
  return total;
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

// Blocks that are pieces of one volume (DescribeBlockTiling: TILES) count each point once,
// as the whole volume: shared border planes once, ghost points not at all, however the blocks
// are nested, on whatever index frame.
TEST(CompositeFilters, JointHistogramOfTilingBlocksIsTheWholeVolumes)
{
  vtkSmartPointer<vtkImageData> whole = Volume();
  const std::vector<double> expected = JointCounts(whole);
  ASSERT_EQ(Total(expected), 9.0 * 7 * 6);

  // Two Extract Subset halves sharing the plane x = 4, grouped (Group Datasets).
  vtkNew<vtkMultiBlockDataSet> halves;
  halves->SetBlock(0, Piece(whole, { 0, 4, 0, 6, 0, 5 }));
  halves->SetBlock(1, Piece(whole, { 4, 8, 0, 6, 0, 5 }));
  std::vector<double> counts = JointCounts(halves);
  EXPECT_EQ(Total(counts), 9.0 * 7 * 6) << "two halves sharing a plane";
  EXPECT_EQ(counts, expected) << "two halves sharing a plane";

  // Three slabs along z sharing two planes, one of them a block with its own origin, as a
  // vtkPartitionedDataSet inside a vtkPartitionedDataSetCollection; the property that gathers over
  // ranks on, with no controller (one process).
  vtkNew<vtkPartitionedDataSet> slabs;
  slabs->SetPartition(0, Piece(whole, { 0, 8, 0, 6, 0, 2 }));
  slabs->SetPartition(1, Piece(whole, { 0, 8, 0, 6, 2, 3 }, {}, true));
  slabs->SetPartition(2, Piece(whole, { 0, 8, 0, 6, 3, 5 }));
  vtkNew<vtkPartitionedDataSetCollection> nested;
  nested->SetPartitionedDataSet(0, slabs);
  counts = JointCounts(nested, true);
  EXPECT_EQ(Total(counts), 9.0 * 7 * 6) << "three slabs";
  EXPECT_EQ(counts, expected) << "three slabs";

  // Two blocks with ghost cells, as ParaView delivers a rank's piece with ghost levels: y
  // [0, 4] owning [0, 3] and [2, 6] owning [3, 6]. Their points overlap in y 2 to 4.
  vtkNew<vtkPartitionedDataSet> ghosted;
  ghosted->SetPartition(0, Piece(whole, { 0, 8, 0, 4, 0, 5 }, { 0, 8, 0, 3, 0, 5 }));
  ghosted->SetPartition(1, Piece(whole, { 0, 8, 2, 6, 0, 5 }, { 0, 8, 3, 6, 0, 5 }));
  counts = JointCounts(ghosted);
  EXPECT_EQ(Total(counts), 9.0 * 7 * 6) << "blocks with ghost cells";
  EXPECT_EQ(counts, expected) << "blocks with ghost cells";
}

// Blocks that do not tile one volume are counted whole, each point of each block, as before.
TEST(CompositeFilters, JointHistogramOfBlocksThatDoNotTileCountsEachBlockWhole)
{
  vtkSmartPointer<vtkImageData> whole = Volume();
  const auto sum = [](const std::vector<vtkSmartPointer<vtkImageData>>& blocks) {
    std::vector<double> total(64, 0.0);
    for (const auto& block : blocks)
    {
      const std::vector<double> counts = JointCounts(block);
      for (std::size_t i = 0; i < counts.size() && i < total.size(); ++i)
      {
        total[i] += counts[i];
      }
    }
    return total;
  };
  // A gap: x [0, 3] and [5, 8] leave the cells between x 3 and 5 to no block.
  const std::vector<vtkSmartPointer<vtkImageData>> gap = { Piece(whole, { 0, 3, 0, 6, 0, 5 }),
    Piece(whole, { 5, 8, 0, 6, 0, 5 }) };
  // An overlap: x [0, 5] and [3, 8], no ghost cells.
  const std::vector<vtkSmartPointer<vtkImageData>> overlap = { Piece(whole, { 0, 5, 0, 6, 0, 5 }),
    Piece(whole, { 3, 8, 0, 6, 0, 5 }) };
  // Blocks of different spacings.
  const std::vector<vtkSmartPointer<vtkImageData>> lattices = { Piece(whole, { 0, 4, 0, 6, 0, 5 }),
    Piece(whole, { 4, 8, 0, 6, 0, 5 }) };
  lattices[1]->SetSpacing(0.25, 0.5, 0.5);
  const double points[3] = { 2.0 * 4 * 7 * 6, 2.0 * 6 * 7 * 6, 2.0 * 5 * 7 * 6 };
  int c = 0;
  for (const auto* blocks : { &gap, &overlap, &lattices })
  {
    vtkNew<vtkMultiBlockDataSet> group;
    for (unsigned int b = 0; b < blocks->size(); ++b)
    {
      group->SetBlock(b, (*blocks)[b]);
    }
    const std::vector<double> counts = JointCounts(group);
    EXPECT_EQ(Total(counts), points[c]) << "case " << c;
    EXPECT_EQ(counts, sum(*blocks)) << "case " << c;
    ++c;
  }
}
