// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberFieldArrays.h
 * @brief The one rule for the two fields of a fiber surface: which arrays are chosen when the
 * user named none, whether a named array is usable (with the message, in ParaView's words),
 * and their finite ranges.
 *
 * The mapper, the representation, the joint histogram and macrocell filters, the GUI panel
 * (on ParaView's data information, through FieldArraysInfo) and the tests all call these, so
 * they choose, refuse and normalise alike.
 *
 * - **Candidates** are the single-component numeric point arrays, in the dataset's order.
 * - **Choice** (ChooseFiberArrays): a name that is given is kept, even when both name the same
 *   array (the fiber surface of (f, f) is well defined; the caller warns once). An empty first
 *   name takes `f1` when there is one, else the first candidate; an empty second name takes
 *   `f2` when there is one other than the first name, else the first candidate other than the
 *   first name, else (one field only) the first name.
 * - **Ranges** are finite min/max: NaN and +-inf are left out and counted. FiberFieldRanges
 *   holds the pair for one dataset, several blocks or several ranks (Include), so that one
 *   struct carries the global ranges the mapper normalises over.
 */
#ifndef FiberFieldArrays_h
#define FiberFieldArrays_h

#include "FiberSurfacesFiltersModule.h" // for export macro
#include "vtkType.h"                    // for vtkIdType

#include <cmath>
#include <string>
#include <utility>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkImageData;
class vtkUnsignedCharArray;
class vtkDataObject;
class vtkDataSet;

namespace fibersurfaces
{
/// One array as the rule sees it (from a vtkDataSet, or from ParaView's data information).
struct FieldArrayInfo
{
  std::string Name;
  int Components = 1;
  bool Numeric = true;
  /// Tuples the array holds; -1 where unknown (ParaView's aggregated data information).
  vtkIdType Tuples = -1;
};

/// The arrays of one dataset that matter for the choice and for the messages.
struct FieldArraysInfo
{
  std::vector<FieldArrayInfo> PointArrays;
  std::vector<std::string> CellArrays;
  /// Points of the dataset; -1 where unknown. A point array must hold one tuple per point:
  /// a shorter one (a broken reader, a hand-made vtkImageData) would be read past its end.
  vtkIdType Points = -1;
};

/// The single-component numeric point arrays of `info`, in order.
FIBERSURFACESFILTERS_EXPORT std::vector<std::string> FieldCandidates(const FieldArraysInfo& info);

/// Fills empty names by the rule above; names that are given are kept.
FIBERSURFACESFILTERS_EXPORT void ChooseFiberArrays(
  const std::vector<std::string>& candidates, std::string names[2]);

/**
 * Is `name` (of field association `association`, vtkDataObject::FIELD_ASSOCIATION_*) usable
 * as a fiber field of a dataset described by `info`? Empty when it is, else why not, as a
 * phrase to put after "FiberArray1: " or similar: a cell array, no point arrays at all, no
 * such point array (naming the ones there are), not numeric, more than one component, or a
 * number of tuples other than the number of points (where both are known).
 */
FIBERSURFACESFILTERS_EXPORT std::string CheckFieldArray(
  const FieldArraysInfo& info, const std::string& name, int association);

/// One leaf of a dataset: the dataset itself (a plain dataset is one block) or a leaf of a
/// composite dataset, with the name users see (the block's NAME, else "block N").
struct FieldBlock
{
  vtkDataObject* Data = nullptr; // may be any leaf type, or null (an empty block)
  std::string Name;
};

/**
 * The leaves of `data`, in order: the dataset itself when it is not composite (with an empty
 * name), else every leaf of the composite tree (vtkMultiBlockDataSet, vtkPartitionedDataSet,
 * vtkPartitionedDataSetCollection), named by its NAME meta-data or as "block N" (N the flat
 * index, as ParaView's Multiblock Inspector shows it).
 */
FIBERSURFACESFILTERS_EXPORT std::vector<FieldBlock> CollectFieldBlocks(vtkDataObject* data);

/// One sentence naming the skipped blocks with their reasons, e.g. "2 of 5 blocks are skipped:
/// 'sphere' (not image data but vtkPolyData), 'block 3' (the input has no point array ...)",
/// or empty when `skipped` is.
FIBERSURFACESFILTERS_EXPORT std::string DescribeSkippedBlocks(
  const std::vector<std::pair<std::string, std::string>>& skipped, std::size_t total);

/**
 * The two arrays a filter works on: the names and associations selected on `algorithm`
 * (SetInputArrayToProcess 0 and 1; points when none is given), with empty names filled in by
 * ChooseFiberArrays from the first of `blocks` that has point arrays (with `imagesOnly`, the
 * first vtkImageData block).
 */
FIBERSURFACESFILTERS_EXPORT void ResolveFiberArrays(vtkAlgorithm* algorithm,
  const std::vector<FieldBlock>& blocks, bool imagesOnly, std::string names[2],
  int associations[2]);

/// What `data`'s point and cell data hold, for the functions above.
FIBERSURFACESFILTERS_EXPORT FieldArraysInfo DescribeFieldArrays(vtkDataSet* data);

/// The usable point array `name` of `data`, or null with `why` set (CheckFieldArray's words).
FIBERSURFACESFILTERS_EXPORT vtkDataArray* FindFieldArray(
  vtkDataSet* data, const std::string& name, int association, std::string& why);

/// Finite min/max of component 0 of `array` (threads); returns how many values are NaN or
/// infinite. The range is (+inf, -inf) when there is no finite value.
FIBERSURFACESFILTERS_EXPORT vtkIdType ComputeFiniteRange(vtkDataArray* array, double range[2]);

/**
 * The point extent a piece of a split image owns: the points of its cells that are not ghost
 * cells (vtkGhostType without DUPLICATECELL), which a ParaView pipeline adds around an MPI
 * piece when ghost levels are requested. Pieces that share a border plane both own it. False
 * (and `owned` = the image's extent) when the image has no ghost cells; an image whose cells
 * are all ghosts owns nothing (`owned` empty, true).
 */
FIBERSURFACESFILTERS_EXPORT bool OwnedPointExtent(vtkImageData* image, int owned[6]);
/// The image's ghost cell array (vtkGhostType) when it is unsigned char with one value per cell
/// (a flat axis has one cell layer), else null: the array OwnedPointExtent reads.
FIBERSURFACESFILTERS_EXPORT vtkUnsignedCharArray* GhostCellArray(vtkImageData* image);

/**
 * Adds the points of an image block with extent `extent` whose indices lie in `owned` (a
 * sub-extent: pieces that share a border plane count it once) to a bins x bins joint
 * histogram of (f1, f2) over the ranges (counts[b1 + bins * b2], values at a range's top in
 * the last bin, non-finite pairs skipped), and to the points exactly at the ranges' corners
 * (cornerCounts[4], as RangeCornerCounts of FiberDefaultPolygon.h). Threaded over the
 * block's slices with typed access to the arrays: the default polygon's pass over the data.
 */
FIBERSURFACESFILTERS_EXPORT void AddToJointCounts(vtkDataArray* f1, vtkDataArray* f2,
  const int extent[6], const int owned[6], const double range1[2], const double range2[2], int bins,
  double* counts, double cornerCounts[4]);

/**
 * The points of `image` that a piece of a split volume counts once (`counted`, an extent):
 * its owned points (OwnedPointExtent), less an upper border plane that lies inside
 * `wholeExtent` (that plane is the next piece's too, which counts it; a piece one plane thick
 * there counts nothing). `wholeExtent` empty (lo > hi on an axis): that axis is counted whole.
 * Exact when the pieces' owned boxes tile `wholeExtent` cell for cell sharing their border
 * planes (an MPI split, or composite blocks DescribeBlockTiling finds TILES). The one rule of
 * the ranges' counts of values without data, the default polygon's histogram and Fiber Joint
 * Histogram's counts.
 */
FIBERSURFACESFILTERS_EXPORT void CountedPointExtent(
  vtkImageData* image, const int wholeExtent[6], int counted[6]);

/**
 * NaN and infinite values of component 0 of `field` (the point array of an image with point
 * extent `extent`) at the points whose indices lie in `counted`, leaving out the points that
 * `pointGhosts` (the points' vtkGhostType, or null) marks DUPLICATEPOINT or HIDDENPOINT.
 */
FIBERSURFACESFILTERS_EXPORT vtkIdType CountNonFinite(vtkDataArray* field, const int extent[6],
  const int counted[6], vtkUnsignedCharArray* pointGhosts);

/// The finite ranges of the two fields over one or more datasets (blocks, ranks).
struct FIBERSURFACESFILTERS_EXPORT FiberFieldRanges
{
  double Range[2][2] = { { HUGE_VAL, -HUGE_VAL }, { HUGE_VAL, -HUGE_VAL } };
  /// NaN / infinite values seen, per field.
  double NonFinite[2] = { 0.0, 0.0 };

  /// Does field c have a finite value anywhere?
  bool HasValues(int c) const { return this->Range[c][0] <= this->Range[c][1]; }
  bool HasValues() const { return this->HasValues(0) && this->HasValues(1); }
  /// Adds the two arrays' finite ranges.
  void Include(vtkDataArray* field1, vtkDataArray* field2);
  /// Adds the finite ranges of two point arrays of `image` (all its points: ghost points
  /// hold other pieces' values, which leave the extremes alone) and counts the non-finite
  /// values of the points a piece counts once (CountedPointExtent of `wholeExtent`, without
  /// the points its point ghost array marks duplicate or hidden), so that the counts of the
  /// pieces of a split volume sum to one process's.
  void Include(
    vtkDataArray* field1, vtkDataArray* field2, vtkImageData* image, const int wholeExtent[6]);
  /// Adds another set's ranges (another block or rank).
  void Include(const FiberFieldRanges& other);

  /// The ranges as (-min1, max1, -min2, max2): one MAX reduction over ranks combines them
  /// (a rank without values gives -inf, neutral for MAX). NonFinite is summed separately.
  void GetMaximumReducible(double values[4]) const;
  void SetFromMaximumReducible(const double values[4]);

  bool operator==(const FiberFieldRanges& other) const;
  bool operator!=(const FiberFieldRanges& other) const { return !(*this == other); }
};
}

#endif
