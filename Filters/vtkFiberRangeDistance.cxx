// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberRangeDistance.h"

#include "FiberThreads.h"

#include "FiberFieldArrays.h"
#include "FiberRangeGeometry.h"
#include "vtkFiberPolygonSet.h"

#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkFiberRangeDistance);

namespace
{
/// The value of one polygon at normalised point u (see the class comment).
double RangeDistance(
  const std::vector<fibersurfaces::Point2>& vertices, bool closed, const fibersurfaces::Point2& u)
{
  if (closed)
  {
    return fibersurfaces::SignedDistance(vertices, true, u);
  }
  // Open: the nearest segment's distance, signed by its side where the nearest point is
  // inside it.
  double best = HUGE_VAL;
  double sign = 1.0;
  for (std::size_t s = 0; s + 1 < vertices.size(); ++s)
  {
    const fibersurfaces::Point2& a = vertices[s];
    const fibersurfaces::Point2& b = vertices[s + 1];
    const double d2 = fibersurfaces::SegmentDistanceSquared(u, a, b);
    if (d2 < best)
    {
      best = d2;
      const fibersurfaces::Point2 q = fibersurfaces::ClosestPointOnSegment(u, a, b);
      const bool atEnd = (q[0] == a[0] && q[1] == a[1]) || (q[0] == b[0] && q[1] == b[1]);
      sign = !atEnd && fibersurfaces::Orient(a, b, u) < 0.0 ? -1.0 : 1.0;
    }
  }
  return sign * std::sqrt(best);
}

vtkMultiProcessController* ParallelController()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}
}

vtkFiberRangeDistance::vtkFiberRangeDistance()
  : Polygons(vtkSmartPointer<vtkFiberPolygonSet>::New())
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
}

vtkFiberRangeDistance::~vtkFiberRangeDistance() = default;

void vtkFiberRangeDistance::SetPolygons(vtkFiberPolygonSet* polygons)
{
  if (polygons && polygons != this->Polygons)
  {
    this->Polygons = polygons;
    this->UsePropertyValues = false;
    this->Modified();
  }
}

vtkFiberPolygonSet* vtkFiberRangeDistance::GetPolygons()
{
  return this->Polygons;
}

void vtkFiberRangeDistance::ClearPolygonValues()
{
  this->Triplets.clear();
  this->UsePropertyValues = true;
  this->Modified();
}

void vtkFiberRangeDistance::AddPolygonValue(double value)
{
  this->Triplets.push_back(value);
  this->UsePropertyValues = true;
  this->Modified();
}

void vtkFiberRangeDistance::ClearPolygonClosed()
{
  this->Closed.clear();
  this->Modified();
}

void vtkFiberRangeDistance::AddPolygonClosed(int closed)
{
  this->Closed.push_back(closed);
  this->Modified();
}

std::string vtkFiberRangeDistance::ArrayName(int polygon)
{
  return "FiberDistance" + std::to_string(polygon);
}

int vtkFiberRangeDistance::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

int vtkFiberRangeDistance::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Threads for this pass without changing the process's vtkSMPTools backend.
  return fibersurfaces::OnPreferredSMPBackend(
    [&] { return this->RequestDataOnPreferredBackend(request, inputVector, outputVector); });
}

int vtkFiberRangeDistance::RequestDataOnPreferredBackend(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkDataObject* output = vtkDataObject::GetData(outputVector);
  if (!input || !output)
  {
    return 0;
  }
  output->ShallowCopy(input);
  if (this->UsePropertyValues)
  {
    std::string error;
    std::vector<std::string> warnings;
    if (!this->Polygons->SetFromProperties(this->Triplets, {}, this->Closed, &error, &warnings))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }

  // The arrays: named on the filter, or chosen by the representation's rule.
  const std::vector<fibersurfaces::FieldBlock> inputBlocks =
    fibersurfaces::CollectFieldBlocks(input);
  const std::vector<fibersurfaces::FieldBlock> outputBlocks =
    fibersurfaces::CollectFieldBlocks(output);
  std::string names[2];
  int associations[2];
  fibersurfaces::ResolveFiberArrays(this, inputBlocks, false, names, associations);
  const bool cells = associations[0] == vtkDataObject::FIELD_ASSOCIATION_CELLS;
  struct Block
  {
    vtkDataSet* Out;
    vtkDataArray* Fields[2];
  };
  std::vector<Block> usable;
  std::string firstProblem;
  std::vector<std::pair<std::string, std::string>> skipped;
  for (const fibersurfaces::FieldBlock& block : outputBlocks)
  {
    auto data = vtkDataSet::SafeDownCast(block.Data);
    if (!data)
    {
      skipped.emplace_back(block.Name, "not a dataset");
      continue;
    }
    Block entry = { data, { nullptr, nullptr } };
    std::string why;
    for (int c = 0; c < 2 && why.empty(); ++c)
    {
      if (cells)
      {
        // Cell arrays: the same checks on the cell data (one value per cell).
        vtkDataArray* array = data->GetCellData()->GetArray(names[c].c_str());
        if (!array || array->GetNumberOfComponents() != 1 ||
          array->GetNumberOfTuples() != data->GetNumberOfCells())
        {
          why = "no single-component cell array '" + names[c] + "' with one value per cell";
        }
        entry.Fields[c] = array;
      }
      else
      {
        entry.Fields[c] = fibersurfaces::FindFieldArray(data, names[c], associations[c], why);
      }
      if (!why.empty())
      {
        why = "Array " + std::to_string(c + 1) + ": " + why;
      }
    }
    if (!why.empty())
    {
      firstProblem = firstProblem.empty() ? why : firstProblem;
      skipped.emplace_back(block.Name, why);
      continue;
    }
    usable.push_back(entry);
  }
  const bool composite = vtkCompositeDataSet::SafeDownCast(input) != nullptr;
  vtkMultiProcessController* controller = this->ReduceOverRanks ? ParallelController() : nullptr;
  if (usable.empty() && !controller)
  {
    vtkErrorMacro(<< "Fiber Range Distance: "
                  << (composite ? "no block has both arrays: " +
                           fibersurfaces::DescribeSkippedBlocks(skipped, outputBlocks.size())
                                : firstProblem)
                  << ".");
    return 0;
  }
  if (!skipped.empty() && !usable.empty())
  {
    vtkWarningMacro(<< "Fiber Range Distance: "
                    << fibersurfaces::DescribeSkippedBlocks(skipped, outputBlocks.size()) << ".");
  }

  // The renderer's normalisation: finite ranges over every block and every rank (a collective
  // on every rank, data or not).
  fibersurfaces::FiberFieldRanges ranges;
  for (const Block& block : usable)
  {
    ranges.Include(block.Fields[0], block.Fields[1]);
  }
  if (controller)
  {
    double local[4], global[4];
    ranges.GetMaximumReducible(local);
    controller->AllReduce(local, global, 4, vtkCommunicator::MAX_OP);
    ranges.SetFromMaximumReducible(global);
  }
  if (!ranges.HasValues())
  {
    if (!usable.empty())
    {
      vtkWarningMacro(
        << "Fiber Range Distance: the fields have no finite value: every distance is NaN.");
    }
  }
  const auto map = fibersurfaces::FiberRangeMap::FromDataRange(ranges.Range[0], ranges.Range[1]);
  for (int c = 0; c < 2; ++c)
  {
    this->UsedRanges[c][0] = ranges.Range[c][0];
    this->UsedRanges[c][1] = ranges.Range[c][1];
    const char* name = usable.empty() ? nullptr : usable.front().Fields[c]->GetName();
    this->UsedArrayNames[c] = name ? name : "";
  }

  // The polygons, normalised; invalid ones give NaN.
  const int count = this->Polygons->GetNumberOfPolygons();
  std::vector<std::vector<fibersurfaces::Point2>> polygons(count);
  std::vector<bool> closed(count), valid(count);
  std::string invalid;
  for (int p = 0; p < count; ++p)
  {
    std::string why;
    valid[p] = this->Polygons->IsValid(p, &why);
    closed[p] = this->Polygons->GetClosed(p);
    if (!valid[p])
    {
      invalid +=
        (invalid.empty() ? "" : "; ") + std::string("polygon ") + std::to_string(p) + ": " + why;
      continue;
    }
    for (const fibersurfaces::Point2& v : this->Polygons->GetCleanVertices(p))
    {
      polygons[p].push_back(map.Normalise(v));
    }
  }
  if (!invalid.empty() && invalid != this->WarnedPolygons)
  {
    vtkWarningMacro(<< "Fiber Range Distance: " << invalid << " (its distance array is NaN).");
  }
  this->WarnedPolygons = invalid;
  if (count == 0)
  {
    vtkWarningMacro(<< "Fiber Range Distance: no polygons: no distance array is added.");
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Block& block : usable)
  {
    const vtkIdType n = block.Fields[0]->GetNumberOfTuples();
    for (int p = 0; p < count; ++p)
    {
      vtkNew<vtkDoubleArray> distance;
      distance->SetName(ArrayName(p).c_str());
      distance->SetNumberOfTuples(n);
      double* out = distance->GetPointer(0);
      vtkDataArray* f1 = block.Fields[0];
      vtkDataArray* f2 = block.Fields[1];
      const auto& vertices = polygons[p];
      const bool isClosed = closed[p];
      const bool isValid = valid[p];
      vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType i = begin; i < end; ++i)
        {
          const double v1 = f1->GetComponent(i, 0), v2 = f2->GetComponent(i, 0);
          out[i] = isValid && std::isfinite(v1) && std::isfinite(v2)
            ? RangeDistance(vertices, isClosed, map.Normalise({ v1, v2 }))
            : nan;
        }
      });
      if (cells)
      {
        block.Out->GetCellData()->AddArray(distance);
      }
      else
      {
        block.Out->GetPointData()->AddArray(distance);
      }
    }
    this->UpdateProgress(1.0);
  }
  return 1;
}

void vtkFiberRangeDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Polygons: " << this->Polygons->GetNumberOfPolygons() << "\n";
  os << indent << "ReduceOverRanks: " << this->ReduceOverRanks << "\n";
}
