// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceVolumeMapper.h"

#include "FiberFieldArrays.h"
#include "FiberMacrocellGrid.h"
#include "FiberRangeGeometry.h"
#include "FiberRayCaster.h"
#include "FiberThreads.h"
#include "FiberRayMarch.h" // for MarchPolicy::FloorRunLimit, which the shader shares
#include "vtkFiberFieldPair.h"
#include "vtkFiberFrameCompositor.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSignedDistanceField.h"

#include "FiberSurfaceDeclarations.h"
#include "FiberSurfaceDistance.h"
#include "FiberSurfaceExit.h"
#include "FiberSurfaceRayCast.h"
#include "FiberSurfaceSampling.h"
#include "FiberSurfaceShading.h"
#include "FiberSurfaceTraversal.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataSetAttributes.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLActor.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkMatrix3x3.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkScalarsToColors.h"
#include "vtkShaderProperty.h"
#include "vtkTextureObject.h"
#include "vtkUniforms.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
/// Re-emits an internal helper's error or warning as the mapper's own, so that observers of
/// the mapper (ParaView's output window, tests) see every input problem.
void ForwardMessage(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* mapper = static_cast<vtkFiberSurfaceVolumeMapper*>(clientData);
  const char* text = static_cast<const char*>(callData);
  if (event == vtkCommand::ErrorEvent)
  {
    vtkErrorWithObjectMacro(mapper, << (text ? text : ""));
  }
  else
  {
    vtkWarningWithObjectMacro(mapper, << (text ? text : ""));
  }
}

/// vtkTextureObject's depth format that matches the depth buffer of the bound read
/// framebuffer (DepthStencil for a packed depth-stencil buffer), or -1 when there is none.
constexpr int DepthStencil = 1000;
int ReadFramebufferDepthFormat()
{
  GLint framebuffer = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &framebuffer);
  const GLenum attachment = framebuffer ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
  GLint objectType = GL_NONE, bits = 0, type = GL_NONE, stencil = 0;
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &objectType);
  if (framebuffer && objectType == GL_NONE)
  {
    return -1;
  }
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &type);
  glGetFramebufferAttachmentParameteriv(
    GL_READ_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
  if (bits == 24 && stencil == 8)
  {
    return DepthStencil;
  }
  if (type == GL_FLOAT)
  {
    return bits == 32 ? vtkTextureObject::Float32 : -1;
  }
  switch (bits)
  {
    case 16:
      return vtkTextureObject::Fixed16;
    case 24:
      return vtkTextureObject::Fixed24;
    case 32:
      return vtkTextureObject::Fixed32;
    default:
      return -1;
  }
}

/// A depth texture of `format` (ReadFramebufferDepthFormat's value), so that the scene's
/// depth can be blitted into it.
vtkSmartPointer<vtkTextureObject> NewDepthTexture(
  vtkOpenGLRenderWindow* window, int format, int width, int height)
{
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(window);
  if (format == DepthStencil)
  {
    texture->AllocateDepthStencil(width, height);
  }
  else
  {
    texture->AllocateDepth(width, height, format);
  }
  return texture;
}

double MillisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

static_assert(vtkFiberSurfaceVolumeMapper::MaximumNumberOfLights ==
    fibersurfaces::FiberRayCaster::MaximumNumberOfLights,
  "both backends shade with the same lights");

/// The volume property's material and the renderer's switched-on lights, as directions
/// towards each light in dataset space (positional lights are taken as directional, from
/// their focal point), as both backends shade.
fibersurfaces::FiberRayCaster::Material CollectMaterial(vtkRenderer* ren, vtkVolume* vol)
{
  fibersurfaces::FiberRayCaster::Material material;
  vtkVolumeProperty* property = vol->GetProperty();
  material.Ambient = static_cast<float>(property->GetAmbient());
  material.Diffuse = static_cast<float>(property->GetDiffuse());
  material.Specular = static_cast<float>(property->GetSpecular());
  material.SpecularPower = static_cast<float>(std::max(1.0, property->GetSpecularPower()));
  vtkNew<vtkMatrix4x4> worldToDataset;
  vtkMatrix4x4::Invert(vol->GetMatrix(), worldToDataset);
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  int count = 0;
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || count >= vtkFiberSurfaceVolumeMapper::MaximumNumberOfLights)
    {
      continue;
    }
    double position[3], focal[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    const double world[4] = { position[0] - focal[0], position[1] - focal[1],
      position[2] - focal[2], 0.0 };
    double dataset[4];
    worldToDataset->MultiplyPoint(world, dataset);
    const double length =
      std::sqrt(dataset[0] * dataset[0] + dataset[1] * dataset[1] + dataset[2] * dataset[2]);
    if (!(length > 0.0))
    {
      continue;
    }
    const double* diffuse = light->GetDiffuseColor();
    for (int c = 0; c < 3; ++c)
    {
      material.LightDirection[count][c] = static_cast<float>(dataset[c] / length);
      material.LightColor[count][c] = static_cast<float>(diffuse[c] * light->GetIntensity());
    }
    ++count;
  }
  material.NumberOfLights = count;
  return material;
}
}

// The shader keeps one polygon per component of a vec4 (distances, closed flags) and per
// channel of the RGBA SDF texture.
static_assert(vtkFiberSurfaceVolumeMapper::MaximumNumberOfPolygons == 4,
  "fiber distances are packed one polygon per RGBA channel");

struct vtkFiberSurfaceVolumeMapper::vtkInternals
{
  vtkSmartPointer<vtkFiberPolygonSet> Polygons = vtkSmartPointer<vtkFiberPolygonSet>::New();
  vtkNew<vtkFiberFieldPair> Pair;
  vtkNew<vtkFiberSignedDistanceField> Distance;
  vtkSmartPointer<vtkTextureObject> DistanceTexture;
  vtkSmartPointer<vtkTextureObject> MacrocellTexture;
  vtkSmartPointer<vtkTextureObject> SpeedTexture;
  // What both backends draw from, built on the CPU when it changed; a version counts builds.
  fibersurfaces::MacrocellLayout Layout;
  std::vector<float> MacrocellRanges; // 4 per macrocell: min1, max1, min2, max2
  std::vector<float> MacrocellSpeeds; // 1 per macrocell
  vtkMTimeType MacrocellPairTime = 0; // MTime of the packed array the macrocells came from
  int MacrocellSizeBuilt = 0;
  unsigned long MacrocellVersion = 0;
  vtkMTimeType DistanceBuiltTime = 0;
  unsigned long DistanceVersion = 0;
  std::vector<fibersurfaces::FiberRayCaster::Polygon> Drawn; // the polygons drawn, normalised
  // What the GPU holds of it.
  unsigned long MacrocellUploadedVersion = 0;
  unsigned long DistanceUploadedVersion = 0;
  vtkWeakPointer<vtkShaderProperty> InstalledOn;
  int InstalledVariant = -1; // the compiled-in choices of the installed shader
  int Dims[3] = { 1, 1, 1 };
  // The points the input owns (its non-ghost cells' points), in its index space: rays enter
  // and leave there; the ghost points around it are sampled (DESIGN.md section 8).
  int OwnedLo[3] = { 0, 0, 0 };
  int OwnedHi[3] = { 0, 0, 0 };
  int OwnedExtent[6] = { 0, -1, 0, -1, 0, -1 };     // ... as an extent, computed from:
  vtkWeakPointer<vtkDataArray> OwnedFromGhosts;     // the ghost cell array (null: none)
  vtkMTimeType OwnedFromTime = 0;                   // its MTime
  int OwnedFromExtent[6] = { 0, -1, 0, -1, 0, -1 }; // and the input's extent
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };     // SetWholeExtent
  int WholeLo[3] = { 0, 0, 0 };                     // ... in the input's index space
  int WholeHi[3] = { 0, 0, 0 };
  int RefusedDims[3] = { 0, 0, 0 }; // input size last refused for the 3D texture limit
  std::string Renderer;             // GL_RENDERER, read once
  double LoopWarningSegment = 0.0;  // segment and size of the last loop-limit check
  int LoopWarningDims[3] = { 0, 0, 0 };
  int LoopWarningPolygons = 0;
  vtkMTimeType WarnedPolygonsTime = 0;
  // Guaranteed hits: the polygons' and the pair's MTimes when rays along a boundary were last
  // reported, so that one scene says so once, not at every frame.
  vtkMTimeType WarnedAlongBoundaries[2] = { 0, 0 };
  std::string LastInputError; // the input problem last reported (PrepareInput)

  // Interactive frames: the reduced-resolution framebuffer and the compositor that draws it.
  vtkSmartPointer<vtkOpenGLFramebufferObject> SubsampleFramebuffer;
  vtkSmartPointer<vtkTextureObject> SubsampleColor;
  vtkSmartPointer<vtkTextureObject> SubsampleDepth;
  int SubsampleDepthFormat = -1;
  vtkNew<vtkFiberFrameCompositor> Compositor;
  // Colour by a point array: its scalars per point, the 3D texture of them and the table.
  std::string ColorArray;
  vtkSmartPointer<vtkScalarsToColors> ColorTable;
  std::vector<float> ColorValues;
  bool ColorByActive = false;       // this render colours by an array
  vtkMTimeType ColorValuesTime = 0; // MTime of the array the values came from
  std::string ColorValuesName;
  int ColorValuesMode = -1;     // the table's vector mode and component they were made with
  std::string WarnedColorArray; // the missing array last warned about
  bool ColorFieldUploaded = false;
  vtkMTimeType ColorTableUploadTime = 0;
  std::vector<float> ColorTableRGBA; // ColorTableSize RGBA entries over the table's range
  vtkMTimeType ColorTableBuiltTime = 0;
  vtkSmartPointer<vtkTextureObject> ColorFieldTexture;
  vtkSmartPointer<vtkTextureObject> ColorTableTexture;
  static constexpr int ColorTableSize = 1024;
  float ColorRange[2] = { 0.0f, 1.0f }; // log10 of the range for a log-scale table
  bool ColorLog = false;
  float ColorNan[4] = { 0.5f, 0.5f, 0.5f, 1.0f };

  // The CPU backend: the caster, what it was last given (to hand it only changes), its
  // frame and the depth it stops at.
  fibersurfaces::FiberRayCaster Caster;
  const float* CasterPair = nullptr;
  vtkMTimeType CasterPairTime = 0;
  unsigned long CasterMacrocellVersion = 0;
  unsigned long CasterDistanceVersion = 0;
  vtkMTimeType CasterPolygonsTime = 0;
  fibersurfaces::FiberRayCaster::Image Frame;
  std::vector<float> OpaqueDepth;
  vtkSmartPointer<vtkOpenGLFramebufferObject> ResolveFramebuffer; // multisampled depth reads
  vtkSmartPointer<vtkTextureObject> ResolveDepth;
  int ResolveDepthFormat = -1;

  // Seconds the last frame at each subsampling factor took (0: not measured yet), for the
  // adaptive factor.
  double FrameSeconds[MaximumAdaptiveSubsamplingFactor + 1] = {};

  // Uniform values prepared on the CPU.
  int PolygonCount = 0;
  float Closed[MaximumNumberOfPolygons] = {};
  float Colors[MaximumNumberOfPolygons][4] = {};
  std::vector<float> Vertices = std::vector<float>(2 * MaximumNumberOfExactVertices, 0.0f);
  int VertexStart[MaximumNumberOfPolygons] = {};
  int VertexCount[MaximumNumberOfPolygons] = {};
  int ExactMask = 0; // bit p: polygon p takes exact distances (fiber_exact)
};

vtkStandardNewMacro(vtkFiberSurfaceVolumeMapper);

// The VTK-style int enums of the mapper's API are the shared enums' values.
static_assert(vtkFiberSurfaceVolumeMapper::LINEAR ==
      static_cast<int>(fibersurfaces::FiberInterpolation::Linear) &&
    vtkFiberSurfaceVolumeMapper::CUBIC_BSPLINE ==
      static_cast<int>(fibersurfaces::FiberInterpolation::CubicBSpline),
  "one interpolation enum");
static_assert(vtkFiberSurfaceVolumeMapper::BACKEND_AUTO ==
      static_cast<int>(fibersurfaces::FiberBackend::Auto) &&
    vtkFiberSurfaceVolumeMapper::BACKEND_GPU ==
      static_cast<int>(fibersurfaces::FiberBackend::GPU) &&
    vtkFiberSurfaceVolumeMapper::BACKEND_CPU == static_cast<int>(fibersurfaces::FiberBackend::CPU),
  "one backend enum");

vtkFiberSurfaceVolumeMapper::vtkFiberSurfaceVolumeMapper()
  : Internals(new vtkInternals)
{
  this->SetFiberArray1("f1");
  this->SetFiberArray2("f2");
  // The base class would render interactive frames into a reduced-size buffer and blit it
  // without depth; fiber surfaces write depth, so they always render at full resolution.
  this->SetAutoAdjustSampleDistances(0);
  this->SetImageSampleDistance(1.0f);
  this->SetBlendModeToComposite();
  vtkNew<vtkCallbackCommand> forward;
  forward->SetCallback(ForwardMessage);
  forward->SetClientData(this);
  for (vtkObject* helper : { static_cast<vtkObject*>(this->Internals->Pair.Get()),
         static_cast<vtkObject*>(this->Internals->Distance.Get()) })
  {
    helper->AddObserver(vtkCommand::ErrorEvent, forward);
    helper->AddObserver(vtkCommand::WarningEvent, forward);
  }
  this->Internals->Pair->AddObserver(
    vtkCommand::StartEvent, this, &vtkFiberSurfaceVolumeMapper::OnPackingStarted);
}

void vtkFiberSurfaceVolumeMapper::SetReportNoData(bool report)
{
  this->Internals->Pair->SetReportNonFinite(report);
}

bool vtkFiberSurfaceVolumeMapper::GetReportNoData()
{
  return this->Internals->Pair->GetReportNonFinite();
}

void vtkFiberSurfaceVolumeMapper::OnPackingStarted()
{
  this->ReportSetUp(SetUpStage::Packing);
}

void vtkFiberSurfaceVolumeMapper::ReportSetUp(SetUpStage stage)
{
  // Progress observers (the representation, and through it ParaView's progress bar) see
  // which pass runs; each is one pass over the volume, of similar cost.
  static const char* const texts[] = { "Fiber Surface: packing the two fields",
    "Fiber Surface: macrocell ranges (empty-space skipping)",
    "Fiber Surface: macrocell speed bounds (guaranteed hits)", "Fiber Surface: ready" };
  const int index = static_cast<int>(stage);
  this->SetProgressText(texts[index]);
  this->UpdateProgress(index / 3.0);
}

vtkFiberSurfaceVolumeMapper::~vtkFiberSurfaceVolumeMapper()
{
  this->SetFiberArray1(nullptr);
  this->SetFiberArray2(nullptr);
  delete this->Internals;
}

void vtkFiberSurfaceVolumeMapper::SetPolygons(vtkFiberPolygonSet* polygons)
{
  if (polygons && this->Internals->Polygons != polygons)
  {
    // Not Modified(): a new polygon set is a new SDF texture, not a new shader.
    this->Internals->Polygons = polygons;
    this->Internals->Distance->SetPolygons(polygons);
  }
}

std::string vtkFiberSurfaceVolumeMapper::DescribePolygonsLeftOut(int total)
{
  if (total <= MaximumNumberOfPolygons)
  {
    return std::string();
  }
  return total - 1 == MaximumNumberOfPolygons
    ? "polygon " + std::to_string(MaximumNumberOfPolygons) + " is"
    : "polygons " + std::to_string(MaximumNumberOfPolygons) + " to " + std::to_string(total - 1) +
      " are";
}

vtkFiberPolygonSet* vtkFiberSurfaceVolumeMapper::GetPolygons()
{
  return this->Internals->Polygons;
}

bool vtkFiberSurfaceVolumeMapper::GetAllPolygonsOpaque()
{
  vtkFiberPolygonSet* polygons = this->Internals->Polygons;
  const int count =
    polygons ? std::min(polygons->GetNumberOfPolygons(), MaximumNumberOfPolygons) : 0;
  for (int p = 0; p < count; ++p)
  {
    double rgba[4];
    polygons->GetColor(p, rgba);
    if (!(rgba[3] >= 1.0)) // the caster clamps alpha to [0, 1]
    {
      return false;
    }
  }
  return true;
}

void vtkFiberSurfaceVolumeMapper::SetUseCustomRanges(bool use)
{
  this->Internals->Pair->SetUseCustomRanges(use);
}

bool vtkFiberSurfaceVolumeMapper::GetUseCustomRanges()
{
  return this->Internals->Pair->GetUseCustomRanges();
}

void vtkFiberSurfaceVolumeMapper::SetRange1(double lo, double hi)
{
  this->Internals->Pair->SetRange1(lo, hi);
}

void vtkFiberSurfaceVolumeMapper::SetRange2(double lo, double hi)
{
  this->Internals->Pair->SetRange2(lo, hi);
}

void vtkFiberSurfaceVolumeMapper::SetSegmentSize(double voxels)
{
  this->Settings.SegmentSize = voxels;
  this->Settings = this->Settings.Clamped();
}

void vtkFiberSurfaceVolumeMapper::SetRefinementIterations(int iterations)
{
  this->Settings.RefinementIterations = iterations;
  this->Settings = this->Settings.Clamped();
}

void vtkFiberSurfaceVolumeMapper::SetSkipEmptySpace(bool skip)
{
  this->Settings.SkipEmptySpace = skip;
}

void vtkFiberSurfaceVolumeMapper::SetGuaranteedHits(bool guaranteed)
{
  this->Settings.GuaranteedHits = guaranteed;
}

void vtkFiberSurfaceVolumeMapper::SetMinimumStep(double voxels)
{
  this->Settings.MinimumStep = voxels;
  this->Settings = this->Settings.Clamped();
}

void vtkFiberSurfaceVolumeMapper::SetInterpolation(int interpolation)
{
  this->Settings.Interpolation = interpolation == CUBIC_BSPLINE
    ? fibersurfaces::FiberInterpolation::CubicBSpline
    : fibersurfaces::FiberInterpolation::Linear;
}

void vtkFiberSurfaceVolumeMapper::SetManualTrilinear(bool manual)
{
  this->Settings.ManualTrilinear = manual;
}

void vtkFiberSurfaceVolumeMapper::SetExactDistance(bool exact)
{
  this->Settings.ExactDistance = exact;
}

void vtkFiberSurfaceVolumeMapper::SetColorArray(const char* name)
{
  this->Internals->ColorArray = name ? name : ""; // the variant key rebuilds the shader
}

const char* vtkFiberSurfaceVolumeMapper::GetColorArray() const
{
  return this->Internals->ColorArray.c_str();
}

void vtkFiberSurfaceVolumeMapper::SetColorLookupTable(vtkScalarsToColors* table)
{
  this->Internals->ColorTable = table;
}

vtkScalarsToColors* vtkFiberSurfaceVolumeMapper::GetColorLookupTable()
{
  return this->Internals->ColorTable;
}

bool vtkFiberSurfaceVolumeMapper::GetLastColorByArray() const
{
  return this->Internals->ColorByActive;
}

void vtkFiberSurfaceVolumeMapper::PrepareColorField()
{
  vtkInternals& in = *this->Internals;
  in.ColorByActive = false;
  if (in.ColorArray.empty() || !in.ColorTable)
  {
    in.WarnedColorArray.clear();
    return;
  }
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  vtkDataArray* array = image ? image->GetPointData()->GetArray(in.ColorArray.c_str()) : nullptr;
  if (!array)
  {
    if (in.WarnedColorArray != in.ColorArray)
    {
      in.WarnedColorArray = in.ColorArray;
      vtkWarningMacro(<< "Colour by '" << in.ColorArray
                      << "': the input has no point array of that "
                      << "name; the surfaces keep their polygons' colours.");
    }
    return;
  }
  if (array->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    // The caster and the shader read one colour value per point: a shorter array would be
    // read past its end.
    if (in.WarnedColorArray != in.ColorArray)
    {
      in.WarnedColorArray = in.ColorArray;
      vtkWarningMacro(<< "Colour by '" << in.ColorArray << "': the point array holds "
                      << array->GetNumberOfTuples() << " values but the image has "
                      << image->GetNumberOfPoints()
                      << " points; the surfaces keep their polygons' colours.");
    }
    return;
  }
  in.WarnedColorArray.clear();
  const int components = array->GetNumberOfComponents();
  const bool magnitude =
    components > 1 && in.ColorTable->GetVectorMode() == vtkScalarsToColors::MAGNITUDE;
  const int component =
    magnitude ? -1 : std::min(std::max(0, in.ColorTable->GetVectorComponent()), components - 1);
  if (array->GetMTime() != in.ColorValuesTime || in.ColorValuesName != in.ColorArray ||
    component != in.ColorValuesMode ||
    in.ColorValues.size() != static_cast<std::size_t>(array->GetNumberOfTuples()))
  {
    const vtkIdType n = array->GetNumberOfTuples();
    in.ColorValues.resize(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i)
    {
      double value = 0.0;
      if (component >= 0)
      {
        value = array->GetComponent(i, component);
      }
      else
      {
        for (int c = 0; c < components; ++c)
        {
          const double x = array->GetComponent(i, c);
          value += x * x;
        }
        value = std::sqrt(value);
      }
      in.ColorValues[static_cast<std::size_t>(i)] = static_cast<float>(value);
    }
    in.ColorValuesTime = array->GetMTime();
    in.ColorValuesName = in.ColorArray;
    in.ColorValuesMode = component;
    in.ColorFieldUploaded = false;
  }
  // The table, sampled over its range (in log10 for a log-scale table), for both backends.
  vtkScalarsToColors* table = in.ColorTable;
  if (in.ColorTableRGBA.empty() || table->GetMTime() != in.ColorTableBuiltTime)
  {
    const double* range = table->GetRange();
    in.ColorLog = table->UsingLogScale() != 0 && range[0] > 0.0 && range[1] > 0.0;
    const double lo = in.ColorLog ? std::log10(range[0]) : range[0];
    const double hi = in.ColorLog ? std::log10(range[1]) : range[1];
    in.ColorRange[0] = static_cast<float>(lo);
    in.ColorRange[1] = static_cast<float>(hi > lo ? hi : lo + 1e-30);
    in.ColorTableRGBA.assign(4 * vtkInternals::ColorTableSize, 1.0f);
    for (int i = 0; i < vtkInternals::ColorTableSize; ++i)
    {
      const double x = lo + (hi - lo) * i / (vtkInternals::ColorTableSize - 1);
      double rgb[3];
      table->GetColor(in.ColorLog ? std::pow(10.0, x) : x, rgb);
      for (int c = 0; c < 3; ++c)
      {
        in.ColorTableRGBA[4 * i + c] = static_cast<float>(rgb[c]);
      }
    }
    double nan[3] = { 0.5, 0.5, 0.5 };
    table->GetColor(std::nan(""), nan);
    for (int c = 0; c < 3; ++c)
    {
      in.ColorNan[c] = static_cast<float>(nan[c]);
    }
    in.ColorTableBuiltTime = table->GetMTime();
  }
  in.ColorByActive = true;
}

bool vtkFiberSurfaceVolumeMapper::UpdateColorTextures(vtkRenderer* ren)
{
  vtkInternals& in = *this->Internals;
  if (!in.ColorByActive)
  {
    return false;
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!in.ColorFieldTexture || !in.ColorFieldUploaded)
  {
    if (!in.ColorFieldTexture)
    {
      in.ColorFieldTexture = vtkSmartPointer<vtkTextureObject>::New();
    }
    in.ColorFieldTexture->SetContext(window);
    in.ColorFieldTexture->SetMinificationFilter(vtkTextureObject::Linear);
    in.ColorFieldTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    in.ColorFieldTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.ColorFieldTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.ColorFieldTexture->SetWrapR(vtkTextureObject::ClampToEdge);
    in.ColorFieldTexture->Create3DFromRaw(
      in.Dims[0], in.Dims[1], in.Dims[2], 1, VTK_FLOAT, in.ColorValues.data());
    in.ColorFieldUploaded = true;
  }
  vtkScalarsToColors* table = in.ColorTable;
  if (!in.ColorTableTexture || table->GetMTime() != in.ColorTableUploadTime)
  {
    const std::vector<float>& rgba = in.ColorTableRGBA;
    if (!in.ColorTableTexture)
    {
      in.ColorTableTexture = vtkSmartPointer<vtkTextureObject>::New();
    }
    in.ColorTableTexture->SetContext(window);
    in.ColorTableTexture->SetMinificationFilter(vtkTextureObject::Linear);
    in.ColorTableTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    in.ColorTableTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.ColorTableTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.ColorTableTexture->Create2DFromRaw(
      vtkInternals::ColorTableSize, 1, 4, VTK_FLOAT, const_cast<float*>(rgba.data()));
    in.ColorTableUploadTime = table->GetMTime();
  }
  return true;
}

void vtkFiberSurfaceVolumeMapper::SetInteractiveSubsamplingFactor(int factor)
{
  this->Settings.InteractiveSubsamplingFactor = factor;
  this->Settings = this->Settings.Clamped();
}

void vtkFiberSurfaceVolumeMapper::SetInteractiveFrameTime(double seconds)
{
  this->Settings.InteractiveFrameTime = seconds;
  this->Settings = this->Settings.Clamped();
}

void vtkFiberSurfaceVolumeMapper::SetMacrocellSize(int voxels)
{
  this->Settings.MacrocellSize = voxels;
  this->Settings = this->Settings.Clamped();
}

void vtkFiberSurfaceVolumeMapper::SetDistanceFieldResolution(int texels)
{
  this->Internals->Distance->SetResolution(texels);
}

void vtkFiberSurfaceVolumeMapper::SetWholeExtent(const int extent[6])
{
  // Read by the next PrepareInput, which runs at every render: no Modified (no shader
  // rebuild, since the uniforms carry it).
  std::copy(extent, extent + 6, this->Internals->WholeExtent);
}

void vtkFiberSurfaceVolumeMapper::GetWholeExtent(int extent[6])
{
  std::copy(this->Internals->WholeExtent, this->Internals->WholeExtent + 6, extent);
}

int vtkFiberSurfaceVolumeMapper::GetDistanceFieldResolution()
{
  return this->Internals->Distance->GetResolution();
}

bool vtkFiberSurfaceVolumeMapper::PrepareInput()
{
  this->LastInputValid = false;
  vtkAlgorithm* producer = this->GetInputAlgorithm();
  if (!producer)
  {
    this->ReportInputError("No input: connect a vtkImageData with two point arrays.");
    return false;
  }
  producer->Update();
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  if (!image)
  {
    vtkDataObject* data = this->GetInputDataObject(0, 0);
    this->ReportInputError(std::string("Fiber surfaces need vtkImageData input, not ") +
      (data ? data->GetClassName() : "nothing") + ".");
    return false;
  }
  const char* names[2] = { this->FiberArray1, this->FiberArray2 };
  vtkDataArray* arrays[2] = { nullptr, nullptr };
  for (int c = 0; c < 2; ++c)
  {
    if (!names[c] || !*names[c])
    {
      this->ReportInputError("FiberArray" + std::to_string(c + 1) + " is not set.");
      return false;
    }
    // The rule and the words the representation and the filters use (FiberFieldArrays.h).
    std::string why;
    arrays[c] =
      fibersurfaces::FindFieldArray(image, names[c], vtkDataObject::FIELD_ASSOCIATION_POINTS, why);
    if (!arrays[c])
    {
      this->ReportInputError("FiberArray" + std::to_string(c + 1) + ": " + why + ".");
      return false;
    }
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    this->ReportInputError("Fiber surfaces need at least 2 points along each axis; the input is " +
      std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) +
      ".");
    return false;
  }
  vtkFiberFieldPair* pair = this->Internals->Pair;
  pair->SetField1(arrays[0]);
  pair->SetField2(arrays[1]);
  if (!pair->Update())
  {
    this->Internals->LastInputError = "the field pair"; // it has reported why
    return false;
  }
  std::copy(dims, dims + 3, this->Internals->Dims);
  // The owned points, from the ghost cells: once per change of the input, not per frame.
  int extent[6];
  image->GetExtent(extent);
  vtkDataArray* ghosts = image->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  vtkInternals& cached = *this->Internals;
  if (ghosts != cached.OwnedFromGhosts || (ghosts && ghosts->GetMTime() != cached.OwnedFromTime) ||
    !std::equal(extent, extent + 6, cached.OwnedFromExtent))
  {
    fibersurfaces::OwnedPointExtent(image, cached.OwnedExtent);
    cached.OwnedFromGhosts = ghosts;
    cached.OwnedFromTime = ghosts ? ghosts->GetMTime() : 0;
    std::copy(extent, extent + 6, cached.OwnedFromExtent);
  }
  const int* owned = cached.OwnedExtent;
  const int* whole = this->Internals->WholeExtent;
  bool inWhole = true;
  for (int a = 0; a < 3; ++a)
  {
    this->Internals->OwnedLo[a] = owned[2 * a] - extent[2 * a];
    this->Internals->OwnedHi[a] = owned[2 * a + 1] - extent[2 * a];
    inWhole = inWhole && whole[2 * a] <= extent[2 * a] && extent[2 * a + 1] <= whole[2 * a + 1];
  }
  for (int a = 0; a < 3; ++a)
  {
    this->Internals->WholeLo[a] = inWhole ? whole[2 * a] - extent[2 * a] : 0;
    this->Internals->WholeHi[a] = inWhole ? whole[2 * a + 1] - extent[2 * a] : dims[a] - 1;
  }

  // Hand the packed pair to the base class as its scalars, on its private shallow copy of
  // the input so that the user's dataset is left alone. The pair takes FiberArray1's name
  // and replaces that array in the copy only: the selected scalar array must also exist on
  // the input itself, because ParaView's vtkPVLODVolume (CanRender) looks it up there and
  // draws nothing when it is missing.
  vtkFloatArray* packed = pair->GetOutput();
  if (!packed->GetName() || std::string(packed->GetName()) != names[0])
  {
    packed->SetName(names[0]);
  }
  this->CloneInputs();
  vtkDataSet* clone = this->GetTransformedInput(0);
  if (!clone)
  {
    return false;
  }
  if (clone->GetPointData()->GetAbstractArray(names[0]) != packed)
  {
    clone->GetPointData()->AddArray(packed); // replaces the copy's FiberArray1
  }
  this->SetScalarMode(VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  this->SelectScalarArray(names[0]);
  this->LastInputValid = true;
  this->Internals->LastInputError.clear();
  return true;
}

void vtkFiberSurfaceVolumeMapper::ReportInputError(const std::string& error)
{
  // Once per problem, not at every frame: the mapper is asked to render again and again.
  if (error != this->Internals->LastInputError)
  {
    this->Internals->LastInputError = error;
    vtkErrorMacro(<< error);
  }
}

void vtkFiberSurfaceVolumeMapper::GetRange1(double range[2])
{
  this->Internals->Pair->GetRange1(range);
}

void vtkFiberSurfaceVolumeMapper::GetRange2(double range[2])
{
  this->Internals->Pair->GetRange2(range);
}

void vtkFiberSurfaceVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  // Threads for this frame's work (packing, distance planes, macrocells, the CPU caster)
  // without changing the process's vtkSMPTools backend (FiberThreads.h).
  fibersurfaces::OnPreferredSMPBackend([&] { this->RenderFrame(ren, vol); });
}

void vtkFiberSurfaceVolumeMapper::RenderFrame(vtkRenderer* ren, vtkVolume* vol)
{
  if (!this->PrepareInput())
  {
    return;
  }
  this->PrepareColorField();
  // The surface is the preimage of the polygon boundary under the trilinear interpolant;
  // nearest-neighbour sampling (vtkVolumeProperty's default) would terrace it into voxels.
  if (vol && vol->GetProperty() &&
    vol->GetProperty()->GetInterpolationType() != VTK_LINEAR_INTERPOLATION)
  {
    vol->GetProperty()->SetInterpolationTypeToLinear();
  }
  this->Superclass::Render(ren, vol);
}

void vtkFiberSurfaceVolumeMapper::InstallShaderReplacements(vtkVolume* vol)
{
  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  // The reconstruction filter and whether open polylines are drawn are compiled in (see
  // Shaders/FiberSurfaceSampling.glsl and FiberSurfaceDistance.glsl: a software rasteriser
  // pays for code in the sample loop whether it runs or not), so they are part of what is
  // installed; everything else is a uniform.
  vtkFiberPolygonSet* polygons = this->Internals->Polygons;
  bool openPolylines = false;
  for (int p = 0; p < std::min(polygons->GetNumberOfPolygons(), MaximumNumberOfPolygons); ++p)
  {
    openPolylines = openPolylines || !polygons->GetClosed(p);
  }
  const bool bspline =
    this->Settings.Interpolation == fibersurfaces::FiberInterpolation::CubicBSpline;
  const bool colorBy = this->Internals->ColorByActive;
  const int variant = (colorBy ? 8 : 0) + (bspline ? 4 : 0) +
    (this->Settings.ManualTrilinear ? 2 : 0) + (openPolylines ? 1 : 0);
  if (this->Internals->InstalledOn == shaderProperty &&
    this->Internals->InstalledVariant == variant)
  {
    return; // re-adding would change the shader MTime and force a rebuild
  }
  if (this->Internals->InstalledOn == shaderProperty)
  {
    shaderProperty->ClearFragmentShaderReplacement("//VTK::CustomUniforms::Dec", true);
  }
  else
  {
    // Pre-replacements (replaceFirst = true) run before the mapper's own substitutions, so a
    // replacement that keeps its tag still gets the mapper's code after ours.
    // The replacement keeps its tag first, so the mapper's own declarations come before ours.
    const std::string functions = std::string("//VTK::Shading::Dec\n") + FiberSurfaceSampling +
      FiberSurfaceDistance + FiberSurfaceTraversal + FiberSurfaceShading;
    shaderProperty->AddFragmentShaderReplacement("//VTK::Shading::Dec", true, functions, false);
    shaderProperty->AddFragmentShaderReplacement(
      "//VTK::Shading::Init", true, FiberSurfaceRayCast, false);
    shaderProperty->AddFragmentShaderReplacement(
      "//VTK::Base::Exit", true, FiberSurfaceExit, false);
  }
  // The shader's array sizes come from the constants the uniforms are filled from.
  const std::string declarations = "#define FIBER_MAX_POLYGONS " +
    std::to_string(MaximumNumberOfPolygons) + "\n#define FIBER_MAX_VERTICES " +
    std::to_string(MaximumNumberOfExactVertices) + "\n#define FIBER_MAX_LIGHTS " +
    std::to_string(MaximumNumberOfLights) + "\n#define FIBER_BSPLINE " + (bspline ? "1" : "0") +
    "\n#define FIBER_MANUAL_TRILINEAR " + (this->Settings.ManualTrilinear ? "1" : "0") +
    "\n#define FIBER_OPEN_POLYLINES " + (openPolylines ? "1" : "0") + "\n#define FIBER_COLOR_BY " +
    (colorBy ? "1" : "0") + "\n#define FIBER_FLOOR_RUN_LIMIT " +
    std::to_string(fibersurfaces::MarchPolicy<float>::FloorRunLimit) + "\n" +
    FiberSurfaceDeclarations;
  shaderProperty->AddFragmentShaderReplacement(
    "//VTK::CustomUniforms::Dec", true, declarations, false);
  this->Internals->InstalledOn = shaderProperty;
  this->Internals->InstalledVariant = variant;
}

void vtkFiberSurfaceVolumeMapper::UpdateSharedData()
{
  vtkInternals& in = *this->Internals;
  // Macrocells: from the packed pair, only when the data or the cell size changed.
  vtkFloatArray* packed = in.Pair->GetOutput();
  const int halo =
    this->Settings.Interpolation == fibersurfaces::FiberInterpolation::CubicBSpline ? 1 : 0;
  if (in.MacrocellRanges.empty() || packed->GetMTime() != in.MacrocellPairTime ||
    in.MacrocellSizeBuilt != this->Settings.MacrocellSize || in.Layout.Halo != halo)
  {
    // Seconds for large volumes: the mapper is a vtkAlgorithm, so progress observers (a
    // representation, a progress bar) see it.
    const auto start = std::chrono::steady_clock::now();
    this->ReportSetUp(SetUpStage::MacrocellRanges);
    in.Layout = fibersurfaces::MacrocellLayout::Make(in.Dims, this->Settings.MacrocellSize, halo);
    in.MacrocellRanges.assign(4 * in.Layout.NumberOfMacrocells(), 0.0f);
    fibersurfaces::ComputeMacrocellRanges(
      packed->GetPointer(0), in.Layout, in.MacrocellRanges.data());
    this->ReportSetUp(SetUpStage::MacrocellSpeeds);
    in.MacrocellSpeeds.assign(in.Layout.NumberOfMacrocells(), 0.0f);
    fibersurfaces::ComputeMacrocellSpeedBounds(
      packed->GetPointer(0), in.Layout, in.MacrocellSpeeds.data());
    this->ReportSetUp(SetUpStage::Done);
    in.MacrocellPairTime = packed->GetMTime();
    in.MacrocellSizeBuilt = this->Settings.MacrocellSize;
    ++in.MacrocellVersion;
    this->LastMacrocellMilliseconds = MillisecondsSince(start);
    ++this->MacrocellBuildCount;
  }

  // Signed distance fields: rebuilt by the SDF object only when polygons or ranges changed.
  vtkFiberSignedDistanceField* distance = in.Distance;
  distance->SetPolygons(in.Polygons);
  distance->SetRange1(in.Pair->GetUsedRange1());
  distance->SetRange2(in.Pair->GetUsedRange2());
  const auto start = std::chrono::steady_clock::now();
  distance->Update();
  const vtkMTimeType sdfTime = std::max(distance->GetMTime(), in.Polygons->GetMTime());
  if (sdfTime != in.DistanceBuiltTime)
  {
    in.DistanceBuiltTime = sdfTime;
    ++in.DistanceVersion;
    this->LastDistanceFieldMilliseconds = MillisecondsSince(start);
    ++this->DistanceFieldBuildCount;
  }
}

void vtkFiberSurfaceVolumeMapper::UploadTextures(vtkRenderer* ren)
{
  vtkInternals& in = *this->Internals;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!in.MacrocellTexture || in.MacrocellUploadedVersion != in.MacrocellVersion)
  {
    auto upload = [&](vtkSmartPointer<vtkTextureObject>& texture, int components, float* data) {
      if (!texture)
      {
        texture = vtkSmartPointer<vtkTextureObject>::New();
      }
      texture->SetContext(window);
      texture->SetMinificationFilter(vtkTextureObject::Nearest);
      texture->SetMagnificationFilter(vtkTextureObject::Nearest);
      texture->SetWrapS(vtkTextureObject::ClampToEdge);
      texture->SetWrapT(vtkTextureObject::ClampToEdge);
      texture->SetWrapR(vtkTextureObject::ClampToEdge);
      texture->Create3DFromRaw(
        in.Layout.Cells[0], in.Layout.Cells[1], in.Layout.Cells[2], components, VTK_FLOAT, data);
    };
    upload(in.MacrocellTexture, 4, in.MacrocellRanges.data());
    upload(in.SpeedTexture, 1, in.MacrocellSpeeds.data());
    in.MacrocellUploadedVersion = in.MacrocellVersion;
  }
  if (!in.DistanceTexture || in.DistanceUploadedVersion != in.DistanceVersion)
  {
    const auto start = std::chrono::steady_clock::now();
    vtkFiberSignedDistanceField* distance = in.Distance;
    const int r = distance->GetResolution();
    const std::size_t texels = static_cast<std::size_t>(r) * r;
    std::vector<float> rgba(4 * texels, static_cast<float>(distance->GetMaximumDistance()));
    const int planes = std::min(distance->GetNumberOfPlanes(), MaximumNumberOfPolygons);
    for (int p = 0; p < planes; ++p)
    {
      const float* plane = distance->GetPlane(p);
      for (std::size_t t = 0; t < texels; ++t)
      {
        rgba[4 * t + p] = plane[t];
      }
    }
    if (!in.DistanceTexture)
    {
      in.DistanceTexture = vtkSmartPointer<vtkTextureObject>::New();
    }
    in.DistanceTexture->SetContext(window);
    in.DistanceTexture->SetMinificationFilter(vtkTextureObject::Linear);
    in.DistanceTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    in.DistanceTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    in.DistanceTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    in.DistanceTexture->Create2DFromRaw(r, r, 4, VTK_FLOAT, rgba.data());
    if (in.DistanceUploadedVersion != in.DistanceVersion)
    {
      this->LastDistanceFieldMilliseconds += MillisecondsSince(start); // an edit's whole cost
    }
    in.DistanceUploadedVersion = in.DistanceVersion;
  }
}

void vtkFiberSurfaceVolumeMapper::SetFiberArray1(const char* name)
{
  const std::string current = this->FiberArray1 ? this->FiberArray1 : "";
  if (name && current == name)
  {
    return;
  }
  if (!name && !this->FiberArray1)
  {
    return;
  }
  delete[] this->FiberArray1;
  this->FiberArray1 = nullptr;
  if (name)
  {
    this->FiberArray1 = new char[std::strlen(name) + 1];
    std::strcpy(this->FiberArray1, name);
    this->SetScalarMode(VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
    this->SelectScalarArray(name);
  }
  this->Modified();
}

const char* vtkFiberSurfaceVolumeMapper::GetOpenGLRenderer() const
{
  return this->Internals->Renderer.c_str();
}

void vtkFiberSurfaceVolumeMapper::WarnAboutLoopLimits()
{
  vtkInternals& in = *this->Internals;
  // Mesa's llvmpipe (software OpenGL) ends a shader invocation once one counter, shared by
  // all its loops, reaches LlvmpipeLoopIterations for a group of pixels; each fixed-step
  // sample costs a few iterations (see LlvmpipeSampleBudget). Rays would silently lose the
  // surfaces far along them, so say so. GPUs have no such limit.
  if (this->Settings.GuaranteedHits || in.Renderer.find("llvmpipe") == std::string::npos)
  {
    return;
  }
  const int polygons = std::min(in.Polygons->GetNumberOfPolygons(), MaximumNumberOfPolygons);
  const int budget = LlvmpipeSampleBudget(polygons);
  const double diagonal = std::sqrt(double(in.Dims[0] - 1) * (in.Dims[0] - 1) +
    double(in.Dims[1] - 1) * (in.Dims[1] - 1) + double(in.Dims[2] - 1) * (in.Dims[2] - 1));
  const double samples = diagonal / this->Settings.SegmentSize;
  const bool changed = this->Settings.SegmentSize != in.LoopWarningSegment ||
    !std::equal(in.Dims, in.Dims + 3, in.LoopWarningDims) || polygons != in.LoopWarningPolygons;
  if (samples > budget && changed)
  {
    vtkWarningMacro(<< "SegmentSize " << this->Settings.SegmentSize << " voxels gives up to "
                    << static_cast<long long>(samples) << " samples along the "
                    << static_cast<long long>(diagonal)
                    << "-voxel diagonal; llvmpipe (software OpenGL) stops shader loops after "
                       "about "
                    << budget << " samples per ray with " << polygons
                    << " polygon(s), so surfaces far along a ray may be missed. Use a segment "
                       "of at least "
                    << diagonal / budget << " voxels, or a GPU.");
  }
  if (changed)
  {
    in.LoopWarningPolygons = polygons;
    in.LoopWarningSegment = this->Settings.SegmentSize;
    std::copy(in.Dims, in.Dims + 3, in.LoopWarningDims);
  }
}

void vtkFiberSurfaceVolumeMapper::PreparePolygons()
{
  vtkInternals& in = *this->Internals;
  vtkFiberPolygonSet* polygons = in.Polygons;
  const int total = polygons->GetNumberOfPolygons();
  const bool warn = polygons->GetMTime() != in.WarnedPolygonsTime;
  in.WarnedPolygonsTime = polygons->GetMTime();
  if (total > MaximumNumberOfPolygons && warn)
  {
    vtkWarningMacro(<< total << " control polygons given; this mapper draws at most "
                    << MaximumNumberOfPolygons << " (0 to " << MaximumNumberOfPolygons - 1 << "), "
                    << DescribePolygonsLeftOut(total) << " not drawn.");
  }
  in.PolygonCount = std::min(total, MaximumNumberOfPolygons);
  // Vertices of every drawn polygon, normalised: open polylines need them for the chord
  // test, closed polygons for exact distances. Invalid polygons get none (never hit).
  const auto map =
    fibersurfaces::FiberRangeMap::FromDataRange(in.Pair->GetUsedRange1(), in.Pair->GetUsedRange2());
  bool fits = true;
  std::vector<int> dropped;
  in.Drawn = fibersurfaces::FiberRayCaster::DrawnPolygons(
    polygons, in.Distance, map, MaximumNumberOfExactVertices, &fits, &dropped);
  if (!fits && warn)
  {
    // The budget is shared in polygon order: a polygon that does not fit loses only its own
    // exact distances (or, an open polyline, its chord test), never the others'.
    for (int p : dropped)
    {
      int used = 0; // by the polygons before p
      for (int q = 0; q < p; ++q)
      {
        used += static_cast<int>(in.Drawn[q].Vertices.size());
      }
      const int vertices = static_cast<int>(polygons->GetCleanVertices(p).size());
      if (polygons->GetClosed(p))
      {
        vtkWarningMacro(<< "Polygon " << p << " has " << vertices
                        << " vertices, more than the exact-distance budget has left ("
                        << MaximumNumberOfExactVertices - used << " of "
                        << MaximumNumberOfExactVertices
                        << "): its distances come from the SDF texture alone, so its corners are "
                           "rounded by about a texel; the other polygons keep exact distances.");
      }
      else
      {
        vtkWarningMacro(<< "Open polyline " << p << " is not drawn: it has " << vertices
                        << " vertices, more than the " << MaximumNumberOfExactVertices - used
                        << " left of the " << MaximumNumberOfExactVertices
                        << " the mapper holds (simplify it, or close it).");
      }
    }
  }
}

void vtkFiberSurfaceVolumeMapper::UpdateUniforms(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  int used = 0;
  for (int p = 0; p < MaximumNumberOfPolygons; ++p)
  {
    in.VertexStart[p] = used;
    in.VertexCount[p] = 0;
    in.Closed[p] = 1.0f;
    std::fill(in.Colors[p], in.Colors[p] + 4, 0.0f);
    if (p >= static_cast<int>(in.Drawn.size()))
    {
      continue;
    }
    const auto& polygon = in.Drawn[p];
    std::copy(polygon.Color, polygon.Color + 4, in.Colors[p]);
    in.Closed[p] = polygon.Closed ? 1.0f : 0.0f;
    for (const auto& u : polygon.Vertices)
    {
      in.Vertices[2 * used] = u[0];
      in.Vertices[2 * used + 1] = u[1];
      ++used;
    }
    in.VertexCount[p] = static_cast<int>(polygon.Vertices.size());
  }
  in.ExactMask = 0;
  for (int p = 0; p < static_cast<int>(in.Drawn.size()) && this->Settings.ExactDistance; ++p)
  {
    in.ExactMask |= in.Drawn[p].Exact ? 1 << p : 0;
  }

  vtkUniforms* uniforms = vol->GetShaderProperty()->GetFragmentCustomUniforms();
  const float dims[3] = { static_cast<float>(in.Dims[0]), static_cast<float>(in.Dims[1]),
    static_cast<float>(in.Dims[2]) };
  const float cells[3] = { static_cast<float>(in.Layout.Cells[0]),
    static_cast<float>(in.Layout.Cells[1]), static_cast<float>(in.Layout.Cells[2]) };
  uniforms->SetUniform3f("fiber_dims", dims);
  float ownedLo[3], ownedHi[3];
  for (int a = 0; a < 3; ++a)
  {
    ownedLo[a] = static_cast<float>(in.OwnedLo[a]);
    ownedHi[a] = static_cast<float>(in.OwnedHi[a]);
  }
  uniforms->SetUniform3f("fiber_ownedLo", ownedLo);
  uniforms->SetUniform3f("fiber_ownedHi", ownedHi);
  float wholeLo[3], wholeHi[3];
  int piece = 0;
  for (int a = 0; a < 3; ++a)
  {
    wholeLo[a] = static_cast<float>(in.WholeLo[a]);
    wholeHi[a] = static_cast<float>(in.WholeHi[a]);
    piece |= in.WholeLo[a] != in.OwnedLo[a] || in.WholeHi[a] != in.OwnedHi[a] ? 1 : 0;
  }
  uniforms->SetUniform3f("fiber_wholeLo", wholeLo);
  uniforms->SetUniform3f("fiber_wholeHi", wholeHi);
  uniforms->SetUniformi("fiber_piece", piece);
  uniforms->SetUniform3f("fiber_macrocellCount", cells);
  uniforms->SetUniformf("fiber_macrocellSize", static_cast<float>(in.Layout.CellSize));
  uniforms->SetUniformf("fiber_segment", static_cast<float>(this->Settings.SegmentSize));
  uniforms->SetUniformi("fiber_refineSteps", this->Settings.RefinementIterations);
  uniforms->SetUniformf("fiber_refineTolerance",
    static_cast<float>(fibersurfaces::FiberRenderSettings::RefinementTolerance));
  uniforms->SetUniformi("fiber_skipEmpty", this->Settings.SkipEmptySpace ? 1 : 0);
  uniforms->SetUniformi("fiber_guaranteed", this->Settings.GuaranteedHits ? 1 : 0);
  uniforms->SetUniformi("fiber_exact", in.ExactMask);
  uniforms->SetUniformf("fiber_minimumStep", static_cast<float>(this->Settings.MinimumStep));
  uniforms->SetUniformi("fiber_polygonCount", in.PolygonCount);
  uniforms->SetUniform4f("fiber_closed", in.Closed);
  uniforms->SetUniform4fv("fiber_colors", MaximumNumberOfPolygons, in.Colors);
  uniforms->SetUniform2fv("fiber_vertices", MaximumNumberOfExactVertices,
    reinterpret_cast<const float(*)[2]>(in.Vertices.data()));
  uniforms->SetUniform1iv("fiber_vertexStart", MaximumNumberOfPolygons, in.VertexStart);
  uniforms->SetUniform1iv("fiber_vertexCount", MaximumNumberOfPolygons, in.VertexCount);
  uniforms->SetUniformf("fiber_sdfResolution", static_cast<float>(in.Distance->GetResolution()));
  const fibersurfaces::FiberRayCaster::Material shading = CollectMaterial(ren, vol);
  const float material[4] = { shading.Ambient, shading.Diffuse, shading.Specular,
    shading.SpecularPower };
  uniforms->SetUniform4f("fiber_material", material);
  uniforms->SetUniformi("fiber_lightCount", shading.NumberOfLights);
  uniforms->SetUniform3fv("fiber_lightDirection", MaximumNumberOfLights, shading.LightDirection);
  uniforms->SetUniform3fv("fiber_lightColor", MaximumNumberOfLights, shading.LightColor);
  uniforms->SetUniformi("fiber_sdf", in.DistanceTexture->GetTextureUnit());
  uniforms->SetUniformi("fiber_macrocells", in.MacrocellTexture->GetTextureUnit());
  uniforms->SetUniformi("fiber_macrocellSpeed", in.SpeedTexture->GetTextureUnit());
  if (in.ColorByActive && in.ColorFieldTexture && in.ColorTableTexture)
  {
    uniforms->SetUniformi("fiber_colorField", in.ColorFieldTexture->GetTextureUnit());
    uniforms->SetUniformi("fiber_colorTable", in.ColorTableTexture->GetTextureUnit());
    uniforms->SetUniform2f("fiber_colorRange", in.ColorRange);
    uniforms->SetUniformi("fiber_colorLog", in.ColorLog ? 1 : 0);
    uniforms->SetUniform4f("fiber_colorNan", in.ColorNan);
  }
}

void vtkFiberSurfaceVolumeMapper::SetBackend(int backend)
{
  this->Settings.Backend = backend == BACKEND_GPU || backend == BACKEND_CPU
    ? static_cast<fibersurfaces::FiberBackend>(backend)
    : fibersurfaces::FiberBackend::Auto;
}

bool vtkFiberSurfaceVolumeMapper::IsSoftwareRenderer(const char* glRenderer)
{
  // Mesa's gallium software drivers (llvmpipe, softpipe, and OSMesa, which reports one of
  // them), OpenSWR, Mesa's classic swrast, and the software fallbacks of other platforms.
  std::string text = glRenderer ? glRenderer : "";
  std::transform(
    text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* name : { "llvmpipe", "softpipe", "swr", "software rasterizer", "osmesa",
         "gdi generic", "microsoft basic render" })
  {
    if (text.find(name) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

void vtkFiberSurfaceVolumeMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  if (!this->LastInputValid)
  {
    return;
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro(<< "Fiber surfaces need an OpenGL render window.");
    return;
  }
  vtkInternals& in = *this->Internals;
  if (in.Renderer.empty())
  {
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    in.Renderer = renderer ? renderer : "unknown";
  }
  this->UpdateSharedData();
  this->PreparePolygons();
  // Picking goes through the base class's selection passes, which only the GPU path has.
  const bool cpu = !ren->GetSelector() &&
    (this->Settings.Backend == fibersurfaces::FiberBackend::CPU ||
      (this->Settings.Backend == fibersurfaces::FiberBackend::Auto &&
        IsSoftwareRenderer(in.Renderer.c_str())));
  const int backend = cpu ? BACKEND_CPU : BACKEND_GPU;
  if (backend != this->LastBackend)
  {
    // The adaptive subsampling factor learns frame times per backend.
    std::fill(in.FrameSeconds, in.FrameSeconds + MaximumAdaptiveSubsamplingFactor + 1, 0.0);
  }
  this->LastBackend = backend;
  if (cpu)
  {
    this->RenderOnCPU(ren, vol);
  }
  else
  {
    this->RenderOnGPU(ren, vol);
  }
}

void vtkFiberSurfaceVolumeMapper::RenderOnGPU(vtkRenderer* ren, vtkVolume* vol)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  this->LastSamples = 0;
  this->LastRaysAlongBoundaries = 0;
  this->LastCasterMilliseconds = 0.0;
  this->LastMapperMilliseconds = 0.0;
  // The base class uploads the field pair as one 3D texture and, unlike its partitioned
  // mode, does not split it: refuse (once per input size) instead of letting the upload fail.
  const int* dims = this->Internals->Dims;
  const int maximum = vtkTextureObject::GetMaximumTextureSize3D(window);
  if (maximum > 0 && (dims[0] > maximum || dims[1] > maximum || dims[2] > maximum))
  {
    if (!std::equal(dims, dims + 3, this->Internals->RefusedDims))
    {
      std::copy(dims, dims + 3, this->Internals->RefusedDims);
      vtkErrorMacro(<< "The volume has " << dims[0] << " x " << dims[1] << " x " << dims[2]
                    << " points, beyond this OpenGL implementation's 3D texture limit of "
                    << maximum << " per axis (GL_MAX_3D_TEXTURE_SIZE); resample or crop it "
                    << "(e.g. Resample To Image, Extract Subset) to draw its fiber surfaces.");
    }
    this->LastInputValid = false;
    return;
  }
  this->WarnAboutLoopLimits();
  this->InstallShaderReplacements(vol);
  this->UploadTextures(ren);
  this->Internals->DistanceTexture->Activate();
  this->Internals->MacrocellTexture->Activate();
  this->Internals->SpeedTexture->Activate();
  const bool colorBy = this->UpdateColorTextures(ren);
  if (colorBy)
  {
    this->Internals->ColorFieldTexture->Activate();
    this->Internals->ColorTableTexture->Activate();
  }
  this->UpdateUniforms(ren, vol);

  // Fiber surfaces write depth: ask the base class to leave the GL state to us, and set the
  // state a surface with premultiplied colour needs.
  vtkInformation* keys = vol->GetPropertyKeys();
  if (!keys)
  {
    vtkNew<vtkInformation> newKeys;
    vol->SetPropertyKeys(newKeys);
    keys = newKeys;
  }
  const bool hadOverride = keys->Has(vtkOpenGLActor::GLDepthMaskOverride()) != 0;
  const int previousOverride = hadOverride ? keys->Get(vtkOpenGLActor::GLDepthMaskOverride()) : 0;
  keys->Set(vtkOpenGLActor::GLDepthMaskOverride(), 2);
  {
    vtkOpenGLState* state = window->GetState();
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
    vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LEQUAL);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    state->vtkglEnable(GL_CULL_FACE);
    state->vtkglCullFace(GL_BACK);
    const int factor = this->SubsamplingFactorFor(ren, vol, true);
    const auto start = std::chrono::steady_clock::now();
    this->LastSubsamplingFactor =
      factor > 1 && this->RenderSubsampled(ren, vol, factor) ? factor : 1;
    if (this->LastSubsamplingFactor == 1)
    {
      this->Superclass::GPURender(ren, vol); // ends with glFinish: the time is the frame's
    }
    if (this->LastSubsamplingFactor <= MaximumAdaptiveSubsamplingFactor)
    {
      this->Internals->FrameSeconds[this->LastSubsamplingFactor] = 1e-3 * MillisecondsSince(start);
    }
  }
  if (hadOverride)
  {
    keys->Set(vtkOpenGLActor::GLDepthMaskOverride(), previousOverride);
  }
  else
  {
    keys->Remove(vtkOpenGLActor::GLDepthMaskOverride());
  }
  if (colorBy)
  {
    this->Internals->ColorTableTexture->Deactivate();
    this->Internals->ColorFieldTexture->Deactivate();
  }
  this->Internals->SpeedTexture->Deactivate();
  this->Internals->MacrocellTexture->Deactivate();
  this->Internals->DistanceTexture->Deactivate();
}

int vtkFiberSurfaceVolumeMapper::SubsamplingFactorFor(
  vtkRenderer* ren, vtkVolume* vol, bool blitsDepth)
{
  const double allocated = vol->GetAllocatedRenderTime();
  if (!this->Settings.InteractiveSubsampling || this->Settings.InteractiveSubsamplingFactor == 1 ||
    !(allocated < 1.0) || ren->GetSelector())
  {
    return 1;
  }
  // Off screen, the renderer's viewport must be one piece of one image: no tiled rendering
  // (large screenshots, tile displays), no stereo or off-axis projection.
  vtkRenderWindow* window = ren->GetRenderWindow();
  double tile[4];
  window->GetTileViewport(tile);
  int tileScale[2];
  window->GetTileScale(tileScale);
  vtkCamera* camera = ren->GetActiveCamera();
  if (tileScale[0] != 1 || tileScale[1] != 1 || tile[0] != 0.0 || tile[1] != 0.0 ||
    tile[2] != 1.0 || tile[3] != 1.0 || window->GetStereoRender() ||
    camera->GetUseOffAxisProjection())
  {
    return 1;
  }
  // The scene's depth is downsampled with a scaling blit, which a multisampled framebuffer
  // does not allow.
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);
  if (blitsDepth && samples > 0)
  {
    return 1;
  }
  if (this->Settings.InteractiveSubsamplingFactor > 0)
  {
    return this->Settings.InteractiveSubsamplingFactor;
  }
  // Adaptive: the smallest factor whose frame fits the allocated time, or the interactive
  // frame time where that is shorter. A factor not measured yet is estimated from the
  // nearest measured one, frame time being about proportional to the number of rays.
  const double frameTime = this->Settings.InteractiveFrameTime;
  const double budget = frameTime > 0.0 ? std::min(allocated, frameTime) : allocated;
  const double* seconds = this->Internals->FrameSeconds;
  for (int factor = 1; factor <= MaximumAdaptiveSubsamplingFactor; ++factor)
  {
    double estimate = seconds[factor];
    for (int d = 1; estimate <= 0.0 && d < MaximumAdaptiveSubsamplingFactor; ++d)
    {
      for (int known : { factor - d, factor + d })
      {
        if (estimate <= 0.0 && known >= 1 && known <= MaximumAdaptiveSubsamplingFactor &&
          seconds[known] > 0.0)
        {
          estimate = seconds[known] * known * known / (factor * factor);
        }
      }
    }
    if (estimate <= 0.0)
    {
      return 2; // nothing measured yet: the first frame is an interactive one
    }
    if (estimate <= budget)
    {
      return factor;
    }
  }
  return MaximumAdaptiveSubsamplingFactor;
}

bool vtkFiberSurfaceVolumeMapper::RenderSubsampled(vtkRenderer* ren, vtkVolume* vol, int factor)
{
  vtkInternals& in = *this->Internals;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  int full[2], origin[2];
  ren->GetTiledSizeAndOrigin(full, full + 1, origin, origin + 1);
  const int size[2] = { (full[0] + factor - 1) / factor, (full[1] + factor - 1) / factor };
  if (full[0] < 2 || full[1] < 2)
  {
    return false;
  }

  // The framebuffer: premultiplied colour and a depth buffer of the scene's depth format (a
  // depth blit needs equal formats), so that the scene's depth can be blitted into it.
  const int depthFormat = ReadFramebufferDepthFormat();
  if (in.SubsampleFramebuffer && depthFormat != in.SubsampleDepthFormat)
  {
    in.SubsampleFramebuffer->ReleaseGraphicsResources(window);
    in.SubsampleFramebuffer = nullptr;
  }
  if (depthFormat < 0)
  {
    return false;
  }
  if (!in.SubsampleFramebuffer)
  {
    in.SubsampleColor = vtkSmartPointer<vtkTextureObject>::New();
    in.SubsampleColor->SetContext(window);
    in.SubsampleColor->Allocate2D(size[0], size[1], 4, VTK_UNSIGNED_CHAR);
    in.SubsampleDepth = NewDepthTexture(window, depthFormat, size[0], size[1]);
    in.SubsampleDepthFormat = depthFormat;
    in.SubsampleFramebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.SubsampleFramebuffer->SetContext(window);
    state->PushFramebufferBindings();
    in.SubsampleFramebuffer->Bind();
    in.SubsampleFramebuffer->AddColorAttachment(0, in.SubsampleColor);
    in.SubsampleFramebuffer->AddDepthAttachment(in.SubsampleDepth);
    const bool complete = in.SubsampleFramebuffer->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
    state->PopFramebufferBindings();
    if (!complete)
    {
      in.SubsampleFramebuffer = nullptr;
      return false;
    }
  }
  int last[2];
  in.SubsampleFramebuffer->GetLastSize(last);
  if (last[0] != size[0] || last[1] != size[1])
  {
    in.SubsampleFramebuffer->Resize(size[0], size[1]);
  }

  // Render into it: the scene's depth (nearest, downsampled) first, for the ray caster's
  // termination and for the depth test, then the rays of every factor-th pixel. The
  // renderer's viewport is narrowed for the ray caster, which takes its ray set-up from it.
  {
    state->PushFramebufferBindings();
    in.SubsampleFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
    state->vtkglBlitFramebuffer(origin[0], origin[1], origin[0] + full[0], origin[1] + full[1], 0,
      0, size[0], size[1], GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    in.SubsampleFramebuffer->Bind(GL_FRAMEBUFFER);
    in.SubsampleFramebuffer->ActivateDrawBuffer(0);
    vtkOpenGLState::ScopedglViewport viewportSaver(state);
    vtkOpenGLState::ScopedglScissor scissorSaver(state);
    vtkOpenGLState::ScopedglClearColor clearSaver(state);
    state->vtkglViewport(0, 0, size[0], size[1]);
    state->vtkglScissor(0, 0, size[0], size[1]);
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    double viewport[4];
    ren->GetViewport(viewport);
    const int* windowSize = window->GetSize();
    ren->SetViewport(0.0, 0.0, static_cast<double>(size[0]) / windowSize[0],
      static_cast<double>(size[1]) / windowSize[1]);
    this->Superclass::GPURender(ren, vol);
    ren->SetViewport(viewport);
    state->PopFramebufferBindings();
  }

  // Draw it into the viewport. The reduced image's aspect ratio differs slightly from the
  // viewport's (sizes are rounded up), so the camera stretched it: map each pixel's ray back.
  vtkCamera* camera = ren->GetActiveCamera();
  const double aspect = static_cast<double>(full[0]) / full[1];
  const double reducedAspect = static_cast<double>(size[0]) / size[1];
  const double* centre = camera->GetWindowCenter();
  float scale[2] = { 1.0f, 1.0f };
  float offset[2] = { 0.0f, 0.0f };
  const int axis = camera->GetUseHorizontalViewAngle() ? 1 : 0;
  const double s = axis == 0 ? aspect / reducedAspect : reducedAspect / aspect;
  scale[axis] = static_cast<float>(s);
  offset[axis] = static_cast<float>(0.5 * (1.0 - s) * (1.0 + centre[axis]));
  const int target[4] = { origin[0], origin[1], full[0], full[1] };
  in.Compositor->UseTextures(in.SubsampleColor, in.SubsampleDepth);
  in.Compositor->Draw(window, target, scale, offset);
  return true;
}

void vtkFiberSurfaceVolumeMapper::RenderOnCPU(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  int size[2], origin[2];
  ren->GetTiledSizeAndOrigin(size, size + 1, origin, origin + 1);
  if (size[0] < 1 || size[1] < 1)
  {
    return;
  }
  const auto start = std::chrono::steady_clock::now();

  // The caster's inputs, each when it changed.
  fibersurfaces::FiberRayCaster& caster = in.Caster;
  caster.SetOwnedBox(in.OwnedLo, in.OwnedHi);
  caster.SetWholeBox(in.WholeLo, in.WholeHi);
  vtkFloatArray* packed = in.Pair->GetOutput();
  if (packed->GetPointer(0) != in.CasterPair || packed->GetMTime() != in.CasterPairTime ||
    !std::equal(in.Dims, in.Dims + 3, caster.GetMacrocellLayout().PointDims) ||
    in.CasterMacrocellVersion != in.MacrocellVersion)
  {
    caster.SetVolume(packed->GetPointer(0), in.Dims);
    caster.SetMacrocells(in.Layout, in.MacrocellRanges.data(), in.MacrocellSpeeds.data());
    in.CasterPair = packed->GetPointer(0);
    in.CasterPairTime = packed->GetMTime();
    in.CasterMacrocellVersion = in.MacrocellVersion;
  }
  if (in.CasterDistanceVersion != in.DistanceVersion ||
    in.CasterPolygonsTime != in.Polygons->GetMTime())
  {
    const auto edit = std::chrono::steady_clock::now();
    caster.SetPolygons(in.Drawn);
    std::vector<const float*> planes;
    for (int p = 0; p < in.Distance->GetNumberOfPlanes() && p < MaximumNumberOfPolygons; ++p)
    {
      planes.push_back(in.Distance->GetPlane(p));
    }
    caster.SetDistanceField(
      in.Distance->GetResolution(), planes, static_cast<float>(in.Distance->GetMaximumDistance()));
    caster.UpdateLiveCells();
    if (in.CasterDistanceVersion != in.DistanceVersion)
    {
      this->LastDistanceFieldMilliseconds += MillisecondsSince(edit); // an edit's whole cost
    }
    in.CasterDistanceVersion = in.DistanceVersion;
    in.CasterPolygonsTime = in.Polygons->GetMTime();
  }
  fibersurfaces::FiberRayCaster::ColorBy coloring;
  if (in.ColorByActive)
  {
    coloring.Values = in.ColorValues.data();
    coloring.Table = in.ColorTableRGBA;
    std::copy(in.ColorRange, in.ColorRange + 2, coloring.Range);
    coloring.Log = in.ColorLog;
    std::copy(in.ColorNan, in.ColorNan + 3, coloring.NanColor);
  }
  caster.SetColorBy(coloring);

  // The view: clip <- world (the camera) <- dataset (the volume's matrix) <- index (the
  // image's origin, spacing and direction, from its extent's first point).
  fibersurfaces::FiberRayCaster::View view;
  view.Width = size[0];
  view.Height = size[1];
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  double spacing[3];
  image->GetSpacing(spacing);
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  int extent[6];
  image->GetExtent(extent);
  double first[3];
  image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], first);
  vtkNew<vtkMatrix4x4> indexToClip;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double m = direction->GetElement(r, c) * spacing[c];
      indexToClip->SetElement(r, c, m);
      view.IndexToDataset[3 * r + c] = m;
    }
    indexToClip->SetElement(r, 3, first[r]);
  }
  vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), indexToClip, indexToClip);
  vtkMatrix4x4::Multiply4x4(ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
                              ren->GetTiledAspectRatio(), -1, 1),
    indexToClip, indexToClip);
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      view.IndexToClip[4 * r + c] = indexToClip->GetElement(r, c);
    }
  }
  // Rays stop at the opaque geometry already drawn: the depth of the viewport.
  in.OpaqueDepth.resize(static_cast<std::size_t>(size[0]) * size[1]);
  if (this->ReadViewportDepth(window, origin, size, in.OpaqueDepth.data()))
  {
    view.OpaqueDepth = in.OpaqueDepth.data();
  }

  fibersurfaces::FiberRayCaster::Settings settings;
  // ExactDistance applies per polygon too: FiberRayCaster::Polygon::Exact.
  static_cast<fibersurfaces::FiberRenderSettings&>(settings) = this->Settings;
  const int factor = this->SubsamplingFactorFor(ren, vol, false);
  settings.PixelStride = factor;
  settings.ReplicateStride = false; // the compositor scales the traced pixels up
  caster.Render(view, settings, CollectMaterial(ren, vol), in.Frame);
  this->LastCasterMilliseconds = in.Frame.Milliseconds;
  this->LastSubsamplingFactor = factor;
  this->LastSamples = in.Frame.Samples;
  this->LastRaysAlongBoundaries = in.Frame.RaysAlongBoundaries;
  const vtkMTimeType scene[2] = { in.Polygons ? in.Polygons->GetMTime() : 0, in.Pair->GetMTime() };
  if (in.Frame.RaysAlongBoundaries > 0 &&
    (scene[0] != in.WarnedAlongBoundaries[0] || scene[1] != in.WarnedAlongBoundaries[1]))
  {
    in.WarnedAlongBoundaries[0] = scene[0];
    in.WarnedAlongBoundaries[1] = scene[1];
    vtkWarningMacro(
      << "Guaranteed hits: " << in.Frame.RaysAlongBoundaries
      << " rays ran along a polygon boundary (the data lie on an edge or a polyline "
         "over a region); their steps grew to the segment size there, so that stretch "
         "is sampled as with GuaranteedHits off.");
  }

  // Only the rectangle with hits is drawn (none: nothing is); the upload stays whole. A
  // subsampled frame is uploaded as traced and scaled up with nearest filtering: the
  // viewport's pixel x reads texel floor((x + 0.5) / factor) = floor(x / factor), the pixel
  // traced for its block.
  const int* hits = in.Frame.HitRegion;
  if (hits[2] > 0 && hits[3] > 0)
  {
    in.Compositor->UploadFrame(
      window, in.Frame.Width, in.Frame.Height, in.Frame.Color.data(), in.Frame.Depth.data());
    const int target[4] = { origin[0], origin[1], size[0], size[1] };
    const int region[4] = { origin[0] + hits[0], origin[1] + hits[1], hits[2], hits[3] };
    const float scale[2] = { static_cast<float>(size[0]) / (in.Frame.Width * factor),
      static_cast<float>(size[1]) / (in.Frame.Height * factor) };
    const float offset[2] = { 0.0f, 0.0f };
    in.Compositor->Draw(window, target, scale, offset, region);
  }
  this->LastMapperMilliseconds = MillisecondsSince(start);
  if (factor <= MaximumAdaptiveSubsamplingFactor)
  {
    in.FrameSeconds[factor] = 1e-3 * this->LastMapperMilliseconds;
  }
}

bool vtkFiberSurfaceVolumeMapper::ReadViewportDepth(
  vtkOpenGLRenderWindow* window, const int origin[2], const int size[2], float* depth)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* state = window->GetState();
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);
  const int format = ReadFramebufferDepthFormat();
  if (format < 0)
  {
    return false;
  }
  state->PushReadFramebufferBinding();
  if (samples > 0)
  {
    // A multisampled depth buffer cannot be read directly: resolve it into a single-sample
    // one of the same format first.
    if (!in.ResolveFramebuffer || in.ResolveDepthFormat != format)
    {
      if (in.ResolveFramebuffer)
      {
        in.ResolveFramebuffer->ReleaseGraphicsResources(window);
      }
      in.ResolveDepth = NewDepthTexture(window, format, size[0], size[1]);
      in.ResolveFramebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      in.ResolveFramebuffer->SetContext(window);
      state->PushDrawFramebufferBinding();
      in.ResolveFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
      in.ResolveFramebuffer->AddDepthAttachment(in.ResolveDepth);
      state->PopDrawFramebufferBinding();
      in.ResolveDepthFormat = format;
    }
    int last[2];
    in.ResolveFramebuffer->GetLastSize(last);
    if (last[0] != size[0] || last[1] != size[1])
    {
      in.ResolveFramebuffer->Resize(size[0], size[1]);
    }
    state->PushDrawFramebufferBinding();
    in.ResolveFramebuffer->Bind(GL_DRAW_FRAMEBUFFER);
    state->vtkglBlitFramebuffer(origin[0], origin[1], origin[0] + size[0], origin[1] + size[1], 0,
      0, size[0], size[1], GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    state->PopDrawFramebufferBinding();
    in.ResolveFramebuffer->Bind(GL_READ_FRAMEBUFFER);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size[0], size[1], GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  }
  else
  {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(origin[0], origin[1], size[0], size[1], GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  }
  state->PopReadFramebufferBinding();
  return true;
}

void vtkFiberSurfaceVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Internals->ResolveFramebuffer)
  {
    this->Internals->ResolveFramebuffer->ReleaseGraphicsResources(window);
    this->Internals->ResolveFramebuffer = nullptr;
    this->Internals->ResolveDepth = nullptr;
  }
  this->Internals->Compositor->ReleaseGraphicsResources(window);
  for (auto* texture : { &this->Internals->SubsampleColor, &this->Internals->SubsampleDepth,
         &this->Internals->ColorFieldTexture, &this->Internals->ColorTableTexture })
  {
    if (*texture)
    {
      (*texture)->ReleaseGraphicsResources(window);
      *texture = nullptr;
    }
  }
  if (this->Internals->SubsampleFramebuffer)
  {
    this->Internals->SubsampleFramebuffer->ReleaseGraphicsResources(window);
    this->Internals->SubsampleFramebuffer = nullptr;
  }
  if (this->Internals->DistanceTexture)
  {
    this->Internals->DistanceTexture->ReleaseGraphicsResources(window);
    this->Internals->DistanceTexture = nullptr;
  }
  for (auto* texture : { &this->Internals->MacrocellTexture, &this->Internals->SpeedTexture })
  {
    if (*texture)
    {
      (*texture)->ReleaseGraphicsResources(window);
      *texture = nullptr;
    }
  }
  this->Internals->MacrocellUploadedVersion = 0;
  this->Internals->DistanceUploadedVersion = 0;
  this->Internals->ColorFieldUploaded = false;
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkFiberSurfaceVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FiberArray1: " << (this->FiberArray1 ? this->FiberArray1 : "(none)") << "\n";
  os << indent << "FiberArray2: " << (this->FiberArray2 ? this->FiberArray2 : "(none)") << "\n";
  os << indent << "NumberOfPolygons: " << this->Internals->Polygons->GetNumberOfPolygons() << "\n";
  this->Settings.Print(os, indent);
  os << indent << "LastBackend: "
     << fibersurfaces::FiberRenderSettings::Name(
          static_cast<fibersurfaces::FiberBackend>(this->LastBackend))
     << "\n";
  os << indent << "LastSubsamplingFactor: " << this->LastSubsamplingFactor << "\n";
  os << indent << "LastSamples: " << this->LastSamples << "\n";
  os << indent << "LastCasterMilliseconds: " << this->LastCasterMilliseconds << "\n";
  os << indent << "LastMapperMilliseconds: " << this->LastMapperMilliseconds << "\n";
  os << indent << "ColorArray: "
     << (this->Internals->ColorArray.empty() ? "(none)" : this->Internals->ColorArray)
     << (this->Internals->ColorByActive ? " (colouring)" : "") << "\n";
  os << indent << "DistanceFieldResolution: " << this->Internals->Distance->GetResolution() << "\n";
  os << indent << "LastDistanceFieldMilliseconds: " << this->LastDistanceFieldMilliseconds << "\n";
  os << indent << "LastMacrocellMilliseconds: " << this->LastMacrocellMilliseconds << "\n";
}
