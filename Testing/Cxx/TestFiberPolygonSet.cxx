// SPDX-License-Identifier: BSD-3-Clause
#include "FiberTestHelpers.h"
#include "vtkFiberPolygonSet.h"

#include "vtkNew.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
int Add(vtkFiberPolygonSet* set, std::vector<double> xy, bool closed = true)
{
  return set->AddPolygon(xy.data(), static_cast<int>(xy.size() / 2), closed);
}

std::string Reason(vtkFiberPolygonSet* set, int p)
{
  std::string reason;
  EXPECT_FALSE(set->IsValid(p, &reason));
  return reason;
}
}

TEST(PolygonSet, ValidationRules)
{
  vtkNew<vtkFiberPolygonSet> set;
  const int triangle = Add(set, { 0, 0, 1, 0, 0, 1 });
  EXPECT_TRUE(set->IsValid(triangle));

  EXPECT_NE(Reason(set, Add(set, {})).find("at least 3"), std::string::npos);
  EXPECT_NE(Reason(set, Add(set, { 0, 0 })).find("at least 3"), std::string::npos);
  EXPECT_NE(Reason(set, Add(set, { 0, 0, 1, 1 })).find("at least 3"), std::string::npos);
  // Repeated vertices do not count as distinct.
  EXPECT_NE(Reason(set, Add(set, { 0, 0, 0, 0, 1, 1, 1, 1 })).find("at least 3"), std::string::npos);
  EXPECT_NE(Reason(set, Add(set, { 0, 0, 1, 1, 2, 2, 3, 3 })).find("zero area"), std::string::npos);
  EXPECT_NE(Reason(set, Add(set, { 0, 0, 1, 0, NAN, 1 })).find("NaN"), std::string::npos);
  EXPECT_NE(Reason(set, Add(set, { 0, 0, 1, 0, std::numeric_limits<double>::infinity(), 1 })).find("infinite"),
    std::string::npos);
  // Open polylines need two distinct vertices.
  EXPECT_TRUE(set->IsValid(Add(set, { 0, 0, 1, 1 }, false)));
  EXPECT_NE(Reason(set, Add(set, { 2, 2, 2, 2 }, false)).find("at least 2"), std::string::npos);

  // Repeated consecutive vertices and a closing duplicate are accepted and cleaned.
  const int messy = Add(set, { 0, 0, 0, 0, 1, 0, 1, 1, 0, 0 });
  EXPECT_TRUE(set->IsValid(messy));
  EXPECT_EQ(set->GetCleanVertices(messy).size(), 3u);

  // Huge but finite coordinates are fine.
  EXPECT_TRUE(set->IsValid(Add(set, { -1e300, -1e300, 1e300, -1e300, 0, 1e300 })));
  // A thin but real sliver is not "zero area".
  EXPECT_TRUE(set->IsValid(Add(set, { 0, 0, 1, 0, 0.5, 1e-9 })));
}

TEST(PolygonSet, SelfIntersectionIsDetectedButValid)
{
  vtkNew<vtkFiberPolygonSet> set;
  const int bowTie = Add(set, { 0, 0, 1, 1, 1, 0, 0, 1 });
  EXPECT_TRUE(set->IsValid(bowTie));
  EXPECT_TRUE(set->IsSelfIntersecting(bowTie));
  const int square = Add(set, { 0, 0, 1, 0, 1, 1, 0, 1 });
  EXPECT_FALSE(set->IsSelfIntersecting(square));
}

TEST(PolygonSet, EditingFiresModified)
{
  vtkNew<vtkFiberPolygonSet> set;
  const int p = Add(set, { 0, 0, 1, 0, 0, 1 });
  vtkMTimeType t = set->GetMTime();
  set->SetVertex(p, 1, 2.0, 0.0);
  EXPECT_GT(set->GetMTime(), t);
  double v[2];
  set->GetVertex(p, 1, v);
  EXPECT_EQ(v[0], 2.0);

  t = set->GetMTime();
  set->SetVertex(p, 1, 2.0, 0.0); // no change, no Modified
  EXPECT_EQ(set->GetMTime(), t);

  set->InsertVertex(p, 1, 1.0, -1.0);
  EXPECT_EQ(set->GetNumberOfVertices(p), 4);
  set->GetVertex(p, 1, v);
  EXPECT_EQ(v[1], -1.0);
  set->RemoveVertex(p, 1);
  EXPECT_EQ(set->GetNumberOfVertices(p), 3);

  set->ScalePolygon(p, 0.5); // centroid (2/3, 1/3)
  set->GetVertex(p, 0, v);
  EXPECT_NEAR(v[0], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(v[1], 1.0 / 6.0, 1e-15);
  set->TranslatePolygon(p, 1.0, 2.0);
  set->GetVertex(p, 0, v);
  EXPECT_NEAR(v[0], 4.0 / 3.0, 1e-15);

  set->SetColor(p, 0.1, 0.2, 0.3, 0.4);
  double rgba[4];
  set->GetColor(p, rgba);
  EXPECT_EQ(rgba[3], 0.4);
  set->SetClosed(p, false);
  EXPECT_FALSE(set->GetClosed(p));
}

TEST(PolygonSet, BadIndicesAreErrorsNotCrashes)
{
  vtkNew<vtkFiberPolygonSet> set;
  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(set);
  double v[2] = { 7, 7 };
  set->GetVertex(3, 0, v);
  set->SetVertex(-1, 0, 1, 1);
  set->RemovePolygon(0);
  EXPECT_EQ(v[0], 7);
  EXPECT_TRUE(messages->ErrorContains("out of range"));
  EXPECT_EQ(messages->Errors.size(), 3u);
}

TEST(PolygonSet, TripletsRoundTrip)
{
  vtkNew<vtkFiberPolygonSet> set;
  const double triplets[] = { 0, 0, 0, 0, 1, 0, 0, 0, 1, 1, 5, 5, 1, 6, 5 };
  ASSERT_TRUE(set->SetFromTriplets(triplets, 15));
  ASSERT_EQ(set->GetNumberOfPolygons(), 2);
  EXPECT_EQ(set->GetNumberOfVertices(0), 3);
  EXPECT_EQ(set->GetNumberOfVertices(1), 2);
  const std::vector<double> back = set->GetTriplets();
  EXPECT_EQ(back, std::vector<double>(triplets, triplets + 15));

  // Closed flags and colours of surviving indices are kept across a vertex update.
  set->SetClosed(1, false);
  set->SetColor(1, 1, 0, 0, 0.5);
  ASSERT_TRUE(set->SetFromTriplets(triplets, 15));
  EXPECT_FALSE(set->GetClosed(1));

  vtkNew<fibertest::MessageCollector> messages;
  messages->Attach(set);
  const double decreasing[] = { 1, 0, 0, 0, 1, 1 };
  EXPECT_FALSE(set->SetFromTriplets(decreasing, 6));
  EXPECT_FALSE(set->SetFromTriplets(triplets, 14));
  const double negative[] = { -1, 0, 0 };
  EXPECT_FALSE(set->SetFromTriplets(negative, 3));
  EXPECT_EQ(messages->Errors.size(), 3u);
  EXPECT_EQ(set->GetNumberOfPolygons(), 2); // unchanged by the bad calls
}

TEST(PolygonSet, TextRoundTripAndErrors)
{
  vtkNew<vtkFiberPolygonSet> set;
  const std::string text = "# comment\n"
                           "polygon closed 1 0.5 0 1\n"
                           "0 0\n1 0\n0.5 1\n"
                           "\n"
                           "polygon open 0 0 1 0.25\n"
                           "-1 -1\n2 3.5\n";
  std::string error;
  ASSERT_TRUE(set->ReadFromString(text, &error)) << error;
  ASSERT_EQ(set->GetNumberOfPolygons(), 2);
  EXPECT_TRUE(set->GetClosed(0));
  EXPECT_FALSE(set->GetClosed(1));
  double rgba[4];
  set->GetColor(1, rgba);
  EXPECT_EQ(rgba[3], 0.25);

  vtkNew<vtkFiberPolygonSet> copy;
  ASSERT_TRUE(copy->ReadFromString(set->WriteToString(), &error)) << error;
  EXPECT_EQ(copy->GetTriplets(), set->GetTriplets());
  EXPECT_EQ(copy->WriteToString(), set->WriteToString());

  EXPECT_FALSE(set->ReadFromString("0 0\n", &error));
  EXPECT_NE(error.find("line 1"), std::string::npos);
  EXPECT_FALSE(set->ReadFromString("polygon sideways 1 1 1 1\n", &error));
  EXPECT_FALSE(set->ReadFromString("polygon closed 1 1 1\n", &error));
  EXPECT_FALSE(set->ReadFromString("polygon closed 1 1 1 1\n0 0 0\n", &error));
  EXPECT_NE(error.find("line 2"), std::string::npos);
  EXPECT_EQ(set->GetNumberOfPolygons(), 2); // failed reads leave the set unchanged
}
