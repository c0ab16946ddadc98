// SPDX-License-Identifier: BSD-3-Clause
#include "FiberBlockTiling.h"

#include "FiberFieldArrays.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace fibersurfaces
{
void ImageBlockFrame::Pack(double* to) const
{
  to = std::copy(this->Origin, this->Origin + 3, to);
  to = std::copy(this->Spacing, this->Spacing + 3, to);
  to = std::copy(this->Direction, this->Direction + 9, to);
  to = std::copy(this->Extent, this->Extent + 6, to);
  std::copy(this->Owned, this->Owned + 6, to);
}

ImageBlockFrame ImageBlockFrame::Unpack(const double* from)
{
  ImageBlockFrame frame;
  std::copy(from, from + 3, frame.Origin);
  std::copy(from + 3, from + 6, frame.Spacing);
  std::copy(from + 6, from + 15, frame.Direction);
  for (int e = 0; e < 6; ++e)
  {
    frame.Extent[e] = static_cast<int>(from[15 + e]);
    frame.Owned[e] = static_cast<int>(from[21 + e]);
  }
  return frame;
}

ImageBlockFrame DescribeImageLattice(vtkImageData* image)
{
  ImageBlockFrame frame;
  image->GetOrigin(frame.Origin);
  image->GetSpacing(frame.Spacing);
  std::copy(image->GetDirectionMatrix()->GetData(), image->GetDirectionMatrix()->GetData() + 9,
    frame.Direction);
  return frame;
}

ImageBlockFrame DescribeImageBlock(vtkImageData* image)
{
  ImageBlockFrame frame = DescribeImageLattice(image);
  image->GetExtent(frame.Extent);
  OwnedPointExtent(image, frame.Owned);
  return frame;
}

bool LatticeOffset(const ImageBlockFrame& reference, const double origin[3],
  const double spacing[3], const double direction[9], int offset[3])
{
  for (int e = 0; e < 9; ++e)
  {
    if (std::abs(direction[e] - reference.Direction[e]) > 1e-12)
    {
      return false;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    const double s = reference.Spacing[a];
    if (s == 0.0 || !std::isfinite(s) || std::abs(spacing[a] - s) > 1e-9 * std::abs(s))
    {
      return false;
    }
    // The origin's offset along the (shared) axis a, in spacings: a whole number on one lattice.
    double along = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      along += reference.Direction[3 * c + a] * (origin[c] - reference.Origin[c]);
    }
    const double shift = along / s;
    const double whole = std::round(shift);
    if (!(std::abs(shift - whole) <= 1e-6) || std::abs(whole) > INT_MAX / 2)
    {
      return false;
    }
    offset[a] = static_cast<int>(whole);
  }
  return true;
}

void BlockTiling::WholeExtentOf(const ImageBlockFrame& block, int extent[6]) const
{
  int offset[3];
  if (this->Kind != TILES ||
    !LatticeOffset(this->Frame, block.Origin, block.Spacing, block.Direction, offset))
  {
    std::fill(extent, extent + 6, 0);
    extent[1] = extent[3] = extent[5] = -1;
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = this->WholeExtent[2 * a] - offset[a];
    extent[2 * a + 1] = this->WholeExtent[2 * a + 1] - offset[a];
  }
}

BlockTiling DescribeBlockTiling(const std::vector<ImageBlockFrame>& blocks)
{
  BlockTiling tiling;
  if (blocks.empty())
  {
    return tiling;
  }
  tiling.Frame = blocks.front();
  // Every block's extents in the first block's index frame.
  std::vector<ImageBlockFrame> shifted(blocks);
  int data[6] = { INT_MAX, INT_MIN, INT_MAX, INT_MIN, INT_MAX, INT_MIN };
  int owned[6] = { INT_MAX, INT_MIN, INT_MAX, INT_MIN, INT_MAX, INT_MIN };
  for (ImageBlockFrame& block : shifted)
  {
    int offset[3];
    if (!LatticeOffset(tiling.Frame, block.Origin, block.Spacing, block.Direction, offset))
    {
      tiling.Kind = BlockTiling::OTHER_LATTICES;
      return tiling;
    }
    const bool ownsPoints = block.Owned[0] <= block.Owned[1] && block.Owned[2] <= block.Owned[3] &&
      block.Owned[4] <= block.Owned[5];
    for (int a = 0; a < 3; ++a)
    {
      for (int side = 0; side < 2; ++side)
      {
        block.Extent[2 * a + side] += offset[a];
        block.Owned[2 * a + side] += offset[a];
      }
      data[2 * a] = std::min(data[2 * a], block.Extent[2 * a]);
      data[2 * a + 1] = std::max(data[2 * a + 1], block.Extent[2 * a + 1]);
      if (ownsPoints)
      {
        owned[2 * a] = std::min(owned[2 * a], block.Owned[2 * a]);
        owned[2 * a + 1] = std::max(owned[2 * a + 1], block.Owned[2 * a + 1]);
      }
    }
  }
  tiling.Kind = BlockTiling::NOT_TILING;
  // Ghost points beyond every owned box, or no owned points at all: not one volume's pieces.
  if (!std::equal(data, data + 6, owned))
  {
    return tiling;
  }
  // The owned boxes' cells (a flat whole axis counts as one layer): each cell of the whole box
  // in exactly one box. No two boxes share a cell, and their cells add up to the whole box's.
  const auto cells = [&](const int* extent, int a, int& lo, int& hi) {
    const bool flat = data[2 * a] == data[2 * a + 1];
    lo = extent[2 * a];
    hi = flat ? extent[2 * a] + 1 : extent[2 * a + 1];
  };
  std::vector<const ImageBlockFrame*> solid;
  double total = 0.0;
  for (const ImageBlockFrame& block : shifted)
  {
    double volume = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      int lo, hi;
      cells(block.Owned, a, lo, hi);
      volume *= std::max(0, hi - lo);
    }
    if (volume > 0.0)
    {
      solid.push_back(&block);
      total += volume;
    }
  }
  double whole = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    int lo, hi;
    cells(data, a, lo, hi);
    whole *= hi - lo;
  }
  if (total != whole)
  {
    return tiling;
  }
  for (std::size_t i = 0; i < solid.size(); ++i)
  {
    for (std::size_t j = i + 1; j < solid.size(); ++j)
    {
      bool overlap = true;
      for (int a = 0; a < 3 && overlap; ++a)
      {
        int lo1, hi1, lo2, hi2;
        cells(solid[i]->Owned, a, lo1, hi1);
        cells(solid[j]->Owned, a, lo2, hi2);
        overlap = std::max(lo1, lo2) < std::min(hi1, hi2);
      }
      if (overlap)
      {
        return tiling;
      }
    }
  }
  tiling.Kind = BlockTiling::TILES;
  std::copy(data, data + 6, tiling.WholeExtent);
  return tiling;
}

BlockTiling GatherBlockTiling(vtkMultiProcessController* controller,
  const std::vector<vtkImageData*>& images, int* ranksWithBlocks)
{
  constexpr int packed = ImageBlockFrame::PackedSize;
  std::vector<double> local(images.size() * packed);
  for (std::size_t b = 0; b < images.size(); ++b)
  {
    DescribeImageBlock(images[b]).Pack(local.data() + b * packed);
  }
  std::vector<double> all = local;
  int holding = images.empty() ? 0 : 1;
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    const int ranks = controller->GetNumberOfProcesses();
    long long length = static_cast<long long>(local.size());
    std::vector<long long> lengths(ranks, 0);
    controller->AllGather(&length, lengths.data(), 1);
    std::vector<vtkIdType> counts(ranks), offsets(ranks);
    vtkIdType total = 0;
    holding = 0;
    for (int r = 0; r < ranks; ++r)
    {
      counts[r] = static_cast<vtkIdType>(lengths[r]);
      offsets[r] = total;
      total += counts[r];
      holding += counts[r] > 0 ? 1 : 0;
    }
    all.assign(static_cast<std::size_t>(total), 0.0);
    // A rank without blocks sends no elements but takes part.
    double none = 0.0;
    controller->AllGatherV(local.empty() ? &none : local.data(), all.empty() ? &none : all.data(),
      static_cast<vtkIdType>(local.size()), counts.data(), offsets.data());
  }
  if (ranksWithBlocks)
  {
    *ranksWithBlocks = holding;
  }
  std::vector<ImageBlockFrame> frames;
  for (std::size_t at = 0; at + packed <= all.size(); at += packed)
  {
    frames.push_back(ImageBlockFrame::Unpack(all.data() + at));
  }
  return DescribeBlockTiling(frames);
}
}
