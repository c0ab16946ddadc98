// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberSurfaceRepresentation
 * @brief ParaView representation "Fiber Surface": fiber surfaces of image data.
 *
 * A vtkImageVolumeRepresentation whose volume mapper is a vtkFiberSurfaceVolumeMapper. It owns
 * the vtkFiberPolygonSet the mapper draws and fills it from the server-manager properties
 * (DESIGN.md section 3), all in data units of the two fields:
 * - FiberArray1 / FiberArray2: SetFiberArray1/2 with the usual array-selection signature. Only
 *   point arrays with one component are usable. An empty name is chosen by the rule of
 *   FiberFieldArrays.h (f1 and f2, else the first two single-component point arrays); names
 *   that are given are drawn as given, the same array for both too (with one warning: the
 *   fiber surfaces of (f, f) are isosurfaces of f).
 * - FiberPolygons: ClearFiberPolygons + AddFiberPolygonValue, flat (index, value1, value2)
 *   triplets.
 *   With no vertices at all, one default polygon is drawn, so that a surface appears: a box
 *   around the densest region of a 32 x 32 joint histogram (fibersurfaces::DensestRegionBox).
 * - FiberPolygonColors: ClearFiberPolygonColors + AddFiberPolygonColorValue, RGBA per polygon;
 *   missing colours are taken from a small palette.
 * - FiberPolygonClosed: ClearFiberPolygonClosed + AddFiberPolygonClosed(flag) per polygon
 *   (missing: closed).
 * - FiberSegmentSize, FiberMacrocellSize, FiberInterpolation, FiberGuaranteedHits,
 *   FiberInteractiveSubsampling, FiberInteractiveFrameTime, FiberBackend,
 *   FiberInterpolateBetweenHits: forwarded.
 * - FiberMergeBlocks: composite input whose image blocks tile one volume is drawn as that
 *   volume (vtkFiberSurfaceBlockMapper::MergeTilingBlocks, default on).
 *
 * Where the work happens (as in ParaView's StreamLines representation): everything that
 * reads the data runs in RequestData, once per data or array change, on every rank: the
 * arrays are chosen and checked by the rule of FiberFieldArrays.h, their finite ranges are
 * reduced over the ranks into one FiberFieldRanges, and the default polygon is placed on a
 * joint histogram reduced over the ranks. Each collective runs on every rank whenever
 * RequestData runs, data or not. The render pass (REQUEST_RENDER) only connects the mapper's
 * input and pushes cached values: the arrays, the global ranges (always, serial or not) and
 * the polygons, which it rebuilds (through the polygon codec) only when the staged
 * properties changed. Neither a polygon edit nor one of the forwarded uniforms modifies the
 * mapper, so they never rebuild the shader; the mapper's scalar array selection (its packed
 * field pair) is left to the mapper, unlike vtkImageVolumeRepresentation which selects the
 * colouring array every frame.
 *
 * Composite input (vtkMultiBlockDataSet, vtkPartitionedDataSet, vtkPartitionedDataSetCollection
 * of image data) is drawn block by block by a vtkFiberSurfaceBlockMapper, as ParaView's Volume
 * representation draws it, with one polygon set for all blocks; the ranges and the default
 * polygon are global over the blocks (and ranks). Blocks that are not images or lack the
 * arrays are skipped, with one warning that names them.
 *
 * ParaView's display controls: Opacity scales every polygon's alpha; Color By a point array
 * (ColorArrayName, with the display's lookup table, LookupTable) colours each surface by that
 * array's value at the hit (vtkFiberSurfaceVolumeMapper::SetColorArray), so the scalar bar
 * matches the image; Solid Color returns to the polygons' colours.
 *
 * Input problems (unknown or cell arrays, multi-component arrays, bad polygon lists) are reported
 * with vtkErrorMacro, once per change, and the surface is hidden until they are fixed.
 */
#ifndef vtkFiberSurfaceRepresentation_h
#define vtkFiberSurfaceRepresentation_h

#include "FiberBlockTiling.h"                  // for BlockTiling
#include "FiberFieldArrays.h"                  // for FiberFieldRanges
#include "FiberSurfacesRepresentationModule.h" // for export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkNew.h"          // for vtkNew
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class vtkFiberPolygonSet;
class vtkFiberSurfaceBlockMapper;
class vtkFiberSurfaceVolumeMapper;
class vtkImageData;
class vtkPolyData;

class FIBERSURFACESREPRESENTATION_EXPORT vtkFiberSurfaceRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkFiberSurfaceRepresentation* New();
  vtkTypeMacro(vtkFiberSurfaceRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// As the base class, except that the render pass connects the mapper's input only when it
  /// changed: vtkGPUVolumeRayCastMapper::SetInputConnection always calls Modified(), and a
  /// modified mapper rebuilds its shader at every frame.
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /// Shows/hides the fiber surface with the representation.
  void SetVisibility(bool visible) override;

  ///@{
  /// The two fields (ParaView's SetInputArrayToProcess-style signature: index, port,
  /// connection, field association, name). Only point arrays are meaningful.
  void SetFiberArray1(int idx, int port, int connection, int fieldAssociation, const char* name);
  void SetFiberArray2(int idx, int port, int connection, int fieldAssociation, const char* name);
  ///@}

  ///@{
  /// Control polygons as flat (polygon index, value1, value2) triplets, in data units, one
  /// number at a time (so that a list of the wrong length reaches the codec as it was set).
  void ClearFiberPolygons();
  void AddFiberPolygonValue(double value);
  ///@}

  ///@{
  /// One RGBA colour per polygon (alpha < 1: translucent), one component at a time.
  void ClearFiberPolygonColors();
  void AddFiberPolygonColorValue(double component);
  ///@}

  ///@{
  /// One closed (1) / open (0) flag per polygon.
  void ClearFiberPolygonClosed();
  void AddFiberPolygonClosed(int closed);
  ///@}

  /// March segment in voxels; outside the mapper's [1e-3, 64] it is clamped, with a warning
  /// that says to what.
  void SetFiberSegmentSize(double voxels);
  /// Voxels per macrocell edge; outside [1, 64] clamped, with a warning.
  void SetFiberMacrocellSize(int voxels);
  /// 0: linear, 1: cubic B-spline.
  void SetFiberInterpolation(int interpolation);
  /// Range-space sphere tracing instead of fixed segments.
  void SetFiberGuaranteedHits(int guaranteed);
  /// Reduced resolution (with depth) during interactive renders; full resolution on still ones.
  void SetFiberInteractiveSubsampling(int subsample);
  void SetFiberInterpolateBetweenHits(int interpolate);
  /// The longest interactive frame of the surfaces, seconds (0: the view's allocated time).
  void SetFiberInteractiveFrameTime(double seconds);
  /// Blocks that tile one volume are drawn as that volume (a copy of the arrays it reads).
  void SetFiberMergeBlocks(int merge);
  /// 0: Auto (the CPU on a software rasteriser), 1: GPU, 2: CPU
  /// (vtkFiberSurfaceVolumeMapper::Backends).
  void SetFiberBackend(int backend);

  ///@{
  /// ParaView's display Opacity: scales every polygon's alpha (1, the default: the polygons'
  /// own opacities; below 1 every surface is translucent). Rebuilds the distance fields'
  /// colours only, not the shader.
  void SetOpacity(double opacity);
  double GetOpacity() const { return this->Opacity; }
  ///@}

  /// The mapper and the polygon set this representation drives (for tests and inspection).
  vtkFiberSurfaceVolumeMapper* GetFiberMapper();
  vtkFiberPolygonSet* GetFiberPolygonSet();

  /// What the polygon codec (vtkFiberPolygonSet::SetFromProperties) and IsValid say about the
  /// three polygon properties as set now: empty when the list is accepted and every polygon
  /// can give a surface, else one sentence per line, each starting with the property it is
  /// about ("FiberPolygons", "FiberPolygonColors", "FiberPolygonClosed") or "polygon N". The
  /// pvpython helper (fibersurfaces.set_polygons) reads it through an information property.
  const char* GetFiberPolygonsProblems();

  ///@{
  /// What is drawn, published for the panel, the view and pvpython (information-only
  /// properties FiberArray1Drawn, FiberArray2Drawn, FiberRanges, FiberDefaultPolygon), as
  /// worked out at the last data update:
  /// - the two arrays (after the defaults were applied); empty if none, and empty when the
  ///   data has points but the arrays were refused (a 3-component array is not drawn);
  /// - the global finite ranges (min1, max1, min2, max2; NaN without data);
  /// - the default polygon, drawn while FiberPolygons is empty: the four vertices of the box
  ///   as (polygon index 0, value1, value2) triplets (NaN without data).
  const char* GetResolvedFiberArray1() const { return this->DrawnArray(0); }
  const char* GetResolvedFiberArray2() const { return this->DrawnArray(1); }
  double* GetFiberRanges() VTK_SIZEHINT(4);
  const char* DrawnArray(int c) const
  {
    return this->Analysis.HasData && !this->Analysis.Usable ? "" : this->Analysis.Arrays[c].c_str();
  }
  double* GetFiberDefaultPolygon() VTK_SIZEHINT(12);
  /// The points without data (a NaN or infinite value) of FiberArray1 and FiberArray2 over
  /// the whole dataset, each point counted once however the volume is split over ranks
  /// (ghost points and shared border planes are not counted twice); information property
  /// FiberNoDataCounts.
  double* GetFiberNoDataCounts() VTK_SIZEHINT(2);
  ///@}

  /// What ParaView's represented data information (the display's data, gathered over the
  /// ranks) reads. While the display is coloured by a point array: this rank's fiber surfaces
  /// as Extract Fiber Surface meshes them (the drawn polygons with a non-zero alpha), as a
  /// vtkPolyData of the mesh's vertices carrying only the colour array, so that the colour
  /// range over what is drawn can be read (fibersurfaces.surface_color_range, the panel's
  /// automatic Color By range). It is made when asked for, once per change of the data, the
  /// drawn polygons' shapes or the colour array (not for a colour or Opacity change). Otherwise,
  /// the grid that is drawn, without its arrays (ParaView would compute the range of every array of
  /// a large volume at each data update, for nothing).
  vtkDataObject* GetRenderedDataObject(int port) override;

protected:
  vtkFiberSurfaceRepresentation();
  ~vtkFiberSurfaceRepresentation() override;

  /// The base class's caching and delivery, then the data work: arrays, global ranges, the
  /// default polygon (collectives on every rank).
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, on the preferred vtkSMPTools backend (FiberThreads.h).
  int RequestDataOnPreferredBackend(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);

  /// The base's request, and under MPI the ghost levels the mapper samples around its piece
  /// (GetGhostLevels): pieces then draw what the whole volume draws at their borders.
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Replaces the base class's version: no scalar array selection, no transfer-function mode
  /// changes; pushes the cached arrays and ranges, applies staged polygons, hides the surface
  /// on bad input. No data access and no collective.
  void UpdateMapperParameters() override;

private:
  vtkFiberSurfaceRepresentation(const vtkFiberSurfaceRepresentation&) = delete;
  void operator=(const vtkFiberSurfaceRepresentation&) = delete;

  void SetFiberArray(int which, int fieldAssociation, const char* name);
  /// The arrays to draw for `image` (the properties, empty ones chosen by the rule).
  void ChooseArrays(vtkImageData* image, std::string names[2]) const;
  /// Why `image` cannot be drawn with `names`, or empty.
  std::string CheckArrays(vtkImageData* image, const std::string names[2]) const;
  /// Warns once when both fields are one array.
  void WarnAboutTheSameArray(vtkImageData* image, const std::string names[2]);
  /// The 32 x 32 joint histogram of the points of `images` that this rank counts once
  /// (fibersurfaces::CountedPointExtent of each image's whole extent, `wholeExtents`, in its
  /// own index frame; empty where unknown) over the global ranges, summed over the ranks
  /// (collective), and the box around its densest region.
  void PlaceDefaultPolygon(
    const std::vector<vtkImageData*>& images, const std::vector<std::array<int, 6>>& wholeExtents);
  /// One warning (first rank) when composite data is spread over several ranks whose blocks
  /// are not pieces of one volume (`tiling`): each block is then drawn as a volume of its own.
  void WarnAboutBlocksOverRanks(const fibersurfaces::BlockTiling& tiling, int ranksWithBlocks);
  /// Ghost points asked for around an MPI piece: what the cubic B-spline needs (3: its
  /// support and its gradient; linear interpolation needs 1), whichever filter is set, so
  /// that switching filters needs no new data.
  static int GetGhostLevels();
  /// The base class's caching for an image piece that has ghost cells, keeping them; the
  /// bounds and outline are the owned points'.
  void CacheGhostedPiece(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector, vtkImageData* piece, const int ownedExtent[6]);
  /// Rebuilds the polygon set from the staged lists when they (or, for the default polygon,
  /// the data) changed. False (with `error` set) when the staged list is malformed.
  bool UpdatePolygons(std::string& error);
  /// ParaView's Color By array (ColorArrayName, input array 0) and its association; empty
  /// when the display is not coloured by an array.
  std::string ColorByArray(int& association);
  /// The rendered data without Color By: the cached input's structure, without arrays.
  vtkDataObject* GetRenderedGrid(int port);
  /// Pushes ParaView's Color By (ColorArrayName, the lookup table) to the mapper.
  void UpdateColorBy(vtkFiberSurfaceVolumeMapper* mapper);
  /// Warns about each polygon whose boundary misses the fields' global ranges (it draws nothing).
  void WarnAboutPolygonsOutsideTheRanges();
  /// One warning (first rank) with the global counts of values without data, when they change.
  void WarnAboutValuesWithoutData();
  /// Fills the polygon set from `triplets` and the staged colours/flags; the error, or empty.
  /// `listNotes`: warn about colour and flag lists that do not match the polygons (not for the
  /// default polygon, which FiberPolygonColors left from earlier polygons need not fit).
  std::string BuildPolygons(const std::vector<double>& triplets, bool listNotes);
  void ReportError(const std::string& error);
  /// The mapper's set-up after a data change (packing, macrocells), in this representation's
  /// progress, which ParaView's progress bar shows with its text.
  void OnMapperProgress(vtkObject* caller, unsigned long event, void* data);

  vtkNew<vtkFiberPolygonSet> Polygons;
  bool InputValid = false;

  std::string ArrayNames[2];
  int ArrayAssociations[2] = { 0, 0 };

  /// What RequestData found (the same on every rank, except Usable and InputError on ranks
  /// without data).
  struct DataAnalysis
  {
    bool Composite = false;                 // the input is composite data, drawn block by block
    bool HasData = false;                   // this rank holds points
    bool Usable = false;                    // ... and the arrays are usable (on at least one block)
    std::string InputError;                 // why not (empty without data)
    std::string Arrays[2];                  // the arrays drawn
    fibersurfaces::FiberFieldRanges Ranges; // global over ranks
    std::vector<double> DefaultTriplets;    // the default box, (0, value1, value2) x 4
    unsigned long Generation = 0;           // counts RequestData runs
  };
  DataAnalysis Analysis;
  vtkNew<vtkFiberSurfaceBlockMapper> BlockMapper;
  std::string SkippedBlocksWarned;
  std::string BlocksOverRanksWarned;
  double PublishedRanges[4];
  double PublishedNoData[2] = { 0.0, 0.0 };
  std::string NoDataWarned;
  double PublishedDefaultPolygon[12];

  // Staged property values.
  std::vector<double> Triplets;
  std::vector<double> Colors;
  std::vector<int> Closed;

  // What the polygon set was last built from.
  bool Built = false;
  std::vector<double> BuiltTriplets;
  std::vector<double> BuiltColors;
  std::vector<int> BuiltClosed;
  unsigned long BuiltGeneration = 0;
  double BuiltOpacity = 1.0;
  double Opacity = 1.0;
  std::string ColorByWarned; // the cell array Color By last warned about

  // The rendered data while coloured by an array (GetRenderedDataObject) and what it was
  // made from.
  vtkSmartPointer<vtkPolyData> SurfaceSamples;
  unsigned long SamplesGeneration = 0;
  std::vector<double> SamplesKey; // the drawn polygons' triplets, then their closed flags
  std::string SamplesColorArray;
  vtkSmartPointer<vtkDataObject> RenderedGrid;
  vtkDataObject* RenderedGridSource = nullptr; // what RenderedGrid copies (compared only)
  vtkMTimeType RenderedGridTime = 0;
  std::string BuiltError;

  std::string LastError;
  std::string PolygonsProblems;
  std::string SameArrayWarned; // the array both fields use, once warned about
};

#endif
