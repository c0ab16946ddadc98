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
  EXPECT_NE(
    Reason(set, Add(set, { 0, 0, 0, 0, 1, 1, 1, 1 })).find("at least 3"), std::string::npos);
  EXPECT_NE(Reason(set, Add(set, { 0, 0, 1, 1, 2, 2, 3, 3 })).find("zero area"), std::string::npos);
  EXPECT_NE(Reason(set, Add(set, { 0, 0, 1, 0, NAN, 1 })).find("NaN"), std::string::npos);
  EXPECT_NE(Reason(set, Add(set, { 0, 0, 1, 0, std::numeric_limits<double>::infinity(), 1 }))
              .find("infinite"),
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

// The one codec of the representation's three polygon properties: what the representation,
// the editor item, the panel and the pvpython helper all read a list as.
TEST(PolygonSet, PropertiesCodecRoundTripsAndFillsDefaults)
{
  vtkNew<vtkFiberPolygonSet> set;
  const std::vector<double> triplets = { 0, 0, 0, 0, 1, 0, 0, 0, 1, 1, 2, 2, 1, 3, 3 };
  const std::vector<double> colors = { 1, 0, 0, 0.5, 0, 1, 0, 1 };
  const std::vector<int> closed = { 1, 0 };
  std::string error;
  std::vector<std::string> notes;
  ASSERT_TRUE(set->SetFromProperties(triplets, colors, closed, &error, &notes)) << error;
  EXPECT_TRUE(error.empty());
  EXPECT_TRUE(notes.empty());
  std::vector<double> t, c;
  std::vector<int> k;
  set->GetProperties(t, c, k);
  EXPECT_EQ(t, triplets);
  EXPECT_EQ(c, colors);
  EXPECT_EQ(k, closed);

  // No colours or flags: the palette and closed, without a note; then a shorter list.
  ASSERT_TRUE(set->SetFromProperties(triplets, {}, {}, &error, &notes));
  EXPECT_TRUE(notes.empty());
  double rgba[4], expected[4];
  for (int p = 0; p < 2; ++p)
  {
    set->GetColor(p, rgba);
    vtkFiberPolygonSet::GetDefaultColor(p, expected);
    EXPECT_EQ(std::vector<double>(rgba, rgba + 4), std::vector<double>(expected, expected + 4));
    EXPECT_TRUE(set->GetClosed(p));
  }
  vtkFiberPolygonSet::GetDefaultColor(0, rgba);
  EXPECT_EQ(rgba[0], 0.25); // the Revolution preset's blue
  vtkFiberPolygonSet::GetDefaultColor(vtkFiberPolygonSet::NumberOfDefaultColors, expected);
  EXPECT_EQ(std::vector<double>(rgba, rgba + 4), std::vector<double>(expected, expected + 4));
  ASSERT_TRUE(set->SetFromProperties(triplets, { 1, 0, 0, 1 }, { 0 }, &error, &notes));
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[0].find(
              "FiberPolygonColors holds 1 colour for 2 polygons; the others use default colours"),
    std::string::npos)
    << notes[0];
  EXPECT_NE(notes[1].find("FiberPolygonClosed holds 1 flag for 2 polygons; the others are closed"),
    std::string::npos)
    << notes[1];
  EXPECT_FALSE(set->GetClosed(0));
  EXPECT_TRUE(set->GetClosed(1));
  set->GetColor(1, rgba);
  vtkFiberPolygonSet::GetDefaultColor(1, expected);
  EXPECT_EQ(rgba[0], expected[0]);

  // A colour list that is not RGBA, a component outside [0, 1], a gap in the indices.
  notes.clear();
  ASSERT_TRUE(set->SetFromProperties(triplets, { 1, 0, 0, 1, 0, 2, 0, 1, 0 }, {}, &error, &notes));
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[0].find("holds 9 numbers, not RGBA"), std::string::npos) << notes[0];
  EXPECT_NE(notes[1].find("colour 1 has the component 2"), std::string::npos) << notes[1];
  notes.clear();
  ASSERT_TRUE(set->SetFromProperties(
    { 0, 0, 0, 0, 1, 0, 0, 0, 1, 2, 0, 0, 2, 1, 0, 2, 0, 1 }, {}, {}, &error, &notes));
  EXPECT_EQ(set->GetNumberOfPolygons(), 2);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("no vertex with polygon index 1"), std::string::npos) << notes[0];

  // A polygon added without a colour takes the palette's colour of its index.
  vtkNew<vtkFiberPolygonSet> added;
  const double xy[] = { 0, 0, 1, 0, 0, 1 };
  added->AddPolygon(xy, 3);
  added->AddPolygon(xy, 3);
  added->GetColor(1, rgba);
  vtkFiberPolygonSet::GetDefaultColor(1, expected);
  EXPECT_EQ(std::vector<double>(rgba, rgba + 4), std::vector<double>(expected, expected + 4));
}

TEST(PolygonSet, PropertiesCodecRefusesEachMalformedListWithItsOwnMessage)
{
  vtkNew<vtkFiberPolygonSet> set;
  ASSERT_TRUE(set->SetFromProperties({ 0, 0, 0, 0, 1, 0, 0, 0, 1 }, {}, {}));
  const std::vector<double> before = set->GetTriplets();
  struct Case
  {
    std::vector<double> Triplets;
    const char* Expected;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
    { { 0, 0.2 },
      "FiberPolygons holds 2 numbers, which are not (polygon index, value1, value2) triplets" },
    { { 0, 0, 0, 0, 1 }, "holds 5 numbers" },
    { { -1, 0, 0 }, "vertex 0 has polygon index -1; an index is a whole number from 0 to 1e6" },
    { { 0.5, 0, 0 }, "polygon index 0.5; an index is a whole number" },
    { { 2e6, 0, 0 }, "an index is a whole number from 0 to 1e6" },
    { { 1, 0, 0, 0, 1, 1 }, "vertex 1 has polygon index 0, smaller than the index 1 before it" },
    { { 0, 0, 0, 0, nan, 1 }, "vertex 1 (polygon 0) is (nan, 1); values must be finite" },
  };
  for (const Case& c : cases)
  {
    std::string error = "unset";
    EXPECT_FALSE(set->SetFromProperties(c.Triplets, {}, {}, &error));
    EXPECT_NE(error.find(c.Expected), std::string::npos) << error;
    EXPECT_EQ(vtkFiberPolygonSet::CheckTriplets(c.Triplets.data(), c.Triplets.size()), error);
    EXPECT_EQ(set->GetTriplets(), before); // refused: unchanged
  }
  // An empty list is a valid list of no polygons.
  std::string error = "unset";
  EXPECT_TRUE(set->SetFromProperties({}, {}, {}, &error));
  EXPECT_TRUE(error.empty());
  EXPECT_EQ(set->GetNumberOfPolygons(), 0);
}

TEST(PolygonSet, BoundaryMeetsBoxTellsPolygonsThatCannotDrawAnything)
{
  vtkNew<vtkFiberPolygonSet> set;
  const double r1[2] = { 0.0, 1.0 }, r2[2] = { -1.0, 1.0 };
  const int inside = Add(set, { 0.2, -0.5, 0.8, -0.5, 0.5, 0.5 });
  const int across = Add(set, { 0.5, 0.0, 3.0, 0.0, 3.0, 2.0 });  // one edge enters the box
  const int outside = Add(set, { 2.0, 2.0, 3.0, 2.0, 3.0, 3.0 }); // the case
  const int around = Add(set, { -5.0, -5.0, 5.0, -5.0, 5.0, 5.0, -5.0, 5.0 }); // encloses it
  const int corner = Add(set, { 1.0, 1.0, 2.0, 1.0, 2.0, 2.0 });               // touches the corner
  const int openLine = Add(set, { -1.0, 0.5, 2.0, 0.5 }, false); // an open line through it
  EXPECT_TRUE(set->BoundaryMeetsBox(inside, r1, r2));
  EXPECT_TRUE(set->BoundaryMeetsBox(across, r1, r2));
  EXPECT_FALSE(set->BoundaryMeetsBox(outside, r1, r2));
  EXPECT_FALSE(set->BoundaryMeetsBox(around, r1, r2));
  EXPECT_TRUE(set->BoundaryMeetsBox(corner, r1, r2));
  EXPECT_TRUE(set->BoundaryMeetsBox(openLine, r1, r2));
}
