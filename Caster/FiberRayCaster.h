// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberRayCaster.h
 * @brief Multi-threaded CPU ray caster of fiber surfaces: the same frame as the GLSL path of
 * vtkFiberSurfaceVolumeMapper, in plain C++ (float, vtkSMPTools), without OpenGL.
 *
 * It computes what Shaders/FiberSurface*.glsl compute, from the inputs the mapper uploads as
 * textures and uniforms:
 * - the packed field pair of vtkFiberFieldPair (2 floats per point, normalised to [0, 1], NaN
 *   for no data), used in place (not copied);
 * - the macrocell ranges and speed bounds of FiberMacrocellGrid.h; from them and the signed
 *   distance planes, one live flag per macrocell and polygon, set on each edit
 *   (UpdateLiveCells) instead of being tested per ray as the shader does;
 * - up to 4 polygons in normalised range space (vertices, closed flag, RGBA colour) and their
 *   signed distance planes (vtkFiberSignedDistanceField);
 * - the settings, the material and up to 4 directional lights in dataset space.
 *
 * Per pixel, the ray runs in voxel index space q (point (i, j, k) at q = (i, j, k)) along a
 * unit index-space direction, from the near plane, clipped to [0, dims - 1] and to the point
 * of the opaque-geometry depth. The march itself (brackets, refinement, front-to-back
 * compositing of several polygons) is fibersurfaces::RayMarch (FiberRayMarch.h), shared with
 * the reference tracer; this class adds the float range model (trilinear or cubic B-spline
 * field, SDF and exact distances, the GLSL's chord test), the macrocell DDA, the shading and
 * the threads. Colours are premultiplied and not clamped (the framebuffer clamps them); the
 * depth is the window depth of the first opaque hit, else of the first translucent one.
 *
 * Known differences from the GPU: GPUs filter textures (the field with hardware trilinear, the
 * SDF always) with low-precision weights, often 8 bits; this caster filters in float, as the
 * mapper's ManualTrilinear path does for the field. The shader's float arithmetic may be
 * contracted into fused multiply-adds. Both move hits by ~1e-5 voxel, not the set of pixels.
 */
#ifndef FiberRayCaster_h
#define FiberRayCaster_h

#include "FiberMacrocellGrid.h"
#include "FiberRangeGeometry.h"
#include "FiberRenderSettings.h"
#include "FiberSurfacesCasterModule.h" // for export macro

#include <array>
#include <cstdint>
#include <vector>

class vtkFiberPolygonSet;
class vtkFiberSignedDistanceField;

namespace fibersurfaces
{
class FIBERSURFACESCASTER_EXPORT FiberRayCaster
{
public:
  static constexpr int MaximumNumberOfPolygons = 4;
  static constexpr int MaximumNumberOfLights = 4;

  /// What the mapper's properties say (FiberRenderSettings: the same names, limits and
  /// defaults), and three switches of this backend alone. ManualTrilinear, MacrocellSize,
  /// Backend and the subsampling settings are not read here (the macrocells come with
  /// SetMacrocells, the stride with PixelStride).
  struct Settings : FiberRenderSettings
  {
    /// Fixed steps: leave out the samples of live macrocells that no crossing can be near
    /// (subcells no polygon can cross, distances farther than the field can move), keeping
    /// every bracket in which a boundary is crossed. The same frame; false samples every
    /// grid point of the live macrocells, as the shader.
    bool SkipWithinMacrocells = true;
    /// Leap over runs of dead macrocells: from a dead macrocell, straight out of the cube of
    /// dead macrocells around it (their max-norm distance to the nearest live one is computed
    /// by the first frame after each edit). The same frame; false steps through every dead
    /// macrocell, as the shader.
    bool LeapOverEmptySpace = true;
    /// Interactive subsampling: trace every n-th pixel in each direction and replicate its
    /// colour and depth to its n x n block (1: every pixel).
    int PixelStride = 1;
    /// False: no replication; the image is the traced pixels alone, ceil(Width / n) x
    /// ceil(Height / n), pixel (i, j) standing for the block whose lower-left pixel is
    /// (n i, n j) (HitRegion stays in the viewport's pixels). A renderer that scales the
    /// image up uploads and writes n^2 times less.
    bool ReplicateStride = true;
    // FiberRenderSettings::InterpolateBetweenHits applies where PixelStride is 1.
  };

  /// The volume property's material and the renderer's lights.
  struct Material
  {
    float Ambient = 0.25f;
    float Diffuse = 0.75f;
    float Specular = 0.25f;
    float SpecularPower = 24.0f;
    int NumberOfLights = 0;                              // 0: a headlight
    float LightDirection[MaximumNumberOfLights][3] = {}; // unit, towards the light, dataset space
    float LightColor[MaximumNumberOfLights][3] = {};     // diffuse colour times intensity
  };

  /// A control polygon in normalised range space. No vertices: never hit (an invalid polygon,
  /// or one the mapper could not fit into its exact-distance budget).
  struct Polygon
  {
    std::vector<RangePoint<float>> Vertices;
    bool Closed = true;
    float Color[4] = { 1.0f, 1.0f, 1.0f, 1.0f }; // A < 1: translucent
    /// False for a polygon that did not fit the exact-vertex budget (DrawnPolygons): its
    /// distances come from its SDF plane alone, while the others keep exact distances.
    bool Exact = true;
  };

  /**
   * The camera and the viewport. IndexToClip maps a homogeneous index-space point to clip
   * coordinates (projection * view * volume matrix * index-to-dataset), row-major; the pixel
   * (i, j) of a Width x Height viewport (j up) is the ray through normalised device point
   * (2 (i + 0.5) / Width - 1, 2 (j + 0.5) / Height - 1), from the near plane (z = -1) towards
   * the far plane. Perspective and parallel projections are both just matrices here.
   */
  struct View
  {
    int Width = 0;
    int Height = 0;
    double IndexToClip[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    /// Linear part of index -> dataset (direction * spacing), row-major: the shading normal
    /// and the lights live in dataset space.
    double IndexToDataset[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    /// Window depth in [0, 1] of the opaque geometry per pixel (Width * Height, rows from the
    /// bottom; NDC z = 2 depth - 1, as VTK's ray caster reads its depth texture): the rays
    /// stop there. Null: nothing opaque (the far plane).
    const float* OpaqueDepth = nullptr;
  };

  /// One frame. Per pixel, rows from the bottom (per traced pixel where
  /// Settings::ReplicateStride is false).
  struct Image
  {
    int Width = 0;
    int Height = 0;
    std::vector<float> Color;    // 4 per pixel, premultiplied RGBA
    std::vector<float> Depth;    // window depth of the depth hit; 1 where nothing was hit
    std::vector<float> HitPoint; // 3 per pixel: the depth hit in index space; NaN where none
    std::uint64_t Samples = 0;   // march samples of the whole frame
    /// Guaranteed mode: rays that ran along a boundary, where the step floor grew (RayMarch:
    /// data lying on a polygon edge or a polyline over a region); those stretches were
    /// sampled as fixed steps would.
    std::uint64_t RaysAlongBoundaries = 0;
    /// The pixels with a hit lie in this rectangle (x, y, width, height; 0 x 0 when none).
    int HitRegion[4] = { 0, 0, 0, 0 };
    double Milliseconds = 0.0; // wall time of Render
  };

  FiberRayCaster();
  ~FiberRayCaster();
  FiberRayCaster(const FiberRayCaster&) = delete;
  FiberRayCaster& operator=(const FiberRayCaster&) = delete;

  /// The packed pair: 2 floats per point, x fastest, (dims[0] * dims[1] * dims[2]) points;
  /// kept by pointer, so it must outlive the renders. False (nothing is drawn) when an axis
  /// has fewer than 2 points or the pointer is null.
  bool SetVolume(const float* pair, const int dims[3]);
  /**
   * The points this volume owns, [lo, hi] per axis in its index space (a piece of a split
   * image with ghost points around it, DESIGN.md section 8): rays enter and leave the owned
   * box, while sampling, gradients and the B-spline read the whole grid, ghost points
   * included, so that a piece draws what the whole volume draws there. An empty box (hi <=
   * lo, the default) or one outside the grid: the whole grid. Kept across SetVolume.
   */
  void SetOwnedBox(const int lo[3], const int hi[3]);
  /// The whole volume's points [lo, hi] in this volume's index space (a piece's whole extent,
  /// beyond its grid): where it differs from the owned box, the fixed-step grid starts where
  /// the ray enters the whole box, so that every piece takes the samples one process takes.
  /// Empty (the default) or not containing the grid: the grid.
  void SetWholeBox(const int lo[3], const int hi[3]);
  /// Copies macrocell ranges (4 per macrocell) and speed bounds (1 per macrocell), as the
  /// mapper computes them for its textures.
  void SetMacrocells(const MacrocellLayout& layout, const float* ranges, const float* speeds);
  /// Computes them from the volume: `halo` 0 for trilinear, 1 for the cubic B-spline.
  void BuildMacrocells(int cellSize, int halo);
  const MacrocellLayout& GetMacrocellLayout() const { return this->Layout; }

  /**
   * The polygons vtkFiberSurfaceVolumeMapper draws, on either backend: the first
   * MaximumNumberOfPolygons of the set, in normalised range space with `map`; invalid ones
   * (as the SDF builder found them, call distance->Update() first) without vertices; the
   * vertices of the others while they fit into `maximumExactVertices` in all, and none for
   * the rest (Polygon::Exact false: their distances then come from the planes alone, the
   * others keep exact distances; open polylines are not drawn).
   * `fits`: whether every valid polygon got its vertices; `dropped` lists those that did not.
   */
  static std::vector<Polygon> DrawnPolygons(vtkFiberPolygonSet* polygons,
    vtkFiberSignedDistanceField* distance, const FiberRangeMap& map, int maximumExactVertices,
    bool* fits, std::vector<int>* dropped = nullptr);

  /// The polygons (the first MaximumNumberOfPolygons are drawn).
  void SetPolygons(const std::vector<Polygon>& polygons);
  /// The signed distance planes, one per polygon (Resolution^2 floats, as
  /// vtkFiberSignedDistanceField::GetPlane), copied; missing planes read `fill`.
  void SetDistanceField(int resolution, const std::vector<const float*>& planes, float fill = 2.0f);
  /**
   * Polygons and planes the way vtkFiberSurfaceVolumeMapper prepares its uniforms: the first
   * 4 polygons, normalised with `map`; invalid ones without vertices; the valid ones keep
   * exact distances while their vertices fit into `maximumExactVertices` in all, and those
   * that do not fit fall back to their planes (returns whether all fit, as DrawnPolygons).
   * Call distance->Update() first.
   */
  bool SetPolygons(vtkFiberPolygonSet* polygons, vtkFiberSignedDistanceField* distance,
    const FiberRangeMap& map, int maximumExactVertices = 256);

  /// Colour by a point array (vtkFiberSurfaceVolumeMapper::SetColorArray): each hit takes the
  /// table's colour at the value interpolated trilinearly at the hit (its polygon's opacity
  /// stays), as the shader's fiberColorByArray. Values null: the polygons' colours.
  struct ColorBy
  {
    const float* Values =
      nullptr;                // one per point, x fastest; used in place, must outlive the renders
    std::vector<float> Table; // RGBA entries evenly over Range, linearly interpolated
    float Range[2] = { 0.0f, 1.0f }; // log10 of the table's range when Log
    bool Log = false;
    float NanColor[3] = { 0.5f, 0.5f, 0.5f };
  };
  void SetColorBy(const ColorBy& colorBy);

  /// Recomputes the live flags per macrocell and polygon (the shader's fiberLive test on the
  /// macrocell's range box). Render() calls it when polygons, planes or macrocells changed;
  /// returns its wall time in milliseconds (0 when nothing changed).
  double UpdateLiveCells();
  /// Fraction of macrocells some drawn polygon may cross (after UpdateLiveCells).
  double GetLiveFraction() const;

  /// Renders one frame with vtkSMPTools threads over tiles of pixels.
  void Render(const View& view, const Settings& settings, const Material& material, Image& image);

  struct Internals;

private:
  Internals* Internal;
  MacrocellLayout Layout;
};
} // namespace fibersurfaces

#endif
