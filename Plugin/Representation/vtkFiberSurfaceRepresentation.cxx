// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSurfaceRepresentation.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "FiberArrayChoice.h"
#include "FiberDefaultPolygon.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkCommunicator.h"
#include "vtkRenderer.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkPolyDataMapper.h"
#include "vtkPointData.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
/// Bins per axis of the histogram the default polygon is placed on.
constexpr int DefaultPolygonBins = 32;

/// Single-component point array `name` of `image`, or null with `why` set.
vtkDataArray* FindFieldArray(vtkImageData* image, const std::string& name, std::string& why)
{
  vtkAbstractArray* abstract = image->GetPointData()->GetAbstractArray(name.c_str());
  if (!abstract)
  {
    vtkPointData* pd = image->GetPointData();
    if (pd->GetNumberOfArrays() == 0)
    {
      why = "the input has no point arrays at all; fiber surfaces need two single-component "
            "point arrays";
      return nullptr;
    }
    why = "the input has no point array named '" + name + "' (it has";
    for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
    {
      const char* other = pd->GetArrayName(i);
      why += std::string(i ? ", '" : " '") + (other ? other : "") + "'";
    }
    why += ")";
    return nullptr;
  }
  vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
  if (!array)
  {
    why = "point array '" + name + "' is not numeric";
    return nullptr;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    why = "point array '" + name + "' has " + std::to_string(array->GetNumberOfComponents()) +
      " components; fiber surfaces need single-component fields";
    return nullptr;
  }
  return array;
}

/// The single-component numeric point arrays of `image`, in order.
std::vector<std::string> FieldArrays(vtkImageData* image)
{
  std::vector<std::string> names;
  vtkPointData* pd = image->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = pd->GetArray(i);
    if (array && array->GetName() && array->GetNumberOfComponents() == 1)
    {
      names.emplace_back(array->GetName());
    }
  }
  return names;
}
}

vtkStandardNewMacro(vtkFiberSurfaceRepresentation);

vtkFiberSurfaceRepresentation::vtkFiberSurfaceRepresentation()
{
  vtkNew<vtkFiberSurfaceVolumeMapper> mapper;
  mapper->SetPolygons(this->Polygons);
  this->VolumeMapper = mapper;
  // The fiber mapper shades with the volume property's ambient/diffuse/specular and ignores
  // the transfer functions; keep the property in a fixed, simple mode so that nothing flips it
  // (each flip would rebuild the shader). UseTransfer2D stays off: the base class's 2D branch
  // is never run, since UpdateMapperParameters is replaced.
  this->Property->SetIndependentComponents(true);
  this->Property->SetTransferFunctionMode(vtkVolumeProperty::TF_1D);
  this->Property->SetInterpolationTypeToLinear();
  // The base class's vtkPVLODVolume draws the fiber mapper (its LOD, the outline, shows
  // during interaction when ParaView asks for LODs), so picking and selection work as usual.
  this->Actor->SetMapper(mapper);
}

void vtkFiberSurfaceRepresentation::SetVisibility(bool visible)
{
  this->Superclass::SetVisibility(visible);
  this->Actor->SetVisibility(visible && this->InputValid);
}

vtkFiberSurfaceRepresentation::~vtkFiberSurfaceRepresentation() = default;

vtkFiberSurfaceVolumeMapper* vtkFiberSurfaceRepresentation::GetFiberMapper()
{
  return vtkFiberSurfaceVolumeMapper::SafeDownCast(this->VolumeMapper);
}

vtkFiberPolygonSet* vtkFiberSurfaceRepresentation::GetFiberPolygonSet()
{
  return this->Polygons;
}

void vtkFiberSurfaceRepresentation::SetFiberArray1(
  int, int, int, int fieldAssociation, const char* name)
{
  this->SetFiberArray(0, fieldAssociation, name);
}

void vtkFiberSurfaceRepresentation::SetFiberArray2(
  int, int, int, int fieldAssociation, const char* name)
{
  this->SetFiberArray(1, fieldAssociation, name);
}

void vtkFiberSurfaceRepresentation::SetFiberArray(int which, int fieldAssociation, const char* name)
{
  const std::string text = name ? name : "";
  this->ArrayNames[which] = text;
  this->ArrayAssociations[which] = fieldAssociation;
  const std::string error = this->AssociationError(which);
  if (!error.empty())
  {
    this->ReportError(error); // now, and not again at the next render
  }
  // Not Modified(): re-executing the representation would re-connect the mapper's input.
  // The new name is picked up at the next render.
}

std::string vtkFiberSurfaceRepresentation::AssociationError(int which) const
{
  if (this->ArrayNames[which].empty() ||
    this->ArrayAssociations[which] == vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return std::string();
  }
  return "FiberArray" + std::to_string(which + 1) + ": '" + this->ArrayNames[which] +
    "' is not a point array (field association " + std::to_string(this->ArrayAssociations[which]) +
    "); fiber surfaces need point data (apply Cell Data to Point Data first).";
}

void vtkFiberSurfaceRepresentation::ClearFiberPolygons()
{
  this->Triplets.clear();
}

void vtkFiberSurfaceRepresentation::AddFiberPolygonVertex(double index, double value1, double value2)
{
  this->Triplets.insert(this->Triplets.end(), { index, value1, value2 });
}

void vtkFiberSurfaceRepresentation::ClearFiberPolygonColors()
{
  this->Colors.clear();
}

void vtkFiberSurfaceRepresentation::AddFiberPolygonColor(double r, double g, double b, double a)
{
  this->Colors.insert(this->Colors.end(), { r, g, b, a });
}

void vtkFiberSurfaceRepresentation::ClearFiberPolygonClosed()
{
  this->Closed.clear();
}

void vtkFiberSurfaceRepresentation::AddFiberPolygonClosed(int closed)
{
  this->Closed.push_back(closed != 0 ? 1 : 0);
}

void vtkFiberSurfaceRepresentation::SetFiberSegmentSize(double voxels)
{
  this->GetFiberMapper()->SetSegmentSize(voxels); // a uniform: no Modified
}

void vtkFiberSurfaceRepresentation::SetFiberMacrocellSize(int voxels)
{
  this->GetFiberMapper()->SetMacrocellSize(voxels);
}

void vtkFiberSurfaceRepresentation::SetFiberInterpolation(int interpolation)
{
  if (interpolation != vtkFiberSurfaceVolumeMapper::LINEAR &&
    interpolation != vtkFiberSurfaceVolumeMapper::CUBIC_BSPLINE)
  {
    vtkErrorMacro(<< "FiberInterpolation must be 0 (Linear) or 1 (Cubic B-Spline), not "
                  << interpolation << ".");
    return;
  }
  this->GetFiberMapper()->SetInterpolation(interpolation);
}

void vtkFiberSurfaceRepresentation::SetFiberGuaranteedHits(int guaranteed)
{
  this->GetFiberMapper()->SetGuaranteedHits(guaranteed != 0);
}

int vtkFiberSurfaceRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request_type != vtkPVView::REQUEST_RENDER())
  {
    return this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo);
  }
  // The render pass of vtkImageVolumeRepresentation, without its unconditional reconnection.
  if (!this->vtkVolumeRepresentation::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  vtkAlgorithmOutput* volumeProducer = vtkPVRenderView::GetPieceProducer(inInfo, this, 0);
  if (this->VolumeMapper->GetNumberOfInputConnections(0) != 1 ||
    this->VolumeMapper->GetInputConnection(0, 0) != volumeProducer)
  {
    this->VolumeMapper->SetInputConnection(volumeProducer);
  }
  this->UpdateMapperParameters();
  this->OutlineMapper->SetInputConnection(vtkPVRenderView::GetPieceProducer(inInfo, this, 1));
  return 1;
}

bool vtkFiberSurfaceRepresentation::ResolveArrays(vtkImageData* image, std::string& error)
{
  std::string names[2] = { this->ArrayNames[0], this->ArrayNames[1] };
  for (int c = 0; c < 2; ++c)
  {
    error = this->AssociationError(c);
    if (!error.empty())
    {
      return false;
    }
  }
  fibersurfaces::ChooseFiberArrays(FieldArrays(image), names);
  for (int c = 0; c < 2; ++c)
  {
    if (names[c].empty())
    {
      error = "FiberArray" + std::to_string(c + 1) +
        ": the input has no (further) single-component point array to use.";
      return false;
    }
    std::string why;
    if (!FindFieldArray(image, names[c], why))
    {
      error = "FiberArray" + std::to_string(c + 1) + ": " + why + ".";
      return false;
    }
  }
  if (names[0] == names[1])
  {
    // Allowed (the range is the diagonal, so the surfaces are isosurfaces where a polygon
    // crosses it) but rarely meant: usually the data has only one field.
    if (this->SameArrayWarned != names[0])
    {
      vtkWarningMacro(<< "FiberArray1 and FiberArray2 both use '" << names[0]
                      << "' (the input has no other single-component point array): fiber "
                         "surfaces of one field against itself are only its isosurfaces. "
                         "Add a second field, e.g. with the Calculator or Gradient filter.");
    }
    this->SameArrayWarned = names[0];
  }
  else
  {
    this->SameArrayWarned.clear();
  }
  this->ResolvedArrays[0] = names[0];
  this->ResolvedArrays[1] = names[1];
  return true;
}

bool vtkFiberSurfaceRepresentation::UpdatePolygons(vtkImageData* image, const double range1[2],
  const double range2[2], const int wholeMaximum[3], bool dataChanged, std::string& error)
{
  // Every input to this decision is the same on all ranks (the ranges and the data-changed
  // flag are reduced over the controller, the properties are set everywhere), so the
  // histogram reduction below is reached by every rank or by none.
  const bool useDefault = this->Triplets.empty();
  const bool rangesChanged = dataChanged || range1[0] != this->BuiltRanges[0] ||
    range1[1] != this->BuiltRanges[1] || range2[0] != this->BuiltRanges[2] ||
    range2[1] != this->BuiltRanges[3];
  if (this->Built && this->Triplets == this->BuiltTriplets && this->Colors == this->BuiltColors &&
    this->Closed == this->BuiltClosed && !(useDefault && rangesChanged))
  {
    error = this->BuiltError;
    return error.empty();
  }

  std::vector<double> triplets = this->Triplets;
  if (useDefault)
  {
    // A box around the densest region of a coarse joint histogram of the whole dataset (all
    // ranks), so that a surface shows at once.
    // Each rank bins only the points it owns: pieces share their border planes, and a
    // plane counted twice can tip the densest bin of a nearly flat histogram.
    std::vector<double> counts(DefaultPolygonBins * DefaultPolygonBins, 0.0);
    if (image)
    {
      vtkDataArray* a1 = image->GetPointData()->GetArray(this->ResolvedArrays[0].c_str());
      vtkDataArray* a2 = image->GetPointData()->GetArray(this->ResolvedArrays[1].c_str());
      int extent[6];
      image->GetExtent(extent);
      int owned[6];
      for (int a = 0; a < 3; ++a)
      {
        owned[2 * a] = extent[2 * a];
        owned[2 * a + 1] = extent[2 * a + 1] < wholeMaximum[a] ? extent[2 * a + 1] - 1 : extent[2 * a + 1];
      }
      const double w1 = range1[1] - range1[0], w2 = range2[1] - range2[0];
      for (int k = owned[4]; k <= owned[5]; ++k)
      {
        for (int j = owned[2]; j <= owned[3]; ++j)
        {
          for (int i = owned[0]; i <= owned[1]; ++i)
          {
            int ijk[3] = { i, j, k };
            const vtkIdType id = image->ComputePointId(ijk);
            const double v1 = a1->GetTuple1(id), v2 = a2->GetTuple1(id);
            if (!std::isfinite(v1) || !std::isfinite(v2))
            {
              continue;
            }
            const int b1 = w1 > 0 ? static_cast<int>((v1 - range1[0]) / w1 * DefaultPolygonBins) : 0;
            const int b2 = w2 > 0 ? static_cast<int>((v2 - range2[0]) / w2 * DefaultPolygonBins) : 0;
            counts[std::min(std::max(b1, 0), DefaultPolygonBins - 1) +
              DefaultPolygonBins * std::min(std::max(b2, 0), DefaultPolygonBins - 1)] += 1.0;
          }
        }
      }
    }
    vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
    if (controller && controller->GetNumberOfProcesses() > 1)
    {
      std::vector<double> total(counts.size(), 0.0);
      controller->AllReduce(counts.data(), total.data(), static_cast<vtkIdType>(counts.size()),
        vtkCommunicator::SUM_OP);
      counts.swap(total);
    }
    const auto box = fibersurfaces::DensestRegionBox(
      counts.data(), DefaultPolygonBins, DefaultPolygonBins, range1, range2, 3);
    triplets.clear();
    for (const auto& v : box)
    {
      triplets.insert(triplets.end(), { 0.0, v[0], v[1] });
    }
  }

  this->Built = true;
  this->BuiltTriplets = this->Triplets;
  this->BuiltColors = this->Colors;
  this->BuiltClosed = this->Closed;
  std::copy(range1, range1 + 2, this->BuiltRanges);
  std::copy(range2, range2 + 2, this->BuiltRanges + 2);

  this->Polygons->RemoveAllPolygons();
  this->BuiltError = this->BuildPolygons(triplets);
  error = this->BuiltError;
  return error.empty();
}

std::string vtkFiberSurfaceRepresentation::BuildPolygons(const std::vector<double>& triplets)
{
  // The one codec of the three properties, shared with the editor and the panel.
  std::string error;
  std::vector<std::string> notes;
  if (!this->Polygons->SetFromProperties(triplets, this->Colors, this->Closed, &error, &notes))
  {
    return error;
  }
  for (const std::string& note : notes)
  {
    vtkWarningMacro(<< note);
  }
  return std::string();
}

const char* vtkFiberSurfaceRepresentation::GetFiberPolygonsProblems()
{
  vtkNew<vtkFiberPolygonSet> polygons;
  std::string error;
  std::vector<std::string> notes;
  this->PolygonsProblems.clear();
  if (!polygons->SetFromProperties(this->Triplets, this->Colors, this->Closed, &error, &notes))
  {
    this->PolygonsProblems = error;
    return this->PolygonsProblems.c_str();
  }
  for (int p = 0; p < polygons->GetNumberOfPolygons(); ++p)
  {
    std::string reason;
    if (!polygons->IsValid(p, &reason))
    {
      notes.push_back("polygon " + std::to_string(p) + ": " + reason + ".");
    }
  }
  for (const std::string& note : notes)
  {
    this->PolygonsProblems += (this->PolygonsProblems.empty() ? "" : "\n") + note;
  }
  return this->PolygonsProblems.c_str();
}

void vtkFiberSurfaceRepresentation::ReportError(const std::string& error)
{
  if (error != this->LastError)
  {
    this->LastError = error;
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
    }
  }
}

void vtkFiberSurfaceRepresentation::UpdateMapperParameters()
{
  vtkFiberSurfaceVolumeMapper* mapper = this->GetFiberMapper();

  // Deliberately no SelectScalarArray/SetScalarMode (the mapper selects its packed
  // "FiberFieldPair" itself) and no transfer-function changes on the property.
  bool visible = false;
  std::string error;
  vtkAlgorithm* producer = mapper->GetInputAlgorithm();
  if (producer)
  {
    producer->Update();
  }
  vtkImageData* image = vtkImageData::SafeDownCast(mapper->GetInputDataObject(0, 0));
  if (image && image->GetNumberOfPoints() == 0)
  {
    image = nullptr; // an empty piece (a rank without data, or the client)
  }
  if (!image)
  {
    // No data on this process (or not image data): nothing to draw, nothing to report here.
    this->ResolvedArrays[0].clear();
    this->ResolvedArrays[1].clear();
  }
  const bool resolved = image && this->ResolveArrays(image, error);
  // This rank's finite ranges (empty without data), then the whole dataset's over all ranks:
  // every rank must normalise alike and place the same default polygon, or pieces would
  // disagree at their borders. Collective: every rank gets here at each render, data or not.
  // [-min1, max1, -min2, max2, data changed, largest point index along x, y, z]
  double ranges[8] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, 0.0,
    -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  if (resolved)
  {
    for (int c = 0; c < 2; ++c)
    {
      double range[2];
      image->GetPointData()->GetArray(this->ResolvedArrays[c].c_str())->GetFiniteRange(range, 0);
      if (range[0] <= range[1])
      {
        ranges[2 * c] = -range[0]; // minima as negated maxima: one MAX reduction for all
        ranges[2 * c + 1] = range[1];
      }
    }
    ranges[4] = image->GetMTime() != this->BuiltImageTime ? 1.0 : 0.0;
    int extent[6];
    image->GetExtent(extent);
    for (int a = 0; a < 3; ++a)
    {
      ranges[5 + a] = extent[2 * a + 1];
    }
    this->BuiltImageTime = image->GetMTime();
  }
  for (int c = 0; c < 2; ++c)
  {
    if (ranges[2 * c] == VTK_DOUBLE_MAX)
    {
      ranges[2 * c] = -VTK_DOUBLE_MAX; // nothing here: neutral for MAX
      ranges[2 * c + 1] = -VTK_DOUBLE_MAX;
    }
  }
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool parallel = controller && controller->GetNumberOfProcesses() > 1;
  if (parallel)
  {
    double global[8];
    controller->AllReduce(ranges, global, 8, vtkCommunicator::MAX_OP);
    std::copy(global, global + 8, ranges);
  }
  const double range1[2] = { -ranges[0], ranges[1] };
  const double range2[2] = { -ranges[2], ranges[3] };
  const bool anyData = range1[0] <= range1[1] && range2[0] <= range2[1];
  const int wholeMaximum[3] = { static_cast<int>(ranges[5]), static_cast<int>(ranges[6]),
    static_cast<int>(ranges[7]) };
  if (resolved)
  {
    mapper->SetFiberArray1(this->ResolvedArrays[0].c_str()); // no Modified when unchanged
    mapper->SetFiberArray2(this->ResolvedArrays[1].c_str());
    if (parallel && anyData)
    {
      mapper->SetUseCustomRanges(true);
      mapper->SetRange1(range1[0], range1[1]);
      mapper->SetRange2(range2[0], range2[1]);
    }
  }
  if (anyData)
  {
    std::string polygonError;
    const bool polygonsValid =
      this->UpdatePolygons(resolved ? image : nullptr, range1, range2, wholeMaximum, ranges[4] > 0.0, polygonError);
    visible = resolved && polygonsValid;
    if (resolved && !polygonsValid)
    {
      error = polygonError;
    }
  }
  this->ReportError(error);
  this->InputValid = visible;
  this->Actor->SetVisibility(visible && this->GetVisibility());

  if (mapper->GetCropping())
  {
    double planes[6];
    for (int i = 0; i < 6; ++i)
    {
      planes[i] = this->CroppingOrigin[i / 2] + this->DataBounds[i] * this->CroppingScale[i / 2];
    }
    mapper->SetCroppingRegionPlanes(planes);
  }
}

void vtkFiberSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FiberArray1: " << this->ArrayNames[0] << " (using "
     << this->ResolvedArrays[0] << ")\n";
  os << indent << "FiberArray2: " << this->ArrayNames[1] << " (using "
     << this->ResolvedArrays[1] << ")\n";
  os << indent << "Staged vertices: " << this->Triplets.size() / 3
     << ", colours: " << this->Colors.size() / 4 << ", closed flags: " << this->Closed.size()
     << "\n";
  os << indent << "Polygons:\n";
  this->Polygons->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Mapper:\n";
  this->VolumeMapper->PrintSelf(os, indent.GetNextIndent());
}
