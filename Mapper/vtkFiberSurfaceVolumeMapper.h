// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberSurfaceVolumeMapper
 * @brief Direct GPU ray casting of fiber surfaces of bivariate image data.
 *
 * Renders, for each control polygon P of a vtkFiberPolygonSet, the fiber surface
 * {x : (f1(x), f2(x)) lies on the boundary of P} of two point arrays of a vtkImageData,
 * without extracting a mesh. It is a vtkOpenGLGPUVolumeRayCastMapper whose fragment shader
 * gets the fiber code of Shaders/ injected through the volume's shader property; the base
 * class keeps doing ray setup, cropping, clipping planes and termination against opaque
 * geometry.
 *
 * Per pixel the ray walks a uniform grid of macrocells (3D DDA) and skips every macrocell
 * whose (f1, f2) range box no polygon boundary can cross: with a 1-Lipschitz signed distance
 * field d, when |d(box centre)| exceeds the half diagonal. In live macrocells it samples every
 * SegmentSize voxels, and a sign change of a closed polygon's d between two samples (or a
 * range-space chord crossing an open polyline) is refined on real samples with
 * RefinementIterations secant/bisection steps. Hits are shaded with the chain-rule normal
 * dd/du1 grad u1 + dd/du2 grad u2 (Blinn-Phong with the volume property's ambient, diffuse,
 * specular and specular power and up to four of the renderer's lights, two-sided) and composited
 * front to back in the polygons' RGBA; the first opaque hit ends the ray and writes gl_FragDepth,
 * so fiber surfaces and polygonal actors occlude each other in both directions.
 *
 * What a change costs (the "model only what the scene needs" rule):
 * - a polygon edit or colour change rebuilds the SDF (vtkFiberSignedDistanceField, a few ms at
 *   256^2) and re-uploads one 2D texture: no per-voxel work, no shader rebuild;
 * - SegmentSize, RefinementIterations, SkipEmptySpace are uniforms: they do not modify the
 *   mapper (no shader rebuild) and take effect at the next render;
 * - a new field array, range or MacrocellSize repacks the fields / rebuilds the macrocells;
 * - the number of polygons is a uniform too (up to MaximumNumberOfPolygons);
 * - only the reconstruction filter (Interpolation, ManualTrilinear) and whether any drawn
 *   polygon is an open polyline are compiled into the shader, since a software rasteriser
 *   pays for every statement in the sample loop, taken or not: opening the first polyline,
 *   or closing the last, rebuilds the shader once.
 *
 * The shader's sample loop only walks the macrocells, samples and notes the first bracket
 * that a boundary crosses; the crossing is located, sorted and shaded once, after the loop,
 * which then continues behind translucent hits (Shaders/FiberSurfaceTraversal.glsl).
 *
 * Input errors (no image data, missing or multi-component arrays, cell data, too many
 * polygons or open-polyline vertices) are reported with vtkErrorMacro and nothing is drawn.
 */
#ifndef vtkFiberSurfaceVolumeMapper_h
#define vtkFiberSurfaceVolumeMapper_h

#include "FiberRenderSettings.h"       // for fibersurfaces::FiberRenderSettings
#include "FiberSurfacesMapperModule.h" // for export macro
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string> // for std::string

class vtkFiberFieldPair;
class vtkFiberPolygonSet;
class vtkFiberSignedDistanceField;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkScalarsToColors;
class vtkTextureObject;

class FIBERSURFACESMAPPER_EXPORT vtkFiberSurfaceVolumeMapper
  : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkFiberSurfaceVolumeMapper* New();
  vtkTypeMacro(vtkFiberSurfaceVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Polygons per render (one SDF channel each).
  static constexpr int MaximumNumberOfPolygons = 4;
  /// Vertices of all polygons together that the shader can hold (a uniform array): open
  /// polylines need them; closed polygons use them for exact distances.
  static constexpr int MaximumNumberOfExactVertices = 256;
  /// The renderer's lights the shading uses (switched-on lights beyond these are ignored).
  static constexpr int MaximumNumberOfLights = 4;

  /// llvmpipe (Mesa's software OpenGL) ends a shader invocation's loops after this many
  /// iterations of all its loops together. A fixed-step sample costs about
  /// 1 + 2 * (polygons drawn) of them (the sample loop, and per polygon the distance loop and
  /// at least one pass of its segment loop), so the mapper warns when a ray may need more
  /// samples than LlvmpipeSampleBudget(polygons). Measured on the Prism test volume with one
  /// triangle: 18 000 samples per ray render exactly, 27 000 lose 0.7 % of the pixels.
  static constexpr int LlvmpipeLoopIterations = 65535;
  static constexpr int LlvmpipeSampleBudget(int polygons)
  {
    return LlvmpipeLoopIterations / (1 + 2 * (polygons > 1 ? polygons : 1));
  }

  ///@{
  /// Names of the two single-component point arrays (default "f1" and "f2").
  /// Also selects it as the base class's scalar array (point field data): ParaView's
  /// vtkPVLODVolume renders a volume mapper only when that array exists on its input.
  void SetFiberArray1(const char* name);
  vtkGetStringMacro(FiberArray1);
  vtkSetStringMacro(FiberArray2);
  vtkGetStringMacro(FiberArray2);
  ///@}

  ///@{
  /// The control polygons, in data units. Editing them only rebuilds the SDF texture.
  void SetPolygons(vtkFiberPolygonSet* polygons);
  vtkFiberPolygonSet* GetPolygons();
  /// Whether every polygon this mapper draws (the first MaximumNumberOfPolygons) is opaque
  /// (alpha 1): the frame is then a plain opaque surface (vtkFiberSurfaceLODVolume draws it
  /// with the opaque geometry, before FXAA). True when there are no polygons.
  bool GetAllPolygonsOpaque();
  /// The polygons of a set of `total` that are not drawn, as "polygon 4 is" or "polygons 4 to 5
  /// are" (for the warnings of the mapper and the representation); empty when all are drawn.
  static std::string DescribePolygonsLeftOut(int total);
  ///@}

  ///@{
  /// Normalise over these ranges instead of the arrays' own (pass the global range when the
  /// volume is split across ranks).
  void SetUseCustomRanges(bool use);
  bool GetUseCustomRanges();
  void SetRange1(double lo, double hi);
  void SetRange2(double lo, double hi);
  void GetRange1(double range[2]);
  void GetRange2(double range[2]);
  ///@}

  /**
   * The extent of the whole volume the input is a piece of (an MPI piece; the representation
   * passes the pipeline's WHOLE_EXTENT). Rays then march the whole volume's fixed-step grid
   * through the piece, and enter and leave only the points the piece owns (its non-ghost
   * cells, fibersurfaces::OwnedPointExtent), sampling its ghost points: pieces draw what one
   * process draws (DESIGN.md section 8). Unset, or not containing the input's extent: the
   * input is the whole volume.
   */
  void SetWholeExtent(const int extent[6]);
  void GetWholeExtent(int extent[6]);

  ///@{
  /// Warn about NaN and infinite values of the fields when packing them (default on; the
  /// representation turns it off and reports the count over all pieces itself).
  void SetReportNoData(bool report);
  bool GetReportNoData();
  ///@}

  ///@{
  /// All the settings below in one struct (FiberRenderSettings.h: defaults and limits), as
  /// the block mapper copies them and both backends read them; set clamped.
  void SetRenderSettings(const fibersurfaces::FiberRenderSettings& settings)
  {
    this->Settings = settings.Clamped();
  }
  const fibersurfaces::FiberRenderSettings& GetRenderSettings() const { return this->Settings; }
  ///@}

  ///@{
  /// March segment in voxels (default 0.25; clamped to [1e-3, 64]). A uniform: no shader rebuild.
  void SetSegmentSize(double voxels);
  double GetSegmentSize() const { return this->Settings.SegmentSize; }
  ///@}

  ///@{
  /// Secant/bisection steps per bracket (default 6, [0, 32]). A uniform.
  void SetRefinementIterations(int iterations);
  int GetRefinementIterations() const { return this->Settings.RefinementIterations; }
  ///@}

  ///@{
  /// Skip macrocells no boundary can cross (default on). Off still walks the same cells and
  /// samples the same points, so on/off differ only by the skipping. A uniform.
  void SetSkipEmptySpace(bool skip);
  bool GetSkipEmptySpace() const { return this->Settings.SkipEmptySpace; }
  ///@}

  ///@{
  /// Guaranteed hits (default off): instead of fixed segments, step |d| / G where G bounds
  /// |du/ds| in the macrocell (range-space sphere tracing; |d| / (sqrt 2 * G) when the
  /// distances come from the SDF texture alone), never less than MinimumStep voxels. No
  /// crossing thicker than MinimumStep is stepped over, whatever its shape; grazing rays cost
  /// more steps. Open polylines have the same guarantee (their chord test decides crossings
  /// by the sides of the samples). Where a ray runs along a boundary for more than
  /// MarchPolicy::FloorRunLimit (256) steps at the floor (data lying on an edge or a polyline
  /// over a region), the floor doubles up to SegmentSize: the cost per ray stays bounded, that
  /// stretch is sampled as fixed segments would, and the CPU backend warns once. Uniforms.
  void SetGuaranteedHits(bool guaranteed);
  bool GetGuaranteedHits() const { return this->Settings.GuaranteedHits; }
  void SetMinimumStep(double voxels);
  double GetMinimumStep() const { return this->Settings.MinimumStep; }
  ///@}

  enum Interpolations
  {
    LINEAR = 0,       ///< trilinear (hardware filtering)
    CUBIC_BSPLINE = 1 ///< tricubic B-spline (approximating, C2; 8 trilinear fetches per sample)
  };

  ///@{
  /// Reconstruction filter of the fields (default LINEAR). The B-spline's macrocells include one
  /// more voxel on each side (its support). The filter is compiled into the shader: switching
  /// rebuilds the shader and the macrocells.
  void SetInterpolation(int interpolation);
  int GetInterpolation() const { return static_cast<int>(this->Settings.Interpolation); }
  void SetInterpolationToLinear() { this->SetInterpolation(LINEAR); }
  void SetInterpolationToCubicBSpline() { this->SetInterpolation(CUBIC_BSPLINE); }
  ///@}

  ///@{
  /// Trilinear interpolation computed in float from 8 texel fetches instead of the texture
  /// unit's filtering (default off). Many GPUs filter with 8-bit weights, i.e. positions
  /// quantised to 1/256 voxel; this mode measures and removes that error (also inside the
  /// B-spline, whose 8 lookups are trilinear). Compiled in, like the filter.
  void SetManualTrilinear(bool manual);
  bool GetManualTrilinear() const { return this->Settings.ManualTrilinear; }
  ///@}

  ///@{
  /// Exact distances (default on): each sample's signed distance is computed from the
  /// polygon vertices in the shader (O(vertices) per sample, sharp corners). Off: the
  /// bilinear SDF texture lookup of the reference paper (O(1) per sample; corners are rounded
  /// by about a texel). Empty-space skipping always uses the texture. Falls back to the
  /// texture, with a warning, when the polygons have more than MaximumNumberOfExactVertices
  /// vertices. A uniform.
  void SetExactDistance(bool exact);
  bool GetExactDistance() const { return this->Settings.ExactDistance; }
  ///@}

  ///@{
  /// Voxels per macrocell edge (default 8, [1, 64]): fastest or within 3% of it for smooth and
  /// entropic data in both marching modes in FiberRenderBenchmark (Xvfb + llvmpipe; the
  /// reference paper found 2 best on its GPU).
  void SetMacrocellSize(int voxels);
  int GetMacrocellSize() const { return this->Settings.MacrocellSize; }
  ///@}

  ///@{
  /// Texels per side of the signed distance fields (default 256).
  void SetDistanceFieldResolution(int texels);
  int GetDistanceFieldResolution();
  ///@}

  enum Backends
  {
    BACKEND_AUTO = 0, ///< the CPU on a software rasteriser, else the GPU
    BACKEND_GPU = 1,  ///< the GLSL in VTK's ray caster
    BACKEND_CPU = 2   ///< fibersurfaces::FiberRayCaster: C++, float, vtkSMPTools threads
  };

  ///@{
  /// Where frames are ray cast (default BACKEND_AUTO). The CPU backend draws the same frame
  /// as the GPU (the same samples, brackets, refinement and shading, in C++) with
  /// vtkSMPTools threads, and puts its colour and depth into the render with the depth test,
  /// so surfaces occlude and are occluded by geometry as on the GPU. Where OpenGL is a
  /// software rasteriser (llvmpipe, softpipe, SWR, OSMesa: see IsSoftwareRenderer), that is
  /// an order of magnitude faster than the GLSL; BACKEND_AUTO picks it there. Hardware
  /// selection (picking) always uses the GPU path. Not a shader change. Each frame's work runs
  /// on threads (STDThread where the process runs VTK's default Sequential backend without
  /// having chosen it) for that frame only: the process's backend is left as it is
  /// (FiberThreads.h).
  void SetBackend(int backend);
  int GetBackend() const { return static_cast<int>(this->Settings.Backend); }
  void SetBackendToAuto() { this->SetBackend(BACKEND_AUTO); }
  void SetBackendToGPU() { this->SetBackend(BACKEND_GPU); }
  void SetBackendToCPU() { this->SetBackend(BACKEND_CPU); }
  /// The backend that drew the last frame: BACKEND_GPU or BACKEND_CPU (BACKEND_AUTO before
  /// the first frame).
  int GetLastBackend() const { return this->LastBackend; }
  /// Is this GL_RENDERER string a software rasteriser?
  static bool IsSoftwareRenderer(const char* glRenderer);
  ///@}

  ///@{
  /// Colour by a point array (ParaView's Color By): each surface takes the colour of this
  /// array's value at the hit, through ColorLookupTable (its range, log scale and NaN
  /// colour; a vector array by the table's vector mode: its magnitude or one component),
  /// instead of its polygon's colour; the polygon's opacity stays. Null or empty (the
  /// default), or no table: the polygons' colours. The array is interpolated trilinearly.
  /// Starting or stopping colouring by an array rebuilds the shader once; changing the
  /// array's values or the table only uploads a texture.
  void SetColorArray(const char* name);
  const char* GetColorArray() const;
  void SetColorLookupTable(vtkScalarsToColors* table);
  vtkScalarsToColors* GetColorLookupTable();
  /// Did the last render colour by an array? (false when none is set, or it was not found)
  bool GetLastColorByArray() const;
  ///@}

  ///@{
  /// Interactive subsampling (default on): while the user interacts, frames are ray cast at
  /// 1/factor of the viewport's resolution in each direction and drawn into the scene with
  /// their depth, so that the surfaces keep occluding and being occluded by geometry; still
  /// frames are full resolution. A frame is interactive when the volume's allocated render
  /// time is below 1 s, VTK's convention (the render window's desired update rate:
  /// vtkRenderWindowInteractor and ParaView's interactive renders set it high).
  ///
  /// InteractiveSubsamplingFactor 0 (the default) picks the factor per frame: the smallest of
  /// 1 to MaximumAdaptiveSubsamplingFactor whose frame time, as last measured (or estimated
  /// from another factor's, as the pixel count), fits the allocated render time. A fast GPU
  /// thus stays at full resolution. 1 to 8 fix the factor. Neither is a shader change.
  /// CPU backend, still frames with fixed steps (FiberRenderSettings::InterpolateBetweenHits):
  /// trace every fourth pixel in x and y first and fill the pixels between traced ones that hit one
  /// polygon opaquely, close together and alike in colour, with their mean. Faster where a
  /// surface fills a large view, not the same frame; off by default. No shader change.
  /// Like the other render-only settings it leaves the mapper's MTime alone: the base class
  /// rebuilds the GLSL whenever that is newer than its shader.
  void SetInterpolateBetweenHits(bool interpolate)
  {
    this->Settings.InterpolateBetweenHits = interpolate;
  }
  bool GetInterpolateBetweenHits() const { return this->Settings.InterpolateBetweenHits; }
  void InterpolateBetweenHitsOn() { this->SetInterpolateBetweenHits(true); }
  void InterpolateBetweenHitsOff() { this->SetInterpolateBetweenHits(false); }

  void SetInteractiveSubsampling(bool subsample)
  {
    this->Settings.InteractiveSubsampling = subsample;
  }
  bool GetInteractiveSubsampling() const { return this->Settings.InteractiveSubsampling; }
  void SetInteractiveSubsamplingFactor(int factor);
  int GetInteractiveSubsamplingFactor() const
  {
    return this->Settings.InteractiveSubsamplingFactor;
  }
  static constexpr int MaximumAdaptiveSubsamplingFactor =
    fibersurfaces::FiberRenderSettings::MaximumSubsamplingFactor;
  /**
   * The longest an adaptive interactive frame of this mapper should take, in seconds (default
   * 0.04, 25 frames/s): the factor is chosen to fit the shorter of this and the allocated
   * render time. The allocated time alone lets a view's 15 frames/s take 67 ms for the
   * surfaces; 0 keeps it. Still renders are not affected.
   */
  void SetInteractiveFrameTime(double seconds);
  double GetInteractiveFrameTime() const { return this->Settings.InteractiveFrameTime; }
  /// The rays' march samples of the last CPU frame (0 for GPU frames): for benchmarks.
  unsigned long long GetLastSamples() const { return this->LastSamples; }
  /// Guaranteed hits, CPU frames: the rays of the last frame that ran along a polygon
  /// boundary, where the steps grew to the segment size (fibersurfaces::MarchPolicy::
  /// FloorRunLimit; warned about once per scene). The GLSL applies the same bound and cannot
  /// count it: 0 for GPU frames.
  unsigned long long GetLastRaysAlongBoundaries() const { return this->LastRaysAlongBoundaries; }
  /// The subsampling factor of the last frame drawn (1: full resolution).
  int GetLastSubsamplingFactor() const { return this->LastSubsamplingFactor; }
  /// CPU frames: wall milliseconds of the last frame's rays (FiberRayCaster::Render), and of
  /// the mapper's whole part of it (depth read, rays, upload, draw); 0 for GPU frames. What a
  /// view's frame takes beyond the second is the renderer's and the application's.
  double GetLastCasterMilliseconds() const { return this->LastCasterMilliseconds; }
  double GetLastMapperMilliseconds() const { return this->LastMapperMilliseconds; }
  ///@}

  /// Milliseconds the last SDF rebuild + upload took (the cost of a polygon edit), and the
  /// last macrocell build (the cost of a data change).
  double GetLastDistanceFieldMilliseconds() const { return this->LastDistanceFieldMilliseconds; }
  double GetLastMacrocellMilliseconds() const { return this->LastMacrocellMilliseconds; }

  /// How often the SDF texture and the macrocell grid have been built: a polygon edit must
  /// cost one SDF build and nothing per voxel.
  int GetDistanceFieldBuildCount() const { return this->DistanceFieldBuildCount; }
  int GetMacrocellBuildCount() const { return this->MacrocellBuildCount; }

  /// GL_RENDERER of the context this mapper last drew into (empty before the first render).
  const char* GetOpenGLRenderer() const;

  /// Did the last render find its input acceptable? (false after a reported input error)
  bool GetLastInputValid() const { return this->LastInputValid; }

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  /// Render's work, on the preferred vtkSMPTools backend.
  void RenderFrame(vtkRenderer* ren, vtkVolume* vol);
  vtkFiberSurfaceVolumeMapper();
  ~vtkFiberSurfaceVolumeMapper() override;

  /// Checks the input and arrays, packs the field pair and hands it to the base class as its
  /// scalars. False (after an error message) when there is nothing valid to draw.
  bool PrepareInput();
  /// The scalar values of ColorArray per point (float), when colouring by an array; warns
  /// (once per name) when the array is missing.
  void PrepareColorField();
  /// Uploads the colour field and the lookup table when they changed; true when colouring
  /// by an array.
  bool UpdateColorTextures(vtkRenderer* ren);
  /// Reports an input problem with vtkErrorMacro, unless it is the one reported last.
  void ReportInputError(const std::string& error);
  void InstallShaderReplacements(vtkVolume* vol);
  /// Builds what both backends draw from when it changed: the macrocells (ranges and speed
  /// bounds) and the signed distance fields (counted by the build counters).
  void UpdateSharedData();
  /// The passes over the volume after a data change, reported as progress with a text
  /// (GetProgressText): packing, macrocell ranges, speed bounds, then done.
  enum class SetUpStage
  {
    Packing = 0,
    MacrocellRanges = 1,
    MacrocellSpeeds = 2,
    Done = 3
  };
  void ReportSetUp(SetUpStage stage);
  void OnPackingStarted();
  /// The drawn polygons (both backends), with the warnings about what is not drawn.
  void PreparePolygons();
  /// GPU: uploads the macrocells and the distance fields when they changed.
  void UploadTextures(vtkRenderer* ren);
  void UpdateUniforms(vtkRenderer* ren, vtkVolume* vol);
  /// Warns (once per segment size and volume size) when fixed segments need more samples per
  /// ray than llvmpipe's shader loop limit allows.
  void WarnAboutLoopLimits();
  /// The subsampling factor for this frame: 1 for still frames, and during interaction the
  /// chosen or adaptive factor where the frame can be drawn off screen (no tiles, picking or
  /// multisampled framebuffer).
  int SubsamplingFactorFor(vtkRenderer* ren, vtkVolume* vol, bool blitsDepth);
  /// Reads the window depth of the viewport from the bound read framebuffer (resolving a
  /// multisampled one), rows from the bottom; false when it has no depth buffer.
  bool ReadViewportDepth(
    vtkOpenGLRenderWindow* window, const int origin[2], const int size[2], float* depth);
  /// Ray casts the frame at 1/factor resolution into an off-screen framebuffer that holds the
  /// scene's depth, downsampled, and draws it into the viewport with its depth. False (and
  /// nothing drawn) when the framebuffer cannot be made.
  bool RenderSubsampled(vtkRenderer* ren, vtkVolume* vol, int factor);
  /// The GLSL frame: textures, uniforms and VTK's ray caster (at full or reduced resolution).
  void RenderOnGPU(vtkRenderer* ren, vtkVolume* vol);
  /// The C++ frame: rays from the renderer's camera, termination from the framebuffer's
  /// depth, drawn into the viewport with vtkFiberFrameCompositor.
  void RenderOnCPU(vtkRenderer* ren, vtkVolume* vol);

  char* FiberArray1 = nullptr;
  char* FiberArray2 = nullptr;
  fibersurfaces::FiberRenderSettings Settings;
  double LastDistanceFieldMilliseconds = 0.0;
  double LastMacrocellMilliseconds = 0.0;
  double LastCasterMilliseconds = 0.0;
  double LastMapperMilliseconds = 0.0;
  int DistanceFieldBuildCount = 0;
  int MacrocellBuildCount = 0;
  bool LastInputValid = false;
  int LastBackend = BACKEND_AUTO;
  int LastSubsamplingFactor = 1;
  unsigned long long LastSamples = 0;
  unsigned long long LastRaysAlongBoundaries = 0;

private:
  vtkFiberSurfaceVolumeMapper(const vtkFiberSurfaceVolumeMapper&) = delete;
  void operator=(const vtkFiberSurfaceVolumeMapper&) = delete;

  struct vtkInternals;
  vtkInternals* Internals;
};

#endif
