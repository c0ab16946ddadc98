// SPDX-License-Identifier: BSD-3-Clause
// vtkFiberSurfaceBlockMapper with a rank's part of composite data split over MPI ranks
// (issue 21): blocks with ghost cells merge with their ghost marks, and every block mapper
// gets the whole volume's extent in its own block's index frame.
#include "FiberRenderHelpers.h"

#include "FiberBlockTiling.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkFiberSurfaceBlockMapper.h"
#include "vtkPartitionedDataSet.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace
{
/// The 24^3 Revolution volume's points in `extent`, its cells from z index `ghostFrom` up
/// marked as ghost cells (none when negative): what a rank holding z [0, 11] of the volume
/// gets with ghost levels, cut into blocks.
vtkSmartPointer<vtkImageData> Block(vtkImageData* volume, std::array<int, 6> extent, int ghostFrom)
{
  auto block = vtkSmartPointer<vtkImageData>::New();
  block->ShallowCopy(volume);
  block->Crop(extent.data());
  if (ghostFrom >= 0)
  {
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    for (int k = extent[4]; k < extent[5]; ++k)
    {
      for (int c = 0; c < (extent[1] - extent[0]) * (extent[3] - extent[2]); ++c)
      {
        ghosts->InsertNextValue(k >= ghostFrom ? vtkDataSetAttributes::DUPLICATECELL : 0);
      }
    }
    block->GetCellData()->AddArray(ghosts);
  }
  return block;
}

struct BlockScene
{
  vtkNew<vtkFiberTestVolume> Source;
  vtkNew<vtkFiberPolygonSet> Polygons;
  vtkNew<vtkFiberSurfaceVolumeMapper> Prototype;
  vtkNew<vtkFiberSurfaceBlockMapper> Mapper;
  vtkNew<vtkPartitionedDataSet> Blocks;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;

  BlockScene()
  {
    this->Source->SetPreset(vtkFiberTestVolume::REVOLUTION);
    this->Source->SetDimensions(24, 24, 24);
    this->Source->GetDefaultPolygons(this->Polygons);
    this->Source->Update();
    this->Prototype->SetBackend(fibertest::TestBackend());
    this->Prototype->SetPolygons(this->Polygons);
    this->Mapper->SetPrototype(this->Prototype);
    this->Mapper->SetInputDataObject(this->Blocks);
    this->Volume->SetMapper(this->Mapper);
    this->Renderer->AddVolume(this->Volume);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(64, 64);
    this->Window->AddRenderer(this->Renderer);
  }
  vtkImageData* Volume24() { return this->Source->GetOutput(); }
  void Render()
  {
    this->Blocks->Modified();
    this->Renderer->ResetCamera();
    this->Window->Render();
  }
};
}

TEST(FiberSurfaceBlockMapper, BlocksWithGhostCellsMergeWithTheirGhostMarks)
{
  // Rank 0 of two holds z [0, 11] of the volume and 3 ghost levels above, cut into two
  // partitions along x that share the plane x = 11.
  BlockScene scene;
  scene.Blocks->SetPartition(0, Block(scene.Volume24(), { 0, 11, 0, 23, 0, 14 }, 11));
  scene.Blocks->SetPartition(1, Block(scene.Volume24(), { 11, 23, 0, 23, 0, 14 }, 11));
  scene.Render();
  ASSERT_TRUE(scene.Mapper->GetDrawsMergedBlocks());
  auto merged =
    vtkImageData::SafeDownCast(scene.Mapper->GetBlockMapper(0)->GetInputDataObject(0, 0));
  ASSERT_NE(merged, nullptr);
  int owned[6];
  // The merged image owns what the blocks own: its ghost cells are theirs (the merge used to
  // copy the drawn arrays only, so that the ghost points were drawn as owned).
  EXPECT_TRUE(fibersurfaces::OwnedPointExtent(merged, owned));
  const int expected[6] = { 0, 23, 0, 23, 0, 11 };
  EXPECT_TRUE(std::equal(owned, owned + 6, expected))
    << owned[0] << " " << owned[1] << " " << owned[2] << " " << owned[3] << " " << owned[4] << " "
    << owned[5];

  // One partition without ghost cells owns its upper layers too: the owned cells are no box,
  // and the blocks are drawn one by one, each with its own owned box.
  scene.Blocks->SetPartition(1, Block(scene.Volume24(), { 11, 23, 0, 23, 0, 14 }, -1));
  scene.Render();
  EXPECT_FALSE(scene.Mapper->GetDrawsMergedBlocks());
  EXPECT_EQ(scene.Mapper->GetNumberOfBlockMappers(), 2);
}

TEST(FiberSurfaceBlockMapper, EveryBlockMarchesTheWholeVolumeInItsOwnFrame)
{
  // The blocks of all ranks (here rank 0's two partitions and the other rank's slab above)
  // tile the volume; the block mappers get its whole extent in their blocks' frames, the
  // second block's index 0 lying 11 spacings along x from the first block's.
  BlockScene scene;
  scene.Mapper->MergeTilingBlocksOff();
  auto low = Block(scene.Volume24(), { 0, 11, 0, 23, 0, 14 }, 11);
  auto high = Block(scene.Volume24(), { 11, 23, 0, 23, 0, 14 }, 11);
  double origin[3];
  high->GetOrigin(origin);
  origin[0] += 11 * high->GetSpacing()[0];
  high->SetOrigin(origin);
  high->SetExtent(0, 12, 0, 23, 0, 14);
  auto above = Block(scene.Volume24(), { 0, 23, 0, 23, 11, 23 }, -1);
  std::vector<fibersurfaces::ImageBlockFrame> all;
  for (vtkImageData* block : { low.Get(), high.Get(), above.Get() })
  {
    all.push_back(fibersurfaces::DescribeImageBlock(block));
  }
  const fibersurfaces::BlockTiling tiling = fibersurfaces::DescribeBlockTiling(all);
  ASSERT_EQ(tiling.Kind, fibersurfaces::BlockTiling::TILES);
  scene.Mapper->SetBlockTiling(tiling);
  scene.Blocks->SetPartition(0, low);
  scene.Blocks->SetPartition(1, high);
  scene.Render();
  ASSERT_EQ(scene.Mapper->GetNumberOfBlockMappers(), 2);
  int whole[6];
  scene.Mapper->GetBlockMapper(0)->GetWholeExtent(whole);
  const int first[6] = { 0, 23, 0, 23, 0, 23 };
  EXPECT_TRUE(std::equal(whole, whole + 6, first));
  scene.Mapper->GetBlockMapper(1)->GetWholeExtent(whole);
  const int second[6] = { -11, 12, 0, 23, 0, 23 };
  EXPECT_TRUE(std::equal(whole, whole + 6, second))
    << whole[0] << " " << whole[1] << " " << whole[2] << " " << whole[3] << " " << whole[4] << " "
    << whole[5];
  // Blocks that are not pieces of one volume: none (each block is its own volume).
  scene.Mapper->SetBlockTiling(fibersurfaces::BlockTiling());
  scene.Render();
  scene.Mapper->GetBlockMapper(1)->GetWholeExtent(whole);
  EXPECT_GT(whole[0], whole[1]);
}
