// SPDX-License-Identifier: BSD-3-Clause
// FiberRenderSettings: the defaults, Clamped(), and the ParaView XML's domains and default
// values against the same constants (the XML cannot include the header: this test keeps the
// two from drifting apart).
#include "FiberRenderSettings.h"
#include "FiberRayMarch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fs = fibersurfaces;

namespace
{
std::string ReadFile(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The XML element of property `name` (from its opening tag to its closing one).
std::string PropertyElement(const std::string& xml, const std::string& name)
{
  const std::size_t at = xml.find("name=\"" + name + "\"");
  if (at == std::string::npos)
  {
    return std::string();
  }
  const std::size_t open = xml.rfind('<', at);
  const std::size_t space = xml.find(' ', open);
  const std::string tag = xml.substr(open + 1, space - open - 1);
  const std::size_t close = xml.find("</" + tag + ">", at);
  return xml.substr(open, close == std::string::npos ? std::string::npos : close - open);
}

double Attribute(const std::string& element, const std::string& attribute)
{
  std::smatch match;
  const std::regex pattern(attribute + "=\"([^\"]*)\"");
  return std::regex_search(element, match, pattern) ? std::stod(match[1].str()) : NAN;
}
}

TEST(RenderSettings, ClampedKeepsEveryValueWithinItsLimits)
{
  const fs::FiberRenderSettings defaults;
  EXPECT_EQ(defaults, defaults.Clamped());
  fs::FiberRenderSettings wild;
  wild.SegmentSize = 1e9;
  wild.RefinementIterations = -3;
  wild.MinimumStep = 0.0;
  wild.MacrocellSize = 1000;
  wild.InteractiveSubsamplingFactor = 99;
  wild.InteractiveFrameTime = -1.0;
  wild.Interpolation = static_cast<fs::FiberInterpolation>(7);
  wild.Backend = static_cast<fs::FiberBackend>(-1);
  const fs::FiberRenderSettings clamped = wild.Clamped();
  EXPECT_EQ(clamped.SegmentSize, fs::FiberRenderSettings::MaximumSegmentSize);
  EXPECT_EQ(clamped.RefinementIterations, 0);
  EXPECT_EQ(clamped.MinimumStep, fs::FiberRenderSettings::SmallestMinimumStep);
  EXPECT_EQ(clamped.MacrocellSize, fs::FiberRenderSettings::MaximumMacrocellSize);
  EXPECT_EQ(
    clamped.InteractiveSubsamplingFactor, fs::FiberRenderSettings::MaximumSubsamplingFactor);
  EXPECT_EQ(clamped.InteractiveFrameTime, 0.0);
  EXPECT_EQ(clamped.Interpolation, fs::FiberInterpolation::Linear);
  EXPECT_EQ(clamped.Backend, fs::FiberBackend::Auto);
  wild.SegmentSize = NAN;
  EXPECT_EQ(wild.Clamped().SegmentSize, defaults.SegmentSize) << "NaN: the default";
  wild.InteractiveFrameTime = NAN;
  EXPECT_EQ(wild.Clamped().InteractiveFrameTime, defaults.InteractiveFrameTime);
  wild.SegmentSize = 1e-9;
  EXPECT_EQ(wild.Clamped().SegmentSize, fs::FiberRenderSettings::MinimumSegmentSize);
  EXPECT_NE(wild.Clamped(), defaults);

  // The march's policy starts from the same defaults.
  const fs::MarchPolicy<float> policy;
  EXPECT_EQ(policy.Segment, static_cast<float>(defaults.SegmentSize));
  EXPECT_EQ(policy.MinimumStep, static_cast<float>(defaults.MinimumStep));
  EXPECT_EQ(policy.RefinementIterations, defaults.RefinementIterations);
}

TEST(RenderSettings, ParaViewDomainsQuoteTheLimits)
{
  using Limits = fs::FiberRenderSettings;
  const Limits defaults;
  const std::string representation =
    ReadFile(FIBERSURFACES_SOURCE_DIR "/Plugin/FiberSurfaceRepresentation.xml");
  ASSERT_FALSE(representation.empty());
  const std::string segment = PropertyElement(representation, "FiberSegmentSize");
  EXPECT_EQ(Attribute(segment, "min"), Limits::MinimumSegmentSize);
  EXPECT_EQ(Attribute(segment, "max"), Limits::MaximumSegmentSize);
  EXPECT_EQ(Attribute(segment, "default_values"), defaults.SegmentSize);
  const std::string macrocells = PropertyElement(representation, "FiberMacrocellSize");
  EXPECT_EQ(Attribute(macrocells, "min"), 1.0);
  EXPECT_EQ(Attribute(macrocells, "max"), Limits::MaximumMacrocellSize);
  EXPECT_EQ(Attribute(macrocells, "default_values"), defaults.MacrocellSize);
  EXPECT_EQ(Attribute(PropertyElement(representation, "FiberInterpolation"), "default_values"),
    static_cast<int>(defaults.Interpolation));
  EXPECT_EQ(Attribute(PropertyElement(representation, "FiberBackend"), "default_values"),
    static_cast<int>(defaults.Backend));
  EXPECT_EQ(Attribute(PropertyElement(representation, "FiberGuaranteedHits"), "default_values"),
    defaults.GuaranteedHits ? 1 : 0);
  const std::string frameTime = PropertyElement(representation, "FiberInteractiveFrameTime");
  EXPECT_EQ(Attribute(frameTime, "min"), 0.0);
  EXPECT_EQ(Attribute(frameTime, "max"), Limits::MaximumInteractiveFrameTime);
  EXPECT_EQ(Attribute(frameTime, "default_values"), defaults.InteractiveFrameTime);

  // The Fiber Macrocell Grid filter shows the renderer's cells: the same limit and default.
  const std::string filters = ReadFile(FIBERSURFACES_SOURCE_DIR "/Plugin/FiberSurfaces.xml");
  const std::string grid = PropertyElement(filters, "MacrocellSize");
  EXPECT_EQ(Attribute(grid, "max"), Limits::MaximumMacrocellSize);
  EXPECT_EQ(Attribute(grid, "default_values"), defaults.MacrocellSize);
}
