// SPDX-License-Identifier: BSD-3-Clause
#include "FiberFieldArrays.h"

#include "FiberDefaultPolygon.h" // RangeCornerCounts

#include "vtkArrayDispatch.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayMeta.h"
#include "vtkDataArrayRange.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkInformation.h"
#include "vtkSmartPointer.h"
#include "vtkAlgorithm.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace fibersurfaces
{
namespace
{
struct FiniteRangeWorker
{
  double Range[2] = { HUGE_VAL, -HUGE_VAL };
  vtkIdType NonFinite = 0;

  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    using T = vtk::GetAPIType<ArrayT>;
    const auto values = vtk::DataArrayValueRange<1>(array);
    struct Partial
    {
      double Lo = HUGE_VAL, Hi = -HUGE_VAL;
      vtkIdType Bad = 0;
    };
    vtkSMPThreadLocal<Partial> partials;
    vtkSMPTools::For(0, values.size(), [&](vtkIdType begin, vtkIdType end) {
      Partial& p = partials.Local();
      // Branch-free in the array's own type, so that the compiler vectorises it: this is a
      // pass over each field at every data change (0.6 s of a 512^3 first frame with a
      // branch per value and the values converted to double).
      T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
      vtkIdType bad = 0;
      for (vtkIdType i = begin; i < end; ++i)
      {
        const T v = values[i];
        const bool finite = std::isfinite(static_cast<double>(v));
        bad += !finite;
        lo = finite && v < lo ? v : lo;
        hi = finite && v > hi ? v : hi;
      }
      p.Bad += bad;
      if (bad < end - begin)
      {
        p.Lo = std::min(p.Lo, static_cast<double>(lo));
        p.Hi = std::max(p.Hi, static_cast<double>(hi));
      }
    });
    for (const Partial& p : partials)
    {
      this->Range[0] = std::min(this->Range[0], p.Lo);
      this->Range[1] = std::max(this->Range[1], p.Hi);
      this->NonFinite += p.Bad;
    }
  }
};

const FieldArrayInfo* FindPointArray(const FieldArraysInfo& info, const std::string& name)
{
  for (const FieldArrayInfo& array : info.PointArrays)
  {
    if (array.Name == name)
    {
      return &array;
    }
  }
  return nullptr;
}

bool Contains(const std::vector<std::string>& names, const std::string& name)
{
  return std::find(names.begin(), names.end(), name) != names.end();
}
}

std::vector<std::string> FieldCandidates(const FieldArraysInfo& info)
{
  std::vector<std::string> names;
  for (const FieldArrayInfo& array : info.PointArrays)
  {
    if (!array.Name.empty() && array.Numeric && array.Components == 1)
    {
      names.push_back(array.Name);
    }
  }
  return names;
}

void ChooseFiberArrays(const std::vector<std::string>& candidates, std::string names[2])
{
  auto pick = [&](const char* preferred, const std::string& exclude) {
    if (Contains(candidates, preferred) && exclude != preferred)
    {
      return std::string(preferred);
    }
    for (const std::string& name : candidates)
    {
      if (name != exclude)
      {
        return name;
      }
    }
    return std::string();
  };
  if (names[0].empty())
  {
    names[0] = pick("f1", names[1]);
  }
  if (names[1].empty())
  {
    names[1] = pick("f2", names[0]);
    if (names[1].empty())
    {
      names[1] = names[0]; // one field only: both use it (the caller warns)
    }
  }
}

std::string CheckFieldArray(const FieldArraysInfo& info, const std::string& name, int association)
{
  if (name.empty())
  {
    return info.PointArrays.empty()
      ? std::string("the input has no point arrays at all; fiber surfaces need two "
                    "single-component point arrays")
      : std::string("the input has no (further) single-component point array to use");
  }
  const bool isCellArray = Contains(info.CellArrays, name);
  if (association == vtkDataObject::FIELD_ASSOCIATION_CELLS ||
    (!FindPointArray(info, name) && isCellArray))
  {
    return "'" + name + "' is a cell array, not a point array; fiber surfaces need point " +
      "arrays (apply Cell Data to Point Data first)";
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
    association != vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS)
  {
    return "'" + name + "' is not a point array; fiber surfaces need point arrays";
  }
  const FieldArrayInfo* array = FindPointArray(info, name);
  if (!array)
  {
    if (info.PointArrays.empty())
    {
      return "the input has no point arrays at all; fiber surfaces need two single-component "
             "point arrays";
    }
    std::string why = "the input has no point array named '" + name + "' (its point arrays:";
    for (std::size_t i = 0; i < info.PointArrays.size(); ++i)
    {
      why += std::string(i ? ", '" : " '") + info.PointArrays[i].Name + "'";
    }
    return why + ")";
  }
  if (!array->Numeric)
  {
    return "point array '" + name + "' is not numeric";
  }
  if (array->Components != 1)
  {
    return "point array '" + name + "' has " + std::to_string(array->Components) +
      " components; fiber surfaces need single-component point arrays (extract one component "
      "or the magnitude first, e.g. with the Calculator)";
  }
  if (info.Points >= 0 && array->Tuples >= 0 && array->Tuples != info.Points)
  {
    return "point array '" + name + "' holds " + std::to_string(array->Tuples) +
      " values but the dataset has " + std::to_string(info.Points) +
      " points; a point array needs exactly one value per point (the reader or source that "
      "made it is inconsistent)";
  }
  return std::string();
}

void ResolveFiberArrays(vtkAlgorithm* algorithm, const std::vector<FieldBlock>& blocks,
  bool imagesOnly, std::string names[2], int associations[2])
{
  for (int c = 0; c < 2; ++c)
  {
    names[c].clear();
    associations[c] = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkInformation* info = algorithm->GetInputArrayInformation(c);
    if (info && info->Has(vtkDataObject::FIELD_NAME()))
    {
      names[c] = info->Get(vtkDataObject::FIELD_NAME());
    }
    if (info && info->Has(vtkDataObject::FIELD_ASSOCIATION()))
    {
      associations[c] = info->Get(vtkDataObject::FIELD_ASSOCIATION());
    }
  }
  for (const FieldBlock& block : blocks)
  {
    vtkDataSet* data =
      imagesOnly ? vtkImageData::SafeDownCast(block.Data) : vtkDataSet::SafeDownCast(block.Data);
    const FieldArraysInfo arrays = DescribeFieldArrays(data);
    if (data && !arrays.PointArrays.empty())
    {
      ChooseFiberArrays(FieldCandidates(arrays), names);
      break;
    }
  }
}

std::vector<FieldBlock> CollectFieldBlocks(vtkDataObject* data)
{
  std::vector<FieldBlock> blocks;
  auto tree = vtkDataObjectTree::SafeDownCast(data);
  if (!tree)
  {
    if (data)
    {
      blocks.push_back({ data, std::string() });
    }
    return blocks;
  }
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(tree->NewTreeIterator());
  it->VisitOnlyLeavesOn();
  it->TraverseSubTreeOn();
  it->SkipEmptyNodesOff();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    FieldBlock block;
    block.Data = it->GetCurrentDataObject();
    vtkInformation* meta = it->HasCurrentMetaData() ? it->GetCurrentMetaData() : nullptr;
    if (meta && meta->Has(vtkCompositeDataSet::NAME()) && meta->Get(vtkCompositeDataSet::NAME()))
    {
      block.Name = meta->Get(vtkCompositeDataSet::NAME());
    }
    else
    {
      block.Name = "block " + std::to_string(it->GetCurrentFlatIndex());
    }
    if (block.Data && !vtkDataObjectTree::SafeDownCast(block.Data))
    {
      blocks.push_back(block);
    }
  }
  return blocks;
}

std::string DescribeSkippedBlocks(
  const std::vector<std::pair<std::string, std::string>>& skipped, std::size_t total)
{
  if (skipped.empty())
  {
    return std::string();
  }
  std::string text = std::to_string(skipped.size()) + " of " + std::to_string(total) +
    (total == 1 ? " block" : " blocks") + (skipped.size() == 1 ? " is" : " are") + " skipped:";
  for (std::size_t i = 0; i < skipped.size(); ++i)
  {
    std::string why = skipped[i].second;
    if (!why.empty() && why.back() == '.')
    {
      why.pop_back(); // a sentence of its own elsewhere; here it sits in brackets
    }
    text += std::string(i ? ", '" : " '") + skipped[i].first + "' (" + why + ")";
  }
  return text;
}

FieldArraysInfo DescribeFieldArrays(vtkDataSet* data)
{
  FieldArraysInfo info;
  if (!data)
  {
    return info;
  }
  info.Points = data->GetNumberOfPoints();
  vtkPointData* pd = data->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = pd->GetAbstractArray(i);
    if (array && array->GetName())
    {
      FieldArrayInfo entry;
      entry.Name = array->GetName();
      entry.Components = array->GetNumberOfComponents();
      entry.Numeric = vtkDataArray::SafeDownCast(array) != nullptr;
      entry.Tuples = array->GetNumberOfTuples();
      info.PointArrays.push_back(entry);
    }
  }
  vtkCellData* cd = data->GetCellData();
  for (int i = 0; i < cd->GetNumberOfArrays(); ++i)
  {
    if (const char* name = cd->GetArrayName(i))
    {
      info.CellArrays.emplace_back(name);
    }
  }
  return info;
}

vtkDataArray* FindFieldArray(
  vtkDataSet* data, const std::string& name, int association, std::string& why)
{
  why = CheckFieldArray(DescribeFieldArrays(data), name, association);
  return why.empty() ? data->GetPointData()->GetArray(name.c_str()) : nullptr;
}

namespace
{
struct JointCountsWorker
{
  const int* Extent;
  const int* Owned;
  const double* Range1;
  const double* Range2;
  int Bins;
  std::vector<double> Counts;
  double Corners[4] = { 0.0, 0.0, 0.0, 0.0 };

  template <typename Array1, typename Array2>
  void operator()(Array1* a1, Array2* a2)
  {
    const auto v1 = vtk::DataArrayValueRange<1>(a1);
    const auto v2 = vtk::DataArrayValueRange<1>(a2);
    const int* e = this->Extent;
    const vtkIdType nx = e[1] - e[0] + 1, nxy = nx * (e[3] - e[2] + 1);
    const double lo1 = this->Range1[0], lo2 = this->Range2[0];
    const double hi1 = this->Range1[1], hi2 = this->Range2[1];
    const double w1 = hi1 - lo1, w2 = hi2 - lo2;
    const int bins = this->Bins;
    struct Partial
    {
      std::vector<double> Counts;
      RangeCornerCounts Corners;
    };
    vtkSMPThreadLocal<Partial> partials;
    const int* o = this->Owned;
    vtkSMPTools::For(o[4], o[5] + 1, [&](vtkIdType kBegin, vtkIdType kEnd) {
      Partial& p = partials.Local();
      if (p.Counts.empty())
      {
        p.Counts.assign(static_cast<std::size_t>(bins) * bins, 0.0);
      }
      for (vtkIdType k = kBegin; k < kEnd; ++k)
      {
        for (int j = o[2]; j <= o[3]; ++j)
        {
          const vtkIdType row = (k - e[4]) * nxy + (j - e[2]) * nx - e[0];
          for (int i = o[0]; i <= o[1]; ++i)
          {
            const double x = static_cast<double>(v1[row + i]);
            const double y = static_cast<double>(v2[row + i]);
            if (!std::isfinite(x) || !std::isfinite(y))
            {
              continue;
            }
            p.Corners.Add(x, y, this->Range1, this->Range2);
            const int b1 = w1 > 0 ? static_cast<int>((x - lo1) / w1 * bins) : 0;
            const int b2 = w2 > 0 ? static_cast<int>((y - lo2) / w2 * bins) : 0;
            p.Counts[std::min(std::max(b1, 0), bins - 1) +
              bins * std::min(std::max(b2, 0), bins - 1)] += 1.0;
          }
        }
      }
    });
    this->Counts.assign(static_cast<std::size_t>(bins) * bins, 0.0);
    for (const Partial& p : partials)
    {
      for (std::size_t b = 0; b < p.Counts.size(); ++b)
      {
        this->Counts[b] += p.Counts[b];
      }
      for (int c = 0; c < 4; ++c)
      {
        this->Corners[c] += p.Corners.Count[c];
      }
    }
  }
};
}

void AddToJointCounts(vtkDataArray* f1, vtkDataArray* f2, const int extent[6], const int owned[6],
  const double range1[2], const double range2[2], int bins, double* counts, double cornerCounts[4])
{
  const vtkIdType points = static_cast<vtkIdType>(extent[1] - extent[0] + 1) *
    (extent[3] - extent[2] + 1) * (extent[5] - extent[4] + 1);
  if (!f1 || !f2 || bins < 1 || f1->GetNumberOfTuples() < points ||
    f2->GetNumberOfTuples() < points || owned[0] > owned[1] || owned[2] > owned[3] ||
    owned[4] > owned[5])
  {
    return;
  }
  JointCountsWorker worker{ extent, owned, range1, range2, bins, {} };
  // Typed loops for float and double (the usual fields); other types through vtkDataArray.
  using Reals =
    vtkArrayDispatch::Dispatch2ByValueType<vtkArrayDispatch::Reals, vtkArrayDispatch::Reals>;
  if (!Reals::Execute(f1, f2, worker))
  {
    worker(f1, f2);
  }
  for (std::size_t b = 0; b < worker.Counts.size(); ++b)
  {
    counts[b] += worker.Counts[b];
  }
  for (int c = 0; c < 4; ++c)
  {
    cornerCounts[c] += worker.Corners[c];
  }
}

vtkIdType ComputeFiniteRange(vtkDataArray* array, double range[2])
{
  FiniteRangeWorker worker;
  if (array && !vtkArrayDispatch::Dispatch::Execute(array, worker))
  {
    worker(array); // vtkDataArray fallback for unusual array types
  }
  range[0] = worker.Range[0];
  range[1] = worker.Range[1];
  return worker.NonFinite;
}

void FiberFieldRanges::Include(vtkDataArray* field1, vtkDataArray* field2)
{
  vtkDataArray* fields[2] = { field1, field2 };
  for (int c = 0; c < 2; ++c)
  {
    double range[2];
    this->NonFinite[c] += static_cast<double>(ComputeFiniteRange(fields[c], range));
    this->Range[c][0] = std::min(this->Range[c][0], range[0]);
    this->Range[c][1] = std::max(this->Range[c][1], range[1]);
  }
}

void FiberFieldRanges::Include(
  vtkDataArray* field1, vtkDataArray* field2, vtkImageData* image, const int wholeExtent[6])
{
  const double before[2] = { this->NonFinite[0], this->NonFinite[1] };
  this->Include(field1, field2);
  if (!image || (this->NonFinite[0] == before[0] && this->NonFinite[1] == before[1]))
  {
    return; // no value without data (the usual case): nothing to count again
  }
  int extent[6], counted[6];
  image->GetExtent(extent);
  CountedPointExtent(image, wholeExtent, counted);
  auto ghosts = vtkUnsignedCharArray::SafeDownCast(
    image->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  vtkDataArray* fields[2] = { field1, field2 };
  for (int c = 0; c < 2; ++c)
  {
    if (this->NonFinite[c] != before[c])
    {
      this->NonFinite[c] =
        before[c] + static_cast<double>(CountNonFinite(fields[c], extent, counted, ghosts));
    }
  }
}

void CountedPointExtent(vtkImageData* image, const int wholeExtent[6], int counted[6])
{
  OwnedPointExtent(image, counted);
  for (int a = 0; a < 3; ++a)
  {
    const bool knownWhole = wholeExtent[2 * a] <= wholeExtent[2 * a + 1];
    // A piece one plane thick inside the whole extent holds no cells: its plane is the next
    // piece's too, and it counts nothing.
    if (knownWhole && counted[2 * a + 1] < wholeExtent[2 * a + 1])
    {
      --counted[2 * a + 1];
    }
  }
}

vtkIdType CountNonFinite(
  vtkDataArray* field, const int extent[6], const int counted[6], vtkUnsignedCharArray* pointGhosts)
{
  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const vtkIdType points = nx * ny * (extent[5] - extent[4] + 1);
  if (!field || field->GetNumberOfTuples() < points)
  {
    return 0;
  }
  const unsigned char* ghosts = pointGhosts && pointGhosts->GetNumberOfTuples() == points
    ? pointGhosts->GetPointer(0)
    : nullptr;
  constexpr unsigned char notCounted =
    vtkDataSetAttributes::DUPLICATEPOINT | vtkDataSetAttributes::HIDDENPOINT;
  vtkIdType bad = 0;
  for (int k = std::max(counted[4], extent[4]); k <= std::min(counted[5], extent[5]); ++k)
  {
    for (int j = std::max(counted[2], extent[2]); j <= std::min(counted[3], extent[3]); ++j)
    {
      const vtkIdType row = ((k - extent[4]) * ny + (j - extent[2])) * nx - extent[0];
      for (int i = std::max(counted[0], extent[0]); i <= std::min(counted[1], extent[1]); ++i)
      {
        const vtkIdType id = row + i;
        if (ghosts && (ghosts[id] & notCounted) != 0)
        {
          continue;
        }
        bad += std::isfinite(field->GetComponent(id, 0)) ? 0 : 1;
      }
    }
  }
  return bad;
}

void FiberFieldRanges::Include(const FiberFieldRanges& other)
{
  for (int c = 0; c < 2; ++c)
  {
    this->Range[c][0] = std::min(this->Range[c][0], other.Range[c][0]);
    this->Range[c][1] = std::max(this->Range[c][1], other.Range[c][1]);
    this->NonFinite[c] += other.NonFinite[c];
  }
}

void FiberFieldRanges::GetMaximumReducible(double values[4]) const
{
  for (int c = 0; c < 2; ++c)
  {
    values[2 * c] = -this->Range[c][0];
    values[2 * c + 1] = this->Range[c][1];
  }
}

void FiberFieldRanges::SetFromMaximumReducible(const double values[4])
{
  for (int c = 0; c < 2; ++c)
  {
    this->Range[c][0] = -values[2 * c];
    this->Range[c][1] = values[2 * c + 1];
  }
}

bool FiberFieldRanges::operator==(const FiberFieldRanges& other) const
{
  for (int c = 0; c < 2; ++c)
  {
    if (this->Range[c][0] != other.Range[c][0] || this->Range[c][1] != other.Range[c][1] ||
      this->NonFinite[c] != other.NonFinite[c])
    {
      return false;
    }
  }
  return true;
}

namespace
{
/// Cells per axis of a point extent: a flat axis has one cell layer.
void CellsOf(const int extent[6], int cells[3])
{
  for (int a = 0; a < 3; ++a)
  {
    cells[a] = std::max(extent[2 * a + 1] - extent[2 * a], 1);
  }
}
}

vtkUnsignedCharArray* GhostCellArray(vtkImageData* image)
{
  auto ghosts = vtkUnsignedCharArray::SafeDownCast(
    image->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  int cells[3];
  CellsOf(image->GetExtent(), cells);
  return ghosts &&
      ghosts->GetNumberOfTuples() == static_cast<vtkIdType>(cells[0]) * cells[1] * cells[2]
    ? ghosts
    : nullptr;
}

bool OwnedPointExtent(vtkImageData* image, int owned[6])
{
  image->GetExtent(owned);
  vtkUnsignedCharArray* ghosts = GhostCellArray(image);
  int cells[3];
  CellsOf(owned, cells);
  if (!ghosts)
  {
    return false;
  }
  // The bounding box of the cells that are not ghosts, in cell indices of the image, one axis
  // after the other: the first and the last slab across the axis (within the box found so
  // far) that holds such a cell. Ghost cells lie in a few layers around a piece, so this reads
  // those layers and stops at the first owned cell of each side, instead of every cell.
  const unsigned char* g = ghosts->GetPointer(0);
  const auto holdsOwnedCell = [&](const int from[3], const int to[3]) {
    for (int k = from[2]; k < to[2]; ++k)
    {
      for (int j = from[1]; j < to[1]; ++j)
      {
        const unsigned char* row = g + (static_cast<vtkIdType>(k) * cells[1] + j) * cells[0];
        for (int i = from[0]; i < to[0]; ++i)
        {
          if ((row[i] & vtkDataSetAttributes::DUPLICATECELL) == 0)
          {
            return true;
          }
        }
      }
    }
    return false;
  };
  int lo[3] = { 0, 0, 0 };
  int hi[3] = { cells[0] - 1, cells[1] - 1, cells[2] - 1 }; // inclusive
  for (int a = 2; a >= 0; --a)
  {
    const auto holdsSlab = [&](int at) {
      int from[3] = { lo[0], lo[1], lo[2] }, to[3] = { hi[0] + 1, hi[1] + 1, hi[2] + 1 };
      from[a] = at;
      to[a] = at + 1;
      return holdsOwnedCell(from, to);
    };
    int first = lo[a];
    while (first <= hi[a] && !holdsSlab(first))
    {
      ++first;
    }
    if (first > hi[a])
    {
      hi[a] = lo[a] - 1; // no owned cell at all
      break;
    }
    int last = hi[a];
    while (last > first && !holdsSlab(last))
    {
      --last;
    }
    lo[a] = first;
    hi[a] = last;
  }
  int extent[6];
  image->GetExtent(extent);
  for (int a = 0; a < 3; ++a)
  {
    if (hi[a] < lo[a])
    {
      owned[0] = owned[2] = owned[4] = 0;
      owned[1] = owned[3] = owned[5] = -1;
      return true;
    }
    owned[2 * a] = extent[2 * a] + lo[a];
    // A cell's upper points belong to it too, except along a flat axis.
    owned[2 * a + 1] = std::min(extent[2 * a] + hi[a] + 1, extent[2 * a + 1]);
  }
  return true;
}
}
