// SPDX-License-Identifier: BSD-3-Clause
// The one rule for the two fields (FiberFieldArrays.h): which arrays are chosen when none is
// named, the messages for unusable ones, and the finite ranges over blocks and ranks.
#include "FiberFieldArrays.h"

#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using fibersurfaces::ChooseFiberArrays;

TEST(FieldArrays, EmptyNamesTakeF1AndF2OrTheFirstTwoArrays)
{
  std::string names[2];
  ChooseFiberArrays({ "a", "b", "c" }, names);
  EXPECT_EQ(names[0], "a");
  EXPECT_EQ(names[1], "b");

  std::string preferred[2];
  ChooseFiberArrays({ "a", "f2", "b", "f1" }, preferred);
  EXPECT_EQ(preferred[0], "f1");
  EXPECT_EQ(preferred[1], "f2");

  // Data without f1/f2, like Isabel's two time steps after Append Attributes: two different.
  std::string isabel[2];
  ChooseFiberArrays({ "velocityMag", "velocityMag_input_1" }, isabel);
  EXPECT_EQ(isabel[0], "velocityMag");
  EXPECT_EQ(isabel[1], "velocityMag_input_1");
}

TEST(FieldArrays, NamedArraysAreKeptEvenTheSameTwice)
{
  std::string named[2] = { "c", "a" };
  ChooseFiberArrays({ "a", "b", "c" }, named);
  EXPECT_EQ(named[0], "c");
  EXPECT_EQ(named[1], "a");

  std::string same[2] = { "b", "b" }; // a deliberate (f, f): drawn as chosen
  ChooseFiberArrays({ "a", "b", "c" }, same);
  EXPECT_EQ(same[0], "b");
  EXPECT_EQ(same[1], "b");

  std::string onlySecond[2] = { "", "a" };
  ChooseFiberArrays({ "a", "b" }, onlySecond);
  EXPECT_EQ(onlySecond[0], "b");
  EXPECT_EQ(onlySecond[1], "a");

  std::string secondIsF1[2] = { "", "f1" };
  ChooseFiberArrays({ "f1", "f2" }, secondIsF1);
  EXPECT_EQ(secondIsF1[0], "f2");
}

TEST(FieldArrays, OneFieldIsUsedTwiceAndNoneLeavesNamesEmpty)
{
  std::string fromNothing[2];
  ChooseFiberArrays({ "only" }, fromNothing);
  EXPECT_EQ(fromNothing[0], "only");
  EXPECT_EQ(fromNothing[1], "only");

  std::string none[2];
  ChooseFiberArrays({}, none);
  EXPECT_EQ(none[0], "");
  EXPECT_EQ(none[1], "");
}

TEST(FieldArrays, CheckFieldArraySaysWhyInParaViewsWords)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 2);
  auto add = [&](vtkAbstractArray* array, const char* name, int components, bool cells) {
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(cells ? 1 : 8);
    if (cells)
    {
      image->GetCellData()->AddArray(array);
    }
    else
    {
      image->GetPointData()->AddArray(array);
    }
  };
  vtkNew<vtkFloatArray> f1, velocity, cellField;
  vtkNew<vtkStringArray> labels;
  add(f1, "f1", 1, false);
  add(velocity, "velocity", 3, false);
  add(labels, "labels", 1, false);
  add(cellField, "pressure", 1, true);
  const auto info = fibersurfaces::DescribeFieldArrays(image);
  EXPECT_EQ(fibersurfaces::FieldCandidates(info), std::vector<std::string>{ "f1" });
  const int points = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  EXPECT_EQ(fibersurfaces::CheckFieldArray(info, "f1", points), "");
  EXPECT_NE(fibersurfaces::CheckFieldArray(info, "pressure", points)
              .find("'pressure' is a cell array, not a point array; fiber surfaces need point "
                    "arrays (apply Cell Data to Point Data first)"),
    std::string::npos);
  EXPECT_NE(fibersurfaces::CheckFieldArray(info, "f1", vtkDataObject::FIELD_ASSOCIATION_CELLS)
              .find("'f1' is a cell array"),
    std::string::npos);
  EXPECT_EQ(fibersurfaces::CheckFieldArray(info, "nope", points),
    "the input has no point array named 'nope' (its point arrays: 'f1', 'velocity', 'labels')");
  EXPECT_NE(fibersurfaces::CheckFieldArray(info, "velocity", points)
              .find("point array 'velocity' has 3 components; fiber surfaces need "
                    "single-component point arrays"),
    std::string::npos);
  EXPECT_EQ(
    fibersurfaces::CheckFieldArray(info, "labels", points), "point array 'labels' is not numeric");
  EXPECT_NE(fibersurfaces::CheckFieldArray(info, "", points).find("no (further) single-component"),
    std::string::npos);
  EXPECT_NE(fibersurfaces::CheckFieldArray({}, "f1", points).find("no point arrays at all"),
    std::string::npos);

  std::string why;
  EXPECT_EQ(fibersurfaces::FindFieldArray(image, "f1", points, why), f1.Get());
  EXPECT_TRUE(why.empty());
  EXPECT_EQ(fibersurfaces::FindFieldArray(image, "velocity", points, why), nullptr);
  EXPECT_NE(why.find("3 components"), std::string::npos);

  // One tuple per point, or the array is refused (read past its end otherwise).
  fibersurfaces::FieldArraysInfo counted = info;
  counted.Points = 4096;
  counted.PointArrays[0].Tuples = 1000;
  EXPECT_EQ(fibersurfaces::CheckFieldArray(counted, "f1", points),
    "point array 'f1' holds 1000 values but the dataset has 4096 points; a point array needs "
    "exactly one value per point (the reader or source that made it is inconsistent)");
  counted.PointArrays[0].Tuples = -1; // unknown (ParaView's data information): not refused
  EXPECT_EQ(fibersurfaces::CheckFieldArray(counted, "f1", points), "");
  const vtkIdType n = image->GetNumberOfPoints();
  f1->SetNumberOfTuples(n - 1);
  EXPECT_EQ(fibersurfaces::FindFieldArray(image, "f1", points, why), nullptr);
  EXPECT_NE(why.find("holds " + std::to_string(n - 1) + " values but the dataset has " +
              std::to_string(n) + " points"),
    std::string::npos)
    << why;
  f1->SetNumberOfTuples(n);
}

TEST(FieldArrays, FiniteRangesSkipNonFiniteValuesAndCombineOverBlocks)
{
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  vtkNew<vtkDoubleArray> a, b, c, d;
  for (double v : { 2.0, nan, -1.0, inf, 5.0 })
  {
    a->InsertNextValue(v);
  }
  for (double v : { 0.5, 0.25 })
  {
    b->InsertNextValue(v);
  }
  for (double v : { -inf, nan })
  {
    c->InsertNextValue(v);
  }
  double range[2];
  EXPECT_EQ(fibersurfaces::ComputeFiniteRange(a, range), 2);
  EXPECT_EQ(range[0], -1.0);
  EXPECT_EQ(range[1], 5.0);
  EXPECT_EQ(fibersurfaces::ComputeFiniteRange(c, range), 2);
  EXPECT_FALSE(range[0] <= range[1]);

  fibersurfaces::FiberFieldRanges block1, block2, none, total;
  EXPECT_FALSE(none.HasValues());
  block1.Include(a, b);
  block2.Include(b, c); // the second field of this block has no finite value
  EXPECT_TRUE(block1.HasValues());
  EXPECT_FALSE(block2.HasValues(1));
  total.Include(block1);
  total.Include(block2);
  total.Include(none);
  EXPECT_EQ(total.Range[0][0], -1.0);
  EXPECT_EQ(total.Range[0][1], 5.0);
  EXPECT_EQ(total.Range[1][0], 0.25);
  EXPECT_EQ(total.Range[1][1], 0.5);
  EXPECT_EQ(total.NonFinite[0], 2.0);
  EXPECT_EQ(total.NonFinite[1], 2.0);

  // The MAX-reducible form round-trips, and an empty set is neutral for MAX.
  double values[4], empty[4];
  total.GetMaximumReducible(values);
  none.GetMaximumReducible(empty);
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_EQ(std::max(values[i], empty[i]), values[i]);
  }
  fibersurfaces::FiberFieldRanges back;
  back.SetFromMaximumReducible(values);
  back.NonFinite[0] = back.NonFinite[1] = 2.0;
  EXPECT_TRUE(back == total);
}

namespace
{
/// AddToJointCounts on a 7 x 6 x 5 block at `extent` (float and double fields with NaN, values
/// at the ranges' corners) over its `owned` sub-extent, against a plain count.
void CheckJointCounts(const int extent[6], const int owned[6])
{
  const int nx = 7, ny = 6, nz = 5;
  vtkNew<vtkFloatArray> f1;
  vtkNew<vtkDoubleArray> f2;
  f1->SetNumberOfTuples(nx * ny * nz);
  f2->SetNumberOfTuples(nx * ny * nz);
  for (int id = 0; id < nx * ny * nz; ++id)
  {
    f1->SetValue(id, static_cast<float>((id * 7) % 11));
    f2->SetValue(id, id % 13 == 5 ? std::numeric_limits<double>::quiet_NaN() : (id * 3) % 9);
  }
  const double range1[2] = { 0.0, 10.0 }, range2[2] = { 0.0, 8.0 };
  const int bins = 4;
  std::vector<double> counts(bins * bins, 0.0), expected(bins * bins, 0.0);
  double corners[4] = { 0, 0, 0, 0 }, expectedCorners[4] = { 0, 0, 0, 0 };
  fibersurfaces::AddToJointCounts(
    f1, f2, extent, owned, range1, range2, bins, counts.data(), corners);
  for (int k = owned[4]; k <= owned[5]; ++k)
  {
    for (int j = owned[2]; j <= owned[3]; ++j)
    {
      for (int i = owned[0]; i <= owned[1]; ++i)
      {
        const int id = (i - extent[0]) + nx * ((j - extent[2]) + ny * (k - extent[4]));
        const double x = f1->GetValue(id), y = f2->GetValue(id);
        if (!std::isfinite(y))
        {
          continue;
        }
        const int b1 = std::min(static_cast<int>(x / 10.0 * bins), bins - 1);
        const int b2 = std::min(static_cast<int>(y / 8.0 * bins), bins - 1);
        expected[b1 + bins * b2] += 1.0;
        expectedCorners[0] += x == 0.0 && y == 0.0;
        expectedCorners[1] += x == 10.0 && y == 0.0;
        expectedCorners[2] += x == 0.0 && y == 8.0;
        expectedCorners[3] += x == 10.0 && y == 8.0;
      }
    }
  }
  EXPECT_EQ(counts, expected);
  for (int c = 0; c < 4; ++c)
  {
    EXPECT_EQ(corners[c], expectedCorners[c]) << "corner " << c;
  }
  EXPECT_GT(expectedCorners[0] + expectedCorners[1] + expectedCorners[2] + expectedCorners[3], 0.0);
}
}

TEST(FieldArrays, JointCountsMatchAPlainCountOverTheOwnedPoints)
{
  // An owned sub-extent that leaves out the last i and k planes.
  const int extent[6] = { 2, 8, 0, 5, 1, 5 };
  const int owned[6] = { 2, 7, 0, 5, 1, 4 };
  CheckJointCounts(extent, owned);
  // Negative indices (a Wavelet's extent starts at -10): the worker spreads a row's points over
  // interleaved copies of the counts by their place in the row, not by their index.
  const int negative[6] = { -5, 1, -3, 2, -2, 2 };
  const int ownedNegative[6] = { -5, 0, -3, 2, -2, 1 };
  CheckJointCounts(negative, ownedNegative);
}

namespace
{
/// Points z0..z1 of a 4 x 4 x 10 volume split along z, as ParaView delivers a piece with one
/// ghost level: cells outside owned z0o..z1o marked DUPLICATECELL, points outside them
/// DUPLICATEPOINT (vtkDataSet::GenerateGhostArray's rule: the shared plane is in both pieces);
/// f1 is NaN from z index 3 up, f2 +inf at z index 9.
vtkSmartPointer<vtkImageData> GhostedPiece(int z0, int z1, int z0o, int z1o)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(0, 3, 0, 3, z0, z1);
  vtkNew<vtkFloatArray> f1, f2;
  f1->SetName("f1");
  f2->SetName("f2");
  vtkNew<vtkUnsignedCharArray> pointGhosts, cellGhosts;
  pointGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  for (int k = z0; k <= z1; ++k)
  {
    for (int p = 0; p < 16; ++p)
    {
      f1->InsertNextValue(k >= 3 ? std::nanf("") : 0.1f * k);
      f2->InsertNextValue(k == 9 ? std::numeric_limits<float>::infinity() : 0.2f * k);
      pointGhosts->InsertNextValue(
        k < z0o || k > z1o ? static_cast<unsigned char>(vtkDataSetAttributes::DUPLICATEPOINT) : 0);
    }
  }
  for (int k = z0; k < z1; ++k)
  {
    for (int c = 0; c < 9; ++c)
    {
      cellGhosts->InsertNextValue(
        k < z0o || k >= z1o ? static_cast<unsigned char>(vtkDataSetAttributes::DUPLICATECELL) : 0);
    }
  }
  image->GetPointData()->AddArray(f1);
  image->GetPointData()->AddArray(f2);
  image->GetPointData()->AddArray(pointGhosts);
  image->GetCellData()->AddArray(cellGhosts);
  return image;
}
}

TEST(FieldArrays, NonFiniteCountsOfPiecesSumToTheWholeVolumes)
{
  // Two pieces of z [0, 9] sharing the plane z = 4, each with a ghost level: every point
  // without data is counted once (issue 21), where counting every value of the pieces counts
  // the ghost points and the shared plane twice.
  const int whole[6] = { 0, 3, 0, 3, 0, 9 };
  const auto below = GhostedPiece(0, 5, 0, 4);
  const auto above = GhostedPiece(3, 9, 4, 9);
  int counted[6];
  fibersurfaces::CountedPointExtent(below, whole, counted);
  EXPECT_EQ(counted[4], 0);
  EXPECT_EQ(counted[5], 3); // the shared plane is the next piece's
  fibersurfaces::CountedPointExtent(above, whole, counted);
  EXPECT_EQ(counted[4], 4);
  EXPECT_EQ(counted[5], 9); // the whole extent's face is kept
  fibersurfaces::FiberFieldRanges pieces, everything;
  for (vtkImageData* piece : { below.Get(), above.Get() })
  {
    pieces.Include(
      piece->GetPointData()->GetArray("f1"), piece->GetPointData()->GetArray("f2"), piece, whole);
    everything.Include(
      piece->GetPointData()->GetArray("f1"), piece->GetPointData()->GetArray("f2"));
  }
  EXPECT_EQ(pieces.NonFinite[0], 7 * 16); // z index 3 to 9, once
  EXPECT_EQ(pieces.NonFinite[1], 16);
  EXPECT_EQ(everything.NonFinite[0], 3 * 16 + 7 * 16); // z 3, 4, 5 twice
  EXPECT_EQ(pieces.Range[0][0], everything.Range[0][0]);
  EXPECT_EQ(pieces.Range[1][1], everything.Range[1][1]);
  // Points a ghost array marks hidden (blanked) are not counted either.
  auto ghosts = vtkUnsignedCharArray::SafeDownCast(
    above->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  ghosts->SetValue(ghosts->GetNumberOfTuples() - 1, vtkDataSetAttributes::HIDDENPOINT);
  int extent[6];
  above->GetExtent(extent);
  fibersurfaces::CountedPointExtent(above, whole, counted);
  EXPECT_EQ(
    fibersurfaces::CountNonFinite(above->GetPointData()->GetArray("f1"), extent, counted, ghosts),
    6 * 16 - 1);
}

// OwnedPointExtent is the bounding box of the cells without DUPLICATECELL (their points),
// whatever the ghost pattern: compared with a plain scan of every cell.
TEST(FieldArrays, OwnedPointExtentIsTheBoxOfTheCellsThatAreNotGhosts)
{
  const int extent[6] = { 3, 12, -2, 5, 10, 16 }; // 9 x 7 x 6 cells
  const int cells[3] = { 9, 7, 6 };
  struct Case
  {
    const char* Name;
    bool (*Owned)(int i, int j, int k);
  };
  const Case cases[] = {
    { "ghost layers around a box",
      [](int i, int j, int k) { return i >= 1 && i < 8 && j >= 2 && j < 7 && k >= 1 && k < 4; } },
    { "one owned cell", [](int i, int j, int k) { return i == 4 && j == 0 && k == 5; } },
    { "two owned corners",
      [](int i, int j, int k) {
        return (i == 0 && j == 6 && k == 2) || (i == 7 && j == 1 && k == 0);
      } },
    { "owned box with ghost holes inside",
      [](int i, int j, int k) { return i < 6 && j < 5 && (i + j + k) % 3 != 0; } },
    { "no ghosts", [](int, int, int) { return true; } },
    { "all ghosts", [](int, int, int) { return false; } },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkImageData> image;
    image->SetExtent(extent[0], extent[1], extent[2], extent[3], extent[4], extent[5]);
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    int lo[3] = { cells[0], cells[1], cells[2] }, hi[3] = { -1, -1, -1 };
    for (int k = 0; k < cells[2]; ++k)
    {
      for (int j = 0; j < cells[1]; ++j)
      {
        for (int i = 0; i < cells[0]; ++i)
        {
          const bool owned = c.Owned(i, j, k);
          // Other ghost bits do not make a cell a ghost here; only DUPLICATECELL does.
          ghosts->InsertNextValue(owned ? vtkDataSetAttributes::HIDDENCELL * ((i + j) % 2)
                                        : vtkDataSetAttributes::DUPLICATECELL);
          if (owned)
          {
            const int ijk[3] = { i, j, k };
            for (int a = 0; a < 3; ++a)
            {
              lo[a] = std::min(lo[a], ijk[a]);
              hi[a] = std::max(hi[a], ijk[a]);
            }
          }
        }
      }
    }
    image->GetCellData()->AddArray(ghosts);
    int expected[6] = { 0, -1, 0, -1, 0, -1 };
    if (hi[0] >= lo[0])
    {
      for (int a = 0; a < 3; ++a)
      {
        expected[2 * a] = extent[2 * a] + lo[a];
        expected[2 * a + 1] = extent[2 * a] + hi[a] + 1;
      }
    }
    int owned[6];
    EXPECT_TRUE(fibersurfaces::OwnedPointExtent(image, owned)) << c.Name;
    EXPECT_EQ(std::vector<int>(owned, owned + 6), std::vector<int>(expected, expected + 6))
      << c.Name;
  }
}
