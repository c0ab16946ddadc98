// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceVolumeMapper.h"

#include "FiberFieldArrays.h"
#include "FiberMacrocellGrid.h"
#include "FiberRangeGeometry.h"
#include "vtkFiberFieldPair.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSignedDistanceField.h"

#include "FiberSurfaceDeclarations.h"
#include "FiberSurfaceExit.h"
#include "FiberSurfaceFunctions.h"
#include "FiberSurfaceRayCast.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLActor.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkTextureObject.h"
#include "vtkUniforms.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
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

double MillisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
}

struct vtkFiberSurfaceVolumeMapper::vtkInternals
{
  vtkSmartPointer<vtkFiberPolygonSet> Polygons = vtkSmartPointer<vtkFiberPolygonSet>::New();
  vtkNew<vtkFiberFieldPair> Pair;
  vtkNew<vtkFiberSignedDistanceField> Distance;
  vtkSmartPointer<vtkTextureObject> DistanceTexture;
  vtkSmartPointer<vtkTextureObject> MacrocellTexture;
  vtkSmartPointer<vtkTextureObject> SpeedTexture;
  fibersurfaces::MacrocellLayout Layout;
  vtkMTimeType MacrocellPairTime = 0; // MTime of the packed array the macrocells came from
  int MacrocellSizeBuilt = 0;
  vtkMTimeType DistanceUploadTime = 0;
  vtkWeakPointer<vtkShaderProperty> InstalledOn;
  int InstalledFilter = -1;
  int Dims[3] = { 1, 1, 1 };
  int RefusedDims[3] = { 0, 0, 0 }; // input size last refused for the 3D texture limit
  std::string Renderer;                // GL_RENDERER, read once
  double LoopWarningSegment = 0.0;     // segment and size of the last loop-limit check
  int LoopWarningDims[3] = { 0, 0, 0 };
  vtkMTimeType WarnedPolygonsTime = 0;
  std::string LastInputError; // the input problem last reported (PrepareInput)

  // Uniform values prepared on the CPU.
  int PolygonCount = 0;
  float Closed[4] = { 1, 1, 1, 1 };
  float Colors[4][4] = {};
  std::vector<float> Vertices = std::vector<float>(2 * MaximumNumberOfExactVertices, 0.0f);
  int VertexStart[4] = { 0, 0, 0, 0 };
  int VertexCount[4] = { 0, 0, 0, 0 };
  bool Exact = true;
};

vtkStandardNewMacro(vtkFiberSurfaceVolumeMapper);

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

vtkFiberPolygonSet* vtkFiberSurfaceVolumeMapper::GetPolygons()
{
  return this->Internals->Polygons;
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
  this->SegmentSize = std::min(64.0, std::max(1e-3, voxels));
}

void vtkFiberSurfaceVolumeMapper::SetRefinementIterations(int iterations)
{
  this->RefinementIterations = std::min(32, std::max(0, iterations));
}

void vtkFiberSurfaceVolumeMapper::SetSkipEmptySpace(bool skip)
{
  this->SkipEmptySpace = skip;
}

void vtkFiberSurfaceVolumeMapper::SetGuaranteedHits(bool guaranteed)
{
  this->GuaranteedHits = guaranteed;
}

void vtkFiberSurfaceVolumeMapper::SetMinimumStep(double voxels)
{
  this->MinimumStep = std::min(1.0, std::max(1e-6, voxels));
}

void vtkFiberSurfaceVolumeMapper::SetInterpolation(int interpolation)
{
  this->Interpolation = interpolation == CUBIC_BSPLINE ? CUBIC_BSPLINE : LINEAR;
}

void vtkFiberSurfaceVolumeMapper::SetManualTrilinear(bool manual)
{
  this->ManualTrilinear = manual;
}

void vtkFiberSurfaceVolumeMapper::SetExactDistance(bool exact)
{
  this->ExactDistance = exact;
}

void vtkFiberSurfaceVolumeMapper::SetMacrocellSize(int voxels)
{
  this->MacrocellSize = std::min(64, std::max(1, voxels));
}

void vtkFiberSurfaceVolumeMapper::SetDistanceFieldResolution(int texels)
{
  this->Internals->Distance->SetResolution(texels);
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
    arrays[c] = fibersurfaces::FindFieldArray(
      image, names[c], vtkDataObject::FIELD_ASSOCIATION_POINTS, why);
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
      std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
      std::to_string(dims[2]) + ".");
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
  if (!this->PrepareInput())
  {
    return;
  }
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
  // The reconstruction filter is compiled in (see FiberSurfaceFunctions.glsl), so it is part
  // of what is installed; everything else is a uniform.
  const int filter = 2 * (this->Interpolation == CUBIC_BSPLINE ? 1 : 0) + (this->ManualTrilinear ? 1 : 0);
  if (this->Internals->InstalledOn == shaderProperty && this->Internals->InstalledFilter == filter)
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
    shaderProperty->AddFragmentShaderReplacement(
      "//VTK::Shading::Dec", true, FiberSurfaceFunctions, false);
    shaderProperty->AddFragmentShaderReplacement(
      "//VTK::Shading::Init", true, FiberSurfaceRayCast, false);
    shaderProperty->AddFragmentShaderReplacement("//VTK::Base::Exit", true, FiberSurfaceExit, false);
  }
  const std::string declarations = std::string("#define FIBER_BSPLINE ") +
    (this->Interpolation == CUBIC_BSPLINE ? "1" : "0") + "\n#define FIBER_MANUAL_TRILINEAR " +
    (this->ManualTrilinear ? "1" : "0") + "\n" + FiberSurfaceDeclarations;
  shaderProperty->AddFragmentShaderReplacement(
    "//VTK::CustomUniforms::Dec", true, declarations, false);
  this->Internals->InstalledOn = shaderProperty;
  this->Internals->InstalledFilter = filter;
}

void vtkFiberSurfaceVolumeMapper::UpdateTextures(vtkRenderer* ren)
{
  vtkInternals& in = *this->Internals;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());

  // Macrocells: from the packed pair, only when the data or the cell size changed.
  vtkFloatArray* packed = in.Pair->GetOutput();
  const int halo = this->Interpolation == CUBIC_BSPLINE ? 1 : 0;
  if (!in.MacrocellTexture || packed->GetMTime() != in.MacrocellPairTime ||
    in.MacrocellSizeBuilt != this->MacrocellSize || in.Layout.Halo != halo)
  {
    const auto start = std::chrono::steady_clock::now();
    in.Layout = fibersurfaces::MacrocellLayout::Make(in.Dims, this->MacrocellSize, halo);
    std::vector<float> ranges(4 * in.Layout.NumberOfMacrocells());
    fibersurfaces::ComputeMacrocellRanges(packed->GetPointer(0), in.Layout, ranges.data());
    std::vector<float> speeds(in.Layout.NumberOfMacrocells());
    fibersurfaces::ComputeMacrocellSpeedBounds(packed->GetPointer(0), in.Layout, speeds.data());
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
      texture->Create3DFromRaw(in.Layout.Cells[0], in.Layout.Cells[1], in.Layout.Cells[2],
        components, VTK_FLOAT, data);
    };
    upload(in.MacrocellTexture, 4, ranges.data());
    upload(in.SpeedTexture, 1, speeds.data());
    in.MacrocellPairTime = packed->GetMTime();
    in.MacrocellSizeBuilt = this->MacrocellSize;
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
  if (!in.DistanceTexture || sdfTime != in.DistanceUploadTime)
  {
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
    in.DistanceUploadTime = sdfTime;
    this->LastDistanceFieldMilliseconds = MillisecondsSince(start);
    ++this->DistanceFieldBuildCount;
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
  if (in.Renderer.empty())
  {
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    in.Renderer = renderer ? renderer : "unknown";
  }
  // Mesa's llvmpipe (software OpenGL) ends every shader loop once one counter, shared by all
  // loops of the shader, reaches 65535 iterations for a group of pixels; each fixed-step sample
  // costs several iterations (the march, the per-polygon and per-vertex loops). Measured on the
  // Prism test volume, rays lose surfaces beyond about 2000 samples, so say so rather than
  // silently drop them. GPUs have no such limit.
  if (this->GuaranteedHits || in.Renderer.find("llvmpipe") == std::string::npos)
  {
    return;
  }
  const double diagonal = std::sqrt(double(in.Dims[0] - 1) * (in.Dims[0] - 1) +
    double(in.Dims[1] - 1) * (in.Dims[1] - 1) + double(in.Dims[2] - 1) * (in.Dims[2] - 1));
  const double samples = diagonal / this->SegmentSize;
  const bool changed = this->SegmentSize != in.LoopWarningSegment ||
    !std::equal(in.Dims, in.Dims + 3, in.LoopWarningDims);
  if (samples > LlvmpipeSampleBudget && changed)
  {
    vtkWarningMacro(<< "SegmentSize " << this->SegmentSize << " voxels gives up to "
                    << static_cast<long long>(samples) << " samples along the "
                    << static_cast<long long>(diagonal)
                    << "-voxel diagonal; llvmpipe (software OpenGL) stops shader loops after "
                       "about "
                    << LlvmpipeSampleBudget
                    << " samples per ray, so surfaces far along a ray may be missed. Use a "
                       "segment of at least "
                    << diagonal / LlvmpipeSampleBudget << " voxels, or a GPU.");
  }
  if (changed)
  {
    in.LoopWarningSegment = this->SegmentSize;
    std::copy(in.Dims, in.Dims + 3, in.LoopWarningDims);
  }
}

void vtkFiberSurfaceVolumeMapper::UpdateUniforms(vtkRenderer* ren, vtkVolume* vol)
{
  vtkInternals& in = *this->Internals;
  vtkFiberPolygonSet* polygons = in.Polygons;
  const int total = polygons->GetNumberOfPolygons();
  const bool warn = polygons->GetMTime() != in.WarnedPolygonsTime;
  in.WarnedPolygonsTime = polygons->GetMTime();
  if (total > MaximumNumberOfPolygons && warn)
  {
    vtkWarningMacro(<< total << " control polygons given; this mapper draws at most "
                    << MaximumNumberOfPolygons << ", polygons " << MaximumNumberOfPolygons
                    << " to " << total - 1 << " are not drawn.");
  }
  in.PolygonCount = std::min(total, MaximumNumberOfPolygons);
  const auto map = fibersurfaces::FiberRangeMap::FromDataRange(
    in.Pair->GetUsedRange1(), in.Pair->GetUsedRange2());
  // Vertices of every drawn polygon, normalised: open polylines need them for the chord
  // test, closed polygons for exact distances. Invalid polygons get none (never hit).
  int totalVertices = 0;
  for (int p = 0; p < in.PolygonCount; ++p)
  {
    if (in.Distance->GetPolygonValid(p))
    {
      totalVertices += static_cast<int>(polygons->GetCleanVertices(p).size());
    }
  }
  const bool fits = totalVertices <= MaximumNumberOfExactVertices;
  in.Exact = this->ExactDistance && fits;
  if (!fits && warn)
  {
    vtkWarningMacro(<< "The polygons have " << totalVertices << " vertices, more than the "
                    << MaximumNumberOfExactVertices
                    << " the shader holds: distances come from the SDF texture, and open "
                       "polylines that do not fit are not drawn.");
  }
  int used = 0;
  for (int p = 0; p < MaximumNumberOfPolygons; ++p)
  {
    in.VertexStart[p] = used;
    in.VertexCount[p] = 0;
    in.Closed[p] = 1.0f;
    std::fill(in.Colors[p], in.Colors[p] + 4, 0.0f);
    if (p >= in.PolygonCount)
    {
      continue;
    }
    double rgba[4];
    polygons->GetColor(p, rgba);
    for (int c = 0; c < 4; ++c)
    {
      in.Colors[p][c] = static_cast<float>(std::min(1.0, std::max(0.0, rgba[c])));
    }
    in.Closed[p] = polygons->GetClosed(p) ? 1.0f : 0.0f;
    if (!in.Distance->GetPolygonValid(p))
    {
      continue; // reported by the SDF builder
    }
    const auto vertices = polygons->GetCleanVertices(p);
    if (used + static_cast<int>(vertices.size()) > MaximumNumberOfExactVertices)
    {
      if (!polygons->GetClosed(p) && warn)
      {
        vtkWarningMacro(<< "Open polyline " << p << " is not drawn: the shader holds "
                        << MaximumNumberOfExactVertices << " vertices in all.");
      }
      continue;
    }
    for (const auto& v : vertices)
    {
      const auto u = map.Normalise(v);
      in.Vertices[2 * used] = static_cast<float>(u[0]);
      in.Vertices[2 * used + 1] = static_cast<float>(u[1]);
      ++used;
    }
    in.VertexCount[p] = static_cast<int>(vertices.size());
  }

  vtkUniforms* uniforms = vol->GetShaderProperty()->GetFragmentCustomUniforms();
  const float dims[3] = { static_cast<float>(in.Dims[0]), static_cast<float>(in.Dims[1]),
    static_cast<float>(in.Dims[2]) };
  const float cells[3] = { static_cast<float>(in.Layout.Cells[0]),
    static_cast<float>(in.Layout.Cells[1]), static_cast<float>(in.Layout.Cells[2]) };
  uniforms->SetUniform3f("fiber_dims", dims);
  uniforms->SetUniform3f("fiber_macrocellCount", cells);
  uniforms->SetUniformf("fiber_macrocellSize", static_cast<float>(in.Layout.CellSize));
  uniforms->SetUniformf("fiber_segment", static_cast<float>(this->SegmentSize));
  uniforms->SetUniformi("fiber_refineSteps", this->RefinementIterations);
  uniforms->SetUniformi("fiber_skipEmpty", this->SkipEmptySpace ? 1 : 0);
  uniforms->SetUniformi("fiber_guaranteed", this->GuaranteedHits ? 1 : 0);
  uniforms->SetUniformi("fiber_exact", in.Exact ? 1 : 0);
  uniforms->SetUniformf("fiber_minimumStep", static_cast<float>(this->MinimumStep));
  uniforms->SetUniformi("fiber_polygonCount", in.PolygonCount);
  uniforms->SetUniform4f("fiber_closed", in.Closed);
  uniforms->SetUniform4fv("fiber_colors", 4, in.Colors);
  uniforms->SetUniform2fv("fiber_vertices", MaximumNumberOfExactVertices,
    reinterpret_cast<const float(*)[2]>(in.Vertices.data()));
  uniforms->SetUniform1iv("fiber_vertexStart", 4, in.VertexStart);
  uniforms->SetUniform1iv("fiber_vertexCount", 4, in.VertexCount);
  uniforms->SetUniformf("fiber_sdfResolution", static_cast<float>(in.Distance->GetResolution()));
  vtkVolumeProperty* property = vol->GetProperty();
  const float material[4] = { static_cast<float>(property->GetAmbient()),
    static_cast<float>(property->GetDiffuse()), static_cast<float>(property->GetSpecular()),
    static_cast<float>(std::max(1.0, property->GetSpecularPower())) };
  uniforms->SetUniform4f("fiber_material", material);

  // The renderer's lights, as directions towards the light in dataset space (positional
  // lights are taken as directional, from their focal point).
  float lightDirection[4][3] = {};
  float lightColor[4][3] = {};
  int lightCount = 0;
  vtkNew<vtkMatrix4x4> worldToDataset;
  vtkMatrix4x4::Invert(vol->GetMatrix(), worldToDataset);
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || lightCount >= 4)
    {
      continue;
    }
    double position[3], focal[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    const double world[4] = { position[0] - focal[0], position[1] - focal[1], position[2] - focal[2], 0.0 };
    double dataset[4];
    worldToDataset->MultiplyPoint(world, dataset);
    const double length = std::sqrt(dataset[0] * dataset[0] + dataset[1] * dataset[1] + dataset[2] * dataset[2]);
    if (!(length > 0.0))
    {
      continue;
    }
    const double* diffuse = light->GetDiffuseColor();
    for (int c = 0; c < 3; ++c)
    {
      lightDirection[lightCount][c] = static_cast<float>(dataset[c] / length);
      lightColor[lightCount][c] = static_cast<float>(diffuse[c] * light->GetIntensity());
    }
    ++lightCount;
  }
  uniforms->SetUniformi("fiber_lightCount", lightCount);
  uniforms->SetUniform3fv("fiber_lightDirection", 4, lightDirection);
  uniforms->SetUniform3fv("fiber_lightColor", 4, lightColor);
  uniforms->SetUniformi("fiber_sdf", in.DistanceTexture->GetTextureUnit());
  uniforms->SetUniformi("fiber_macrocells", in.MacrocellTexture->GetTextureUnit());
  uniforms->SetUniformi("fiber_macrocellSpeed", in.SpeedTexture->GetTextureUnit());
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
  this->UpdateTextures(ren);
  this->Internals->DistanceTexture->Activate();
  this->Internals->MacrocellTexture->Activate();
  this->Internals->SpeedTexture->Activate();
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
    this->Superclass::GPURender(ren, vol);
  }
  if (hadOverride)
  {
    keys->Set(vtkOpenGLActor::GLDepthMaskOverride(), previousOverride);
  }
  else
  {
    keys->Remove(vtkOpenGLActor::GLDepthMaskOverride());
  }
  this->Internals->SpeedTexture->Deactivate();
  this->Internals->MacrocellTexture->Deactivate();
  this->Internals->DistanceTexture->Deactivate();
}

void vtkFiberSurfaceVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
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
  this->Internals->MacrocellPairTime = 0;
  this->Internals->DistanceUploadTime = 0;
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkFiberSurfaceVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FiberArray1: " << (this->FiberArray1 ? this->FiberArray1 : "(none)") << "\n";
  os << indent << "FiberArray2: " << (this->FiberArray2 ? this->FiberArray2 : "(none)") << "\n";
  os << indent << "NumberOfPolygons: " << this->Internals->Polygons->GetNumberOfPolygons() << "\n";
  os << indent << "SegmentSize: " << this->SegmentSize << "\n";
  os << indent << "RefinementIterations: " << this->RefinementIterations << "\n";
  os << indent << "SkipEmptySpace: " << this->SkipEmptySpace << "\n";
  os << indent << "GuaranteedHits: " << this->GuaranteedHits << "\n";
  os << indent << "ExactDistance: " << this->ExactDistance << "\n";
  os << indent << "ManualTrilinear: " << this->ManualTrilinear << "\n";
  os << indent << "Interpolation: " << (this->Interpolation == CUBIC_BSPLINE ? "Cubic B-Spline" : "Linear") << "\n";
  os << indent << "MinimumStep: " << this->MinimumStep << "\n";
  os << indent << "MacrocellSize: " << this->MacrocellSize << "\n";
  os << indent << "DistanceFieldResolution: " << this->Internals->Distance->GetResolution() << "\n";
  os << indent << "LastDistanceFieldMilliseconds: " << this->LastDistanceFieldMilliseconds << "\n";
  os << indent << "LastMacrocellMilliseconds: " << this->LastMacrocellMilliseconds << "\n";
}
