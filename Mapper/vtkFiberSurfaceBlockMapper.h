// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberSurfaceBlockMapper
 * @brief Draws the fiber surfaces of composite data (image blocks) block by block, as ParaView's
 * Volume representation does with vtkMultiBlockVolumeMapper.
 *
 * One vtkFiberSurfaceVolumeMapper per image block of the input (a vtkPartitionedDataSet or
 * any other vtkDataObjectTree), all drawing into the same vtkVolume, sorted back to front so
 * that translucent polygons composite correctly across blocks (each block's mapper writes the
 * depth of its first opaque hit, so opaque surfaces occlude across blocks either way). Every
 * block mapper copies its settings from one prototype mapper (the representation's) before
 * each render: the same arrays, the same global ranges, the same vtkFiberPolygonSet (shared,
 * so a polygon edit reaches every block), the same marching and shading parameters.
 *
 * Blocks that are pieces of one volume (the same lattice: spacing, direction, origins a whole
 * number of spacings apart; extents that cover a box point for point, as ExtractSubset halves
 * sharing a plane or a reader's partitions: a box covered cell for cell) are drawn as that
 * volume (MergeTilingBlocks, on
 * by default): one image of the arrays the mapper reads, copied once per data change, so that
 * no crossing is lost or doubled at the shared planes and the shading there is the whole
 * volume's. The copy costs the arrays' memory once more. Blocks with a gap between them (cells
 * no block holds, as between blocks whose points abut without a shared plane) or of other
 * lattices are drawn block by block: nothing is drawn in the gap. Blocks with ghost cells (a
 * rank's part of composite data split over MPI ranks) merge with their ghost marks: a cell of
 * the image is a ghost where no block owns it, so the image owns what the blocks own; when
 * the owned cells do not form a box, the blocks are drawn block by block.
 *
 * Composite data spread over MPI ranks: each rank's blocks are pieces of the volume that all
 * ranks' blocks tile (SetBlockTiling, from the representation), and the block mappers march
 * that volume's grid, as MPI pieces of an image do (DESIGN.md section 8).
 *
 * A subclass of vtkMultiBlockVolumeMapper only so that ParaView's vtkPVLODVolume renders it
 * (its CanRender accepts that class for composite input); the superclass's own block mappers
 * are never created.
 */
#ifndef vtkFiberSurfaceBlockMapper_h
#define vtkFiberSurfaceBlockMapper_h

#include "FiberBlockTiling.h"          // for BlockTiling
#include "FiberSurfacesMapperModule.h" // for export macro
#include "vtkMultiBlockVolumeMapper.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkWeakPointer.h"  // for vtkWeakPointer

#include <string> // for std::string
#include <vector> // for std::vector

class vtkFiberSurfaceVolumeMapper;
class vtkImageData;

class FIBERSURFACESMAPPER_EXPORT vtkFiberSurfaceBlockMapper : public vtkMultiBlockVolumeMapper
{
public:
  static vtkFiberSurfaceBlockMapper* New();
  vtkTypeMacro(vtkFiberSurfaceBlockMapper, vtkMultiBlockVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The mapper whose settings (arrays, ranges, polygons, parameters) every block copies.
  void SetPrototype(vtkFiberSurfaceVolumeMapper* prototype);
  vtkFiberSurfaceVolumeMapper* GetPrototype();
  ///@}

  ///@{
  /// Draw blocks that tile one volume as that volume (default on; see the class comment).
  vtkSetMacro(MergeTilingBlocks, bool);
  vtkGetMacro(MergeTilingBlocks, bool);
  vtkBooleanMacro(MergeTilingBlocks, bool);
  ///@}
  /// Whether the last render drew the blocks merged into one image.
  bool GetDrawsMergedBlocks() const { return this->Merged != nullptr; }

  /**
   * The volume the blocks are pieces of, as the representation found it over all ranks'
   * blocks (fibersurfaces::DescribeBlockTiling; ParaView gives composite input no whole
   * extent). With TILES every block mapper gets that whole extent in its own block's index
   * frame (vtkFiberSurfaceVolumeMapper::SetWholeExtent), as an image piece gets the
   * pipeline's: blocks march the whole volume's fixed-step grid and share out the brackets at
   * shared faces through their ghost points. Otherwise (the default) each block is a volume
   * of its own. Read at each render: no Modified.
   */
  void SetBlockTiling(const fibersurfaces::BlockTiling& tiling) { this->Tiling = tiling; }
  const fibersurfaces::BlockTiling& GetBlockTiling() const { return this->Tiling; }

  /// The block mappers of the last render, in the input's block order (one when merged).
  int GetNumberOfBlockMappers() const { return static_cast<int>(this->Mappers.size()); }
  vtkFiberSurfaceVolumeMapper* GetBlockMapper(int block);

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkFiberSurfaceBlockMapper();
  ~vtkFiberSurfaceBlockMapper() override;

private:
  vtkFiberSurfaceBlockMapper(const vtkFiberSurfaceBlockMapper&) = delete;
  void operator=(const vtkFiberSurfaceBlockMapper&) = delete;

  /// One mapper per non-empty image block (reused while the blocks stay the same objects).
  void UpdateBlockMappers();
  /// A block's mapper reported set-up progress: reported as this mapper's.
  void OnBlockProgress(vtkObject* caller, unsigned long event, void* data);
  /// Copies the prototype's settings into `mapper` (setters that do not modify on no change).
  void CopySettings(vtkFiberSurfaceVolumeMapper* mapper);

  vtkWeakPointer<vtkFiberSurfaceVolumeMapper> Prototype;
  std::vector<vtkSmartPointer<vtkFiberSurfaceVolumeMapper>> Mappers;
  std::vector<vtkImageData*> Blocks; // drawn (the merged image alone when merged)
  bool MergeTilingBlocks = true;
  vtkSmartPointer<vtkImageData> Merged;
  std::vector<vtkImageData*> MergedFrom; // the blocks and arrays Merged was made of
  std::vector<std::string> MergedArrays;
  vtkMTimeType MergedTime = 0;
  fibersurfaces::BlockTiling Tiling;
};

#endif
