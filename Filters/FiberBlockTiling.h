// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberBlockTiling.h
 * @brief Whether the image blocks of composite data (on one process or spread over MPI ranks)
 * are pieces of one volume, and that volume's extent.
 *
 * ParaView gives composite input no whole extent and no per-block owned box. The
 * representation and Fiber Joint Histogram gather every block's lattice and extents over the
 * ranks (GatherBlockTiling: ImageBlockFrame, packed as doubles), and every rank decides alike
 * from the same list (DescribeBlockTiling): the blocks are pieces of one volume when they lie on
 * one lattice (the same spacing and direction, origins a whole number of spacings apart) and their
 * owned boxes (the points of their non-ghost cells, OwnedPointExtent) tile a box cell for cell,
 * each cell in exactly one box (pieces share their border planes). That box's extent is the
 * whole extent the block mappers march (the whole volume's fixed-step grid) and the points
 * are counted against (CountedPointExtent), as for the pieces of a split image.
 */
#ifndef FiberBlockTiling_h
#define FiberBlockTiling_h

#include "FiberSurfacesFiltersModule.h" // for export macro

#include <vector>

class vtkImageData;
class vtkMultiProcessController;

namespace fibersurfaces
{
/// One image block's lattice and point extents.
struct FIBERSURFACESFILTERS_EXPORT ImageBlockFrame
{
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Direction[9] = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
  int Extent[6] = { 0, -1, 0, -1, 0, -1 }; // its points, ghost points included
  int Owned[6] = { 0, -1, 0, -1, 0, -1 };  // the points of its non-ghost cells

  /// Doubles per block in a gather (Pack, Unpack).
  static constexpr int PackedSize = 27;
  void Pack(double* to) const;
  static ImageBlockFrame Unpack(const double* from);
};

/// `image`'s frame (Owned from OwnedPointExtent: the extent itself without ghost cells).
FIBERSURFACESFILTERS_EXPORT ImageBlockFrame DescribeImageBlock(vtkImageData* image);
/// `image`'s lattice alone (origin, spacing, direction; the extents left empty): all that
/// BlockTiling::WholeExtentOf reads, without the scan of the ghost cells.
FIBERSURFACESFILTERS_EXPORT ImageBlockFrame DescribeImageLattice(vtkImageData* image);

/**
 * The offset of the index frame of a grid with `origin`, `spacing` and `direction` in the
 * index frame whose point 0 lies at `reference` (the same spacing and direction): the index
 * in the reference frame of the grid's point 0, per axis. False when the grids are not on one
 * lattice (spacing or direction differ, or the origin lies off the reference's lattice).
 */
FIBERSURFACESFILTERS_EXPORT bool LatticeOffset(const ImageBlockFrame& reference,
  const double origin[3], const double spacing[3], const double direction[9], int offset[3]);

/// What DescribeBlockTiling found.
struct FIBERSURFACESFILTERS_EXPORT BlockTiling
{
  enum Kinds
  {
    NO_BLOCKS,      // nothing to describe
    OTHER_LATTICES, // some block lies on another lattice
    NOT_TILING,     // one lattice, but the owned boxes leave gaps or overlap
    TILES           // pieces of one volume
  };
  Kinds Kind = NO_BLOCKS;
  /// With TILES: the volume's point extent (the union of the blocks' extents, ghost points
  /// included), in the index frame of the first block (Frame).
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  ImageBlockFrame Frame;

  /// The whole extent in the index frame of a block on the same lattice (empty when the
  /// blocks do not tile or the block is on another lattice).
  void WholeExtentOf(const ImageBlockFrame& block, int extent[6]) const;
};

/**
 * Whether `blocks` (every block of every rank, in one order on every rank) are pieces of one
 * volume: one lattice, and owned boxes that cover a box cell for cell with no cell in two
 * boxes. Boxes flat along an axis on which the whole box has cells hold no cells: they tile
 * nothing there and are left out of the check (their points lie in the other boxes). O(n^2)
 * in the number of blocks, independent of their sizes.
 */
FIBERSURFACESFILTERS_EXPORT BlockTiling DescribeBlockTiling(
  const std::vector<ImageBlockFrame>& blocks);

/**
 * DescribeBlockTiling of the image blocks of every rank of `controller` (`images` on this
 * one), gathered in rank order, so that every rank gets the same list and the same answer.
 * `ranksWithBlocks` (when given): how many ranks hold blocks. A null or one-process
 * `controller`: this process's blocks alone, and no communication. Otherwise collective
 * (AllGather of the lengths, then AllGatherV of the packed frames): every rank of
 * `controller` must call it, with blocks or without, or the ranks that do wait forever.
 */
FIBERSURFACESFILTERS_EXPORT BlockTiling GatherBlockTiling(vtkMultiProcessController* controller,
  const std::vector<vtkImageData*>& images, int* ranksWithBlocks = nullptr);
}

#endif
