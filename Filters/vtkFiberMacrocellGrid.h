// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberMacrocellGrid
 * @brief Min/max of two point fields over n^3-voxel macrocells, as a coarse image.
 *
 * Input: vtkImageData with two single-component point arrays, chosen with
 * SetInputArrayToProcess(0, ...) and (1, ...). Output: vtkImageData whose CELLS are the
 * macrocells (point dimensions = macrocells + 1, spacing = n * input spacing, same origin and
 * direction; the last cell of an axis may cover fewer than n voxels of the input), with a
 * 4-component double cell array "MacrocellRange" = (min1, max1, min2, max2) in data units.
 * Each range includes the forward-neighbour points (see FiberMacrocellGrid.h), so it bounds
 * every trilinear sample inside the macrocell. Composite input (image blocks) keeps its block
 * structure: one grid per block; blocks that are not images or lack the arrays are left
 * empty, with one warning naming them. NaN and +-inf values are left out of the
 * boxes; a macrocell without a finite value gets (+inf, -inf). The mapper calls the same core
 * routine on its normalised float pair; this filter is for inspection in ParaView and for tests.
 */
#ifndef vtkFiberMacrocellGrid_h
#define vtkFiberMacrocellGrid_h

#include "FiberRenderSettings.h"        // for the macrocell size limit
#include "FiberSurfacesFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string> // for std::string

class FIBERSURFACESFILTERS_EXPORT vtkFiberMacrocellGrid : public vtkImageAlgorithm
{
public:
  static vtkFiberMacrocellGrid* New();
  vtkTypeMacro(vtkFiberMacrocellGrid, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Voxels per macrocell edge (default 8, the Fiber Surface representation's and the
  /// mapper's default, so that the filter shows the cells the renderer skips; clamped to the
  /// mapper's [1, FiberRenderSettings::MaximumMacrocellSize], 64).
  vtkSetClampMacro(MacrocellSize, int, 1, fibersurfaces::FiberRenderSettings::MaximumMacrocellSize);
  vtkGetMacro(MacrocellSize, int);
  ///@}

protected:
  vtkFiberMacrocellGrid();
  ~vtkFiberMacrocellGrid() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  /// Adds REQUEST_DATA_OBJECT (an image for an image, a tree of the input's kind for a tree)
  /// to vtkImageAlgorithm's requests.
  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, on the preferred vtkSMPTools backend (FiberThreads.h).
  int RequestDataOnPreferredBackend(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);

private:
  vtkFiberMacrocellGrid(const vtkFiberMacrocellGrid&) = delete;
  void operator=(const vtkFiberMacrocellGrid&) = delete;

  /// The grid of one image; false with `why` set when an array is not usable.
  bool ComputeGrid(vtkImageData* input, const std::string names[2], const int associations[2],
    vtkImageData* output, std::string& why);

  int MacrocellSize = 8;
};

#endif
