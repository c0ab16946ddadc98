// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberJointHistogram
 * @brief Joint 2D histogram of two point arrays, as an image in data units.
 *
 * A thin wrapper over VTK's vtkExtractHistogram2D (the statistics filter) that adds what the
 * fiber surface editor needs: one histogram over all blocks of composite data (blocks that
 * lack the arrays are skipped, with one warning naming them), each point counted once where
 * the blocks are pieces of one volume (see below); point arrays of any dataset selected
 * with SetInputArrayToProcess(0/1, ...) (empty names: chosen, checked and ranged by the rule of
 * FiberFieldArrays.h, as the representation does), NaN/inf rows masked out instead of binned,
 * constant fields given the same widened range as the renderer (FiberRangeMap), an optional custom
 * (global) range, and a log-scaled count array.
 *
 * Output: vtkImageData of NumberOfBins[0] x NumberOfBins[1] x 1 points, one per bin, placed at
 * the bin CENTRES in data units (origin = min + width/2, spacing = bin width), with point
 * arrays "Count" (double) and "LogCount" = log10(1 + Count). The active scalars are
 * "LogCount" when LogScale is on (default), else "Count". Field data "FiberRange1" and
 * "FiberRange2" hold the binned ranges.
 *
 * Which points are counted: the rule of the Fiber Surface representation's default polygon
 * (fibersurfaces::CountedPointExtent), so that the pieces' histograms, summed over the ranks
 * (ParaView's Reduction Filter), are the whole volume's.
 * - An image piece (of an image split over MPI ranks): its owned points (ghost points left
 *   out) less an upper border plane inside the pipeline's WHOLE_EXTENT (the next piece's).
 * - Image blocks of composite data that tile one volume (fibersurfaces::DescribeBlockTiling:
 *   one lattice, owned boxes that cover a box cell for cell, e.g. Extract Subset halves that
 *   share a plane, or a rank's piece in Group Datasets): the same, against that volume's
 *   extent in each block's frame. Which blocks tile is decided over this process's blocks, or
 *   over every rank's with GatherBlocksOverRanks.
 * - Any other block (blocks with gaps or overlaps between them, other lattices, datasets
 *   other than images): every point.
 */
#ifndef vtkFiberJointHistogram_h
#define vtkFiberJointHistogram_h

#include "FiberSurfacesFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string> // for std::string

class FIBERSURFACESFILTERS_EXPORT vtkFiberJointHistogram : public vtkImageAlgorithm
{
public:
  static vtkFiberJointHistogram* New();
  vtkTypeMacro(vtkFiberJointHistogram, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Bins along each axis (default 256 x 256).
  vtkSetVector2Macro(NumberOfBins, int);
  vtkGetVector2Macro(NumberOfBins, int);
  ///@}

  ///@{
  /// Bin over Range1 x Range2 instead of the arrays' finite ranges (e.g. the global range).
  /// Values outside the range are not counted.
  vtkSetMacro(UseCustomRanges, bool);
  vtkGetMacro(UseCustomRanges, bool);
  vtkBooleanMacro(UseCustomRanges, bool);
  vtkSetVector2Macro(Range1, double);
  vtkGetVector2Macro(Range1, double);
  vtkSetVector2Macro(Range2, double);
  vtkGetVector2Macro(Range2, double);
  ///@}

  ///@{
  /// Make "LogCount" the active scalars (default on).
  vtkSetMacro(LogScale, bool);
  vtkGetMacro(LogScale, bool);
  vtkBooleanMacro(LogScale, bool);
  ///@}

  /// The arrays binned at the last update (the ones named with SetInputArrayToProcess, or
  /// chosen by the rule of FiberFieldArrays.h when none was named).
  const char* GetUsedArray1() const { return this->UsedArrayNames[0].c_str(); }
  const char* GetUsedArray2() const { return this->UsedArrayNames[1].c_str(); }

  /**
   * A histogram in this filter's layout (Count, LogCount active, FiberRange1/2) made from an
   * image that holds only the counts as its active scalars (or "Count") on the bin-centre
   * geometry: what a reduction over ranks with vtkImageMathematics leaves of this filter's
   * output. Null when `counts` has no counts.
   */
  static vtkSmartPointer<vtkImageData> FromCounts(vtkImageData* counts);

  ///@{
  /**
   * Decide whether composite image blocks tile one volume over the blocks of every rank of
   * the global controller (vtkMultiProcessController::GetGlobalController()) rather than over
   * this process's alone (default off). On, each execution gathers every rank's block frames
   * (fibersurfaces::GatherBlockTiling), a collective: every rank must execute the filter at
   * every update, with data or without, or those that do wait forever. That holds for the
   * filter's ParaView proxy (it always runs on every rank of the data server, and its XML
   * turns this on), not for a program that updates the filter on some ranks only (e.g. on
   * data fetched to the first rank of pvbatch): hence off by default. With one process, on
   * and off count alike.
   */
  vtkSetMacro(GatherBlocksOverRanks, bool);
  vtkGetMacro(GatherBlocksOverRanks, bool);
  vtkBooleanMacro(GatherBlocksOverRanks, bool);
  ///@}

  /// Largest bin count and the number of samples skipped as non-finite, after an update.
  vtkGetMacro(MaximumCount, double);
  vtkGetMacro(NumberOfNonFinite, vtkIdType);

protected:
  vtkFiberJointHistogram();
  ~vtkFiberJointHistogram() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, on the preferred vtkSMPTools backend (FiberThreads.h).
  int RequestDataOnPreferredBackend(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);

private:
  vtkFiberJointHistogram(const vtkFiberJointHistogram&) = delete;
  void operator=(const vtkFiberJointHistogram&) = delete;

  void SetUsedArrayNames(const std::string& first, const std::string& second);

  std::string UsedArrayNames[2];
  int NumberOfBins[2] = { 256, 256 };
  bool UseCustomRanges = false;
  double Range1[2] = { 0.0, 1.0 };
  double Range2[2] = { 0.0, 1.0 };
  bool LogScale = true;
  bool GatherBlocksOverRanks = false;
  double MaximumCount = 0.0;
  vtkIdType NumberOfNonFinite = 0;
};

#endif
