// SPDX-License-Identifier: BSD-3-Clause
// Composite data spread over ranks (issue 21): whether image blocks are pieces of one
// volume (FiberBlockTiling.h), that volume's extent in each block's frame, and the one rule
// that counts each point once over blocks and ranks (CountedPointExtent).
#include "FiberBlockTiling.h"
#include "FiberFieldArrays.h"
#include "FiberTestHelpers.h"

#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
using fibersurfaces::BlockTiling;
using fibersurfaces::ImageBlockFrame;

/// A block of points `extent` whose cells outside the point box `owned` are ghost cells
/// (no ghost array when `owned` is null), with `origin` (index 0's position), spacing 0.5.
vtkSmartPointer<vtkImageData> Block(
  const std::vector<int>& extent, const std::vector<int>* owned = nullptr, double originX = 0.0)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(extent[0], extent[1], extent[2], extent[3], extent[4], extent[5]);
  image->SetSpacing(0.5, 0.5, 0.5);
  image->SetOrigin(originX, -1.0, 2.0);
  if (owned)
  {
    fibertest::MarkGhostCellsOutside(image, owned->data());
  }
  return image;
}

std::vector<ImageBlockFrame> Frames(const std::vector<vtkSmartPointer<vtkImageData>>& blocks)
{
  std::vector<ImageBlockFrame> frames;
  for (const auto& block : blocks)
  {
    frames.push_back(fibersurfaces::DescribeImageBlock(block));
  }
  return frames;
}

/// The points the blocks count once between them (CountedPointExtent of each block's whole
/// extent), or -1 when the blocks do not tile.
long CountedPoints(const std::vector<vtkSmartPointer<vtkImageData>>& blocks)
{
  const BlockTiling tiling = fibersurfaces::DescribeBlockTiling(Frames(blocks));
  long points = 0;
  for (const auto& block : blocks)
  {
    int whole[6], counted[6];
    tiling.WholeExtentOf(fibersurfaces::DescribeImageBlock(block), whole);
    fibersurfaces::CountedPointExtent(block, whole, counted);
    long n = 1;
    for (int a = 0; a < 3; ++a)
    {
      n *= std::max(0, counted[2 * a + 1] - counted[2 * a] + 1);
    }
    points += n;
  }
  return tiling.Kind == BlockTiling::TILES ? points : -1;
}
}

TEST(BlockTiling, SlabsSharingTheirBorderPlanesTileOneVolume)
{
  // Three ranks' slabs of z [0, 47], as ParaView cuts a 10 x 10 x 48 volume.
  const std::vector<vtkSmartPointer<vtkImageData>> slabs = { Block({ 0, 9, 0, 9, 0, 15 }),
    Block({ 0, 9, 0, 9, 15, 31 }), Block({ 0, 9, 0, 9, 31, 47 }) };
  const BlockTiling tiling = fibersurfaces::DescribeBlockTiling(Frames(slabs));
  ASSERT_EQ(tiling.Kind, BlockTiling::TILES);
  const int whole[6] = { 0, 9, 0, 9, 0, 47 };
  EXPECT_TRUE(std::equal(whole, whole + 6, tiling.WholeExtent));
  EXPECT_EQ(CountedPoints(slabs), 10 * 10 * 48);
  // The frames travel between ranks as doubles.
  double packed[ImageBlockFrame::PackedSize];
  fibersurfaces::DescribeImageBlock(slabs[1]).Pack(packed);
  const ImageBlockFrame back = ImageBlockFrame::Unpack(packed);
  EXPECT_EQ(back.Extent[4], 15);
  EXPECT_EQ(back.Owned[5], 31);
  EXPECT_EQ(back.Origin[2], 2.0);
  EXPECT_EQ(back.Spacing[0], 0.5);
}

TEST(BlockTiling, BlocksWithTheirOwnOriginsGetTheWholeExtentInTheirFrames)
{
  // The upper half's index 0 lies 5 spacings along x from the lower half's: its extent
  // [0, 5] is [5, 10] in the lower half's frame.
  const std::vector<vtkSmartPointer<vtkImageData>> halves = { Block({ 0, 5, 0, 3, 0, 3 }),
    Block({ 0, 5, 0, 3, 0, 3 }, nullptr, 2.5) };
  const BlockTiling tiling = fibersurfaces::DescribeBlockTiling(Frames(halves));
  ASSERT_EQ(tiling.Kind, BlockTiling::TILES);
  int whole[6];
  tiling.WholeExtentOf(fibersurfaces::DescribeImageBlock(halves[0]), whole);
  EXPECT_EQ(whole[0], 0);
  EXPECT_EQ(whole[1], 10);
  tiling.WholeExtentOf(fibersurfaces::DescribeImageBlock(halves[1]), whole);
  EXPECT_EQ(whole[0], -5);
  EXPECT_EQ(whole[1], 5);
  EXPECT_EQ(whole[5], 3);
  EXPECT_EQ(CountedPoints(halves), 11 * 4 * 4);
}

TEST(BlockTiling, GhostCellsOfBlocksSplitOverRanksAreCountedOnce)
{
  // Group Datasets over a volume split on 2 ranks: each rank's block arrives with 3 ghost
  // levels, z [0, 26] owning [0, 23] and [20, 47] owning [23, 47]. Their data overlap; their
  // owned cells tile the volume, and the points are counted once (counting each block's
  // points, as the default polygon's histogram did, counts z 20 to 26 twice).
  const std::vector<int> low = { 0, 9, 0, 9, 0, 23 }, high = { 0, 9, 0, 9, 23, 47 };
  const std::vector<vtkSmartPointer<vtkImageData>> blocks = { Block({ 0, 9, 0, 9, 0, 26 }, &low),
    Block({ 0, 9, 0, 9, 20, 47 }, &high) };
  const BlockTiling tiling = fibersurfaces::DescribeBlockTiling(Frames(blocks));
  ASSERT_EQ(tiling.Kind, BlockTiling::TILES);
  EXPECT_EQ(tiling.WholeExtent[4], 0);
  EXPECT_EQ(tiling.WholeExtent[5], 47);
  EXPECT_EQ(CountedPoints(blocks), 10 * 10 * 48);
  int whole[6], counted[6];
  tiling.WholeExtentOf(fibersurfaces::DescribeImageBlock(blocks[0]), whole);
  fibersurfaces::CountedPointExtent(blocks[0], whole, counted);
  EXPECT_EQ(counted[4], 0);
  EXPECT_EQ(counted[5], 22); // its owned top plane is the next block's
}

TEST(BlockTiling, GapsOverlapsAndOtherLatticesAreNotPiecesOfOneVolume)
{
  EXPECT_EQ(fibersurfaces::DescribeBlockTiling({}).Kind, BlockTiling::NO_BLOCKS);
  // One block is the whole volume.
  EXPECT_EQ(CountedPoints({ Block({ 0, 4, 0, 4, 0, 4 }) }), 125);
  // Points that abut without a shared plane leave the cells between them out.
  EXPECT_EQ(fibersurfaces::DescribeBlockTiling(
              Frames({ Block({ 0, 4, 0, 4, 0, 4 }), Block({ 5, 9, 0, 4, 0, 4 }) }))
              .Kind,
    BlockTiling::NOT_TILING);
  // Overlapping blocks hold some cells twice.
  EXPECT_EQ(fibersurfaces::DescribeBlockTiling(
              Frames({ Block({ 0, 6, 0, 4, 0, 4 }), Block({ 4, 9, 0, 4, 0, 4 }) }))
              .Kind,
    BlockTiling::NOT_TILING);
  // Ghost points beyond every owned box.
  const std::vector<int> owned = { 0, 4, 0, 4, 0, 3 };
  EXPECT_EQ(
    fibersurfaces::DescribeBlockTiling(Frames({ Block({ 0, 4, 0, 4, 0, 4 }, &owned) })).Kind,
    BlockTiling::NOT_TILING);
  // Half a spacing off the lattice, another spacing, another direction.
  EXPECT_EQ(fibersurfaces::DescribeBlockTiling(
              Frames({ Block({ 0, 4, 0, 4, 0, 4 }), Block({ 4, 9, 0, 4, 0, 4 }, nullptr, 0.25) }))
              .Kind,
    BlockTiling::OTHER_LATTICES);
  auto coarse = Block({ 4, 9, 0, 4, 0, 4 });
  coarse->SetSpacing(0.5, 0.5, 0.6);
  EXPECT_EQ(
    fibersurfaces::DescribeBlockTiling(Frames({ Block({ 0, 4, 0, 4, 0, 4 }), coarse })).Kind,
    BlockTiling::OTHER_LATTICES);
  auto turned = Block({ 4, 9, 0, 4, 0, 4 });
  turned->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
  EXPECT_EQ(
    fibersurfaces::DescribeBlockTiling(Frames({ Block({ 0, 4, 0, 4, 0, 4 }), turned })).Kind,
    BlockTiling::OTHER_LATTICES);
  // Blocks that are not such pieces get no whole extent: each is counted whole.
  const BlockTiling apart = fibersurfaces::DescribeBlockTiling(
    Frames({ Block({ 0, 4, 0, 4, 0, 4 }), Block({ 5, 9, 0, 4, 0, 4 }) }));
  int whole[6];
  apart.WholeExtentOf(fibersurfaces::DescribeImageBlock(Block({ 0, 4, 0, 4, 0, 4 })), whole);
  EXPECT_GT(whole[0], whole[1]);
}

TEST(BlockTiling, OnePlaneThickPiecesCountNothingInsideTheWholeExtent)
{
  // The one rule (CountedPointExtent) for the ranges' counts, the default polygon's histogram
  // and Fiber Joint Histogram: a piece one plane thick inside the whole extent holds no cells,
  // its plane is also the next piece's, and it counts nothing (the default polygon's
  // histogram and CountedPointExtent used to disagree here).
  const int whole[6] = { 0, 9, 0, 9, 0, 47 };
  int counted[6];
  fibersurfaces::CountedPointExtent(Block({ 0, 9, 0, 9, 23, 23 }), whole, counted);
  EXPECT_GT(counted[4], counted[5]);
  // At the whole extent's top face it is the last plane: counted.
  fibersurfaces::CountedPointExtent(Block({ 0, 9, 0, 9, 47, 47 }), whole, counted);
  EXPECT_EQ(counted[4], 47);
  EXPECT_EQ(counted[5], 47);
  // A flat volume (a 2D image) counts its plane.
  const int flat[6] = { 0, 9, 0, 9, 5, 5 };
  fibersurfaces::CountedPointExtent(Block({ 0, 9, 0, 9, 5, 5 }), flat, counted);
  EXPECT_EQ(counted[4], 5);
  EXPECT_EQ(counted[5], 5);
  // Among slabs that tile the volume, such a piece leaves the tiling and the count alone.
  EXPECT_EQ(CountedPoints({ Block({ 0, 9, 0, 9, 0, 23 }), Block({ 0, 9, 0, 9, 23, 23 }),
              Block({ 0, 9, 0, 9, 23, 47 }) }),
    10 * 10 * 48);
  // 2D blocks that tile a flat volume.
  EXPECT_EQ(CountedPoints({ Block({ 0, 4, 0, 9, 5, 5 }), Block({ 4, 9, 0, 9, 5, 5 }) }), 10 * 10);
}
