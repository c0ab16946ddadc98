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

#include <gtest/gtest.h>

#include <limits>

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
