// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberPolygonSet.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>
#include <sstream>

using fibersurfaces::Point2;

struct vtkFiberPolygonSet::vtkInternals
{
  struct Polygon
  {
    std::vector<Point2> Vertices;
    bool Closed = true;
    double Color[4] = { 1.0, 1.0, 1.0, 1.0 };
  };
  std::vector<Polygon> Polygons;
};

vtkStandardNewMacro(vtkFiberPolygonSet);

vtkFiberPolygonSet::vtkFiberPolygonSet()
  : Internals(new vtkInternals)
{}

vtkFiberPolygonSet::~vtkFiberPolygonSet()
{
  delete this->Internals;
}

bool vtkFiberPolygonSet::CheckIndex(int polygon, const char* caller) const
{
  if (polygon < 0 || polygon >= this->GetNumberOfPolygons())
  {
    vtkErrorMacro(<< caller << ": polygon index " << polygon << " is out of range [0, "
                  << this->GetNumberOfPolygons() << ").");
    return false;
  }
  return true;
}

void vtkFiberPolygonSet::GetDefaultColor(int polygon, double rgba[4])
{
  static const double palette[NumberOfDefaultColors][4] = { { 0.25, 0.55, 0.90, 1.0 },
    { 0.90, 0.45, 0.20, 1.0 }, { 0.35, 0.75, 0.35, 1.0 }, { 0.80, 0.30, 0.70, 1.0 } };
  const int entry =
    ((polygon % NumberOfDefaultColors) + NumberOfDefaultColors) % NumberOfDefaultColors;
  std::copy(palette[entry], palette[entry] + 4, rgba);
}

int vtkFiberPolygonSet::AddPolygon(const double* xy, int count, bool closed)
{
  double rgba[4];
  vtkFiberPolygonSet::GetDefaultColor(this->GetNumberOfPolygons(), rgba);
  return this->AddPolygon(xy, count, closed, rgba);
}

int vtkFiberPolygonSet::AddPolygon(const double* xy, int count, bool closed, const double rgba[4])
{
  vtkInternals::Polygon polygon;
  for (int i = 0; i < count && xy; ++i)
  {
    polygon.Vertices.push_back({ xy[2 * i], xy[2 * i + 1] });
  }
  polygon.Closed = closed;
  for (int c = 0; c < 4; ++c)
  {
    polygon.Color[c] = rgba[c];
  }
  this->Internals->Polygons.push_back(polygon);
  this->Modified();
  return this->GetNumberOfPolygons() - 1;
}

void vtkFiberPolygonSet::RemovePolygon(int polygon)
{
  if (this->CheckIndex(polygon, "RemovePolygon"))
  {
    this->Internals->Polygons.erase(this->Internals->Polygons.begin() + polygon);
    this->Modified();
  }
}

void vtkFiberPolygonSet::RemoveAllPolygons()
{
  if (!this->Internals->Polygons.empty())
  {
    this->Internals->Polygons.clear();
    this->Modified();
  }
}

int vtkFiberPolygonSet::GetNumberOfPolygons() const
{
  return static_cast<int>(this->Internals->Polygons.size());
}

int vtkFiberPolygonSet::GetNumberOfVertices(int polygon) const
{
  return this->CheckIndex(polygon, "GetNumberOfVertices")
    ? static_cast<int>(this->Internals->Polygons[polygon].Vertices.size())
    : 0;
}

void vtkFiberPolygonSet::GetVertex(int polygon, int vertex, double xy[2]) const
{
  if (!this->CheckIndex(polygon, "GetVertex"))
  {
    return;
  }
  const auto& verts = this->Internals->Polygons[polygon].Vertices;
  if (vertex < 0 || vertex >= static_cast<int>(verts.size()))
  {
    vtkErrorMacro(<< "GetVertex: vertex index " << vertex << " out of range.");
    return;
  }
  xy[0] = verts[vertex][0];
  xy[1] = verts[vertex][1];
}

void vtkFiberPolygonSet::SetVertex(int polygon, int vertex, double v1, double v2)
{
  if (!this->CheckIndex(polygon, "SetVertex"))
  {
    return;
  }
  auto& verts = this->Internals->Polygons[polygon].Vertices;
  if (vertex < 0 || vertex >= static_cast<int>(verts.size()))
  {
    vtkErrorMacro(<< "SetVertex: vertex index " << vertex << " out of range.");
    return;
  }
  if (verts[vertex][0] != v1 || verts[vertex][1] != v2)
  {
    verts[vertex] = { v1, v2 };
    this->Modified();
  }
}

void vtkFiberPolygonSet::InsertVertex(int polygon, int vertex, double v1, double v2)
{
  if (!this->CheckIndex(polygon, "InsertVertex"))
  {
    return;
  }
  auto& verts = this->Internals->Polygons[polygon].Vertices;
  if (vertex < 0 || vertex > static_cast<int>(verts.size()))
  {
    vtkErrorMacro(<< "InsertVertex: vertex index " << vertex << " out of range.");
    return;
  }
  verts.insert(verts.begin() + vertex, Point2{ v1, v2 });
  this->Modified();
}

void vtkFiberPolygonSet::RemoveVertex(int polygon, int vertex)
{
  if (!this->CheckIndex(polygon, "RemoveVertex"))
  {
    return;
  }
  auto& verts = this->Internals->Polygons[polygon].Vertices;
  if (vertex < 0 || vertex >= static_cast<int>(verts.size()))
  {
    vtkErrorMacro(<< "RemoveVertex: vertex index " << vertex << " out of range.");
    return;
  }
  verts.erase(verts.begin() + vertex);
  this->Modified();
}

void vtkFiberPolygonSet::ScalePolygon(int polygon, double factor)
{
  if (!this->CheckIndex(polygon, "ScalePolygon"))
  {
    return;
  }
  auto& verts = this->Internals->Polygons[polygon].Vertices;
  if (verts.empty())
  {
    return;
  }
  double centre[2] = { 0.0, 0.0 };
  for (const auto& v : verts)
  {
    centre[0] += v[0] / verts.size();
    centre[1] += v[1] / verts.size();
  }
  for (auto& v : verts)
  {
    v = { centre[0] + factor * (v[0] - centre[0]), centre[1] + factor * (v[1] - centre[1]) };
  }
  this->Modified();
}

void vtkFiberPolygonSet::TranslatePolygon(int polygon, double d1, double d2)
{
  if (!this->CheckIndex(polygon, "TranslatePolygon"))
  {
    return;
  }
  for (auto& v : this->Internals->Polygons[polygon].Vertices)
  {
    v = { v[0] + d1, v[1] + d2 };
  }
  this->Modified();
}

void vtkFiberPolygonSet::SetClosed(int polygon, bool closed)
{
  if (this->CheckIndex(polygon, "SetClosed") && this->Internals->Polygons[polygon].Closed != closed)
  {
    this->Internals->Polygons[polygon].Closed = closed;
    this->Modified();
  }
}

bool vtkFiberPolygonSet::GetClosed(int polygon) const
{
  return this->CheckIndex(polygon, "GetClosed") && this->Internals->Polygons[polygon].Closed;
}

void vtkFiberPolygonSet::SetColor(int polygon, double r, double g, double b, double a)
{
  if (!this->CheckIndex(polygon, "SetColor"))
  {
    return;
  }
  double* color = this->Internals->Polygons[polygon].Color;
  const double rgba[4] = { r, g, b, a };
  bool changed = false;
  for (int c = 0; c < 4; ++c)
  {
    changed = changed || color[c] != rgba[c];
    color[c] = rgba[c];
  }
  if (changed)
  {
    this->Modified();
  }
}

void vtkFiberPolygonSet::GetColor(int polygon, double rgba[4]) const
{
  if (this->CheckIndex(polygon, "GetColor"))
  {
    for (int c = 0; c < 4; ++c)
    {
      rgba[c] = this->Internals->Polygons[polygon].Color[c];
    }
  }
}

std::string vtkFiberPolygonSet::CheckTriplets(const double* triplets, std::size_t count)
{
  std::ostringstream why;
  if (count % 3 != 0)
  {
    why << "FiberPolygons holds " << count << " numbers, which are not (polygon index, value1, "
        << "value2) triplets: the count must be a multiple of 3.";
    return why.str();
  }
  if (count > 0 && !triplets)
  {
    return "FiberPolygons: no values were given.";
  }
  for (std::size_t i = 0; i < count; i += 3)
  {
    const double index = triplets[i];
    const std::size_t vertex = i / 3;
    if (!(index >= 0.0) || index != std::floor(index) || index > 1e6)
    {
      why << "FiberPolygons: vertex " << vertex << " has polygon index " << index
          << "; an index is a whole number from 0 to 1e6.";
      return why.str();
    }
    if (i > 0 && index < triplets[i - 3])
    {
      why << "FiberPolygons: vertex " << vertex << " has polygon index " << index
          << ", smaller than the index " << triplets[i - 3]
          << " before it: the indices must not go down (list each polygon's vertices together, "
          << "polygons in order).";
      return why.str();
    }
    if (!std::isfinite(triplets[i + 1]) || !std::isfinite(triplets[i + 2]))
    {
      why << "FiberPolygons: vertex " << vertex << " (polygon " << index << ") is ("
          << triplets[i + 1] << ", " << triplets[i + 2] << "); values must be finite.";
      return why.str();
    }
  }
  return std::string();
}

bool vtkFiberPolygonSet::SetFromTriplets(const double* triplets, int count)
{
  if (count < 0 || count % 3 != 0 || (count > 0 && !triplets))
  {
    vtkErrorMacro(<< "SetFromTriplets: expected (polygon index, value1, value2) triplets, got "
                  << count << " numbers.");
    return false;
  }
  std::vector<vtkInternals::Polygon> polygons;
  int previous = -1;
  for (int i = 0; i < count; i += 3)
  {
    const double index = triplets[i];
    if (!(index >= 0.0) || index != std::floor(index) || index > 1e6 || index < previous)
    {
      vtkErrorMacro(<< "SetFromTriplets: polygon index " << index << " at triplet " << i / 3
                    << " must be a non-negative whole number, not smaller than the one before.");
      return false;
    }
    const int polygon = static_cast<int>(index);
    if (polygon != previous)
    {
      vtkInternals::Polygon p;
      if (polygon < this->GetNumberOfPolygons())
      {
        p.Closed = this->Internals->Polygons[polygon].Closed;
        std::copy(this->Internals->Polygons[polygon].Color,
          this->Internals->Polygons[polygon].Color + 4, p.Color);
      }
      polygons.push_back(p);
      previous = polygon;
    }
    polygons.back().Vertices.push_back({ triplets[i + 1], triplets[i + 2] });
  }
  this->Internals->Polygons = polygons;
  this->Modified();
  return true;
}

bool vtkFiberPolygonSet::SetFromProperties(const std::vector<double>& triplets,
  const std::vector<double>& colors, const std::vector<int>& closed, std::string* error,
  std::vector<std::string>* warnings)
{
  const std::string refused = CheckTriplets(triplets.data(), triplets.size());
  if (error)
  {
    *error = refused;
  }
  if (!refused.empty())
  {
    return false;
  }
  auto warn = [warnings](const std::string& text) {
    if (warnings)
    {
      warnings->push_back(text);
    }
  };
  std::vector<vtkInternals::Polygon> polygons;
  int previous = -1;
  std::vector<int> missing;
  for (std::size_t i = 0; i < triplets.size(); i += 3)
  {
    const int index = static_cast<int>(triplets[i]);
    if (index != previous)
    {
      for (int gap = previous + 1; gap < index; ++gap)
      {
        missing.push_back(gap);
      }
      polygons.emplace_back();
      previous = index;
    }
    polygons.back().Vertices.push_back({ triplets[i + 1], triplets[i + 2] });
  }
  if (!missing.empty())
  {
    std::ostringstream text;
    text << "FiberPolygons has no vertex with polygon index " << missing.front();
    if (missing.size() > 1)
    {
      text << " (nor " << missing.size() - 1 << " more)";
    }
    text << "; the polygons are numbered in order, so FiberPolygonColors and FiberPolygonClosed "
         << "entries go to the polygons that have vertices.";
    warn(text.str());
  }
  const std::size_t count = polygons.size();
  if (colors.size() % 4 != 0)
  {
    warn("FiberPolygonColors holds " + std::to_string(colors.size()) +
      " numbers, not RGBA (4 per polygon); the last " + std::to_string(colors.size() % 4) +
      " are ignored.");
  }
  const std::size_t colorCount = colors.size() / 4;
  if (!colors.empty() && colorCount != count)
  {
    warn("FiberPolygonColors holds " + std::to_string(colorCount) + " colour" +
      (colorCount == 1 ? "" : "s") + " for " + std::to_string(count) + " polygon" +
      (count == 1 ? "" : "s") +
      (colorCount < count ? "; the others use default colours." : "; the extra ones are unused."));
  }
  if (!closed.empty() && closed.size() != count)
  {
    warn("FiberPolygonClosed holds " + std::to_string(closed.size()) + " flag" +
      (closed.size() == 1 ? "" : "s") + " for " + std::to_string(count) + " polygon" +
      (count == 1 ? "" : "s") +
      (closed.size() < count ? "; the others are closed." : "; the extra ones are unused."));
  }
  for (std::size_t c = 0; c < 4 * std::min(colorCount, count); ++c)
  {
    if (!(colors[c] >= 0.0 && colors[c] <= 1.0))
    {
      warn("FiberPolygonColors: colour " + std::to_string(c / 4) + " has the component " +
        std::to_string(colors[c]) + "; components lie in [0, 1] (it is clamped when drawn).");
      break;
    }
  }
  for (std::size_t p = 0; p < count; ++p)
  {
    if (p < colorCount)
    {
      std::copy(colors.begin() + 4 * p, colors.begin() + 4 * p + 4, polygons[p].Color);
    }
    else
    {
      vtkFiberPolygonSet::GetDefaultColor(static_cast<int>(p), polygons[p].Color);
    }
    polygons[p].Closed = p < closed.size() ? closed[p] != 0 : true;
  }
  this->Internals->Polygons = polygons;
  this->Modified();
  return true;
}

void vtkFiberPolygonSet::GetProperties(
  std::vector<double>& triplets, std::vector<double>& colors, std::vector<int>& closed) const
{
  triplets = this->GetTriplets();
  colors.clear();
  closed.clear();
  for (const auto& polygon : this->Internals->Polygons)
  {
    colors.insert(colors.end(), polygon.Color, polygon.Color + 4);
    closed.push_back(polygon.Closed ? 1 : 0);
  }
}

std::vector<double> vtkFiberPolygonSet::GetTriplets() const
{
  std::vector<double> triplets;
  for (std::size_t p = 0; p < this->Internals->Polygons.size(); ++p)
  {
    for (const auto& v : this->Internals->Polygons[p].Vertices)
    {
      triplets.insert(triplets.end(), { static_cast<double>(p), v[0], v[1] });
    }
  }
  return triplets;
}

const std::vector<Point2>& vtkFiberPolygonSet::GetVertices(int polygon) const
{
  static const std::vector<Point2> empty;
  return this->CheckIndex(polygon, "GetVertices") ? this->Internals->Polygons[polygon].Vertices
                                                  : empty;
}

std::vector<Point2> vtkFiberPolygonSet::GetCleanVertices(int polygon) const
{
  std::vector<Point2> clean;
  for (const auto& v : this->GetVertices(polygon))
  {
    if (clean.empty() || clean.back() != v)
    {
      clean.push_back(v);
    }
  }
  if (clean.size() > 1 && this->GetClosed(polygon) && clean.front() == clean.back())
  {
    clean.pop_back();
  }
  return clean;
}

bool vtkFiberPolygonSet::IsValid(int polygon, std::string* reason) const
{
  auto fail = [reason](const std::string& why) {
    if (reason)
    {
      *reason = why;
    }
    return false;
  };
  if (polygon < 0 || polygon >= this->GetNumberOfPolygons())
  {
    return fail("no such polygon");
  }
  for (const auto& v : this->GetVertices(polygon))
  {
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
    {
      return fail("a vertex is NaN or infinite");
    }
  }
  const std::vector<Point2> clean = this->GetCleanVertices(polygon);
  if (!this->GetClosed(polygon))
  {
    return clean.size() >= 2 ? true : fail("an open polyline needs at least 2 distinct vertices");
  }
  if (clean.size() < 3)
  {
    return fail("a closed polygon needs at least 3 distinct vertices");
  }
  // Zero area means every vertex lies on one line: no inside, so no surface. The tolerance is
  // relative to the bounding box so that it works for any data units.
  double lo[2] = { clean[0][0], clean[0][1] };
  double hi[2] = { lo[0], lo[1] };
  for (const auto& v : clean)
  {
    for (int c = 0; c < 2; ++c)
    {
      lo[c] = std::min(lo[c], v[c]);
      hi[c] = std::max(hi[c], v[c]);
    }
  }
  const double w = hi[0] - lo[0];
  const double h = hi[1] - lo[1];
  bool collinear = true;
  for (std::size_t i = 2; i < clean.size() && collinear; ++i)
  {
    // Orientation in box-relative units: scale-free and safe for huge values.
    const Point2 a = { (clean[0][0] - lo[0]) / (w > 0 ? w : 1),
      (clean[0][1] - lo[1]) / (h > 0 ? h : 1) };
    const Point2 b = { (clean[1][0] - lo[0]) / (w > 0 ? w : 1),
      (clean[1][1] - lo[1]) / (h > 0 ? h : 1) };
    const Point2 c = { (clean[i][0] - lo[0]) / (w > 0 ? w : 1),
      (clean[i][1] - lo[1]) / (h > 0 ? h : 1) };
    collinear = std::abs(fibersurfaces::Orient(a, b, c)) <= 1e-12;
  }
  if (!(w > 0.0) || !(h > 0.0) || collinear)
  {
    return fail("a closed polygon has zero area (all vertices on one line)");
  }
  return true;
}

namespace
{
/// Does the segment [a, b] meet the closed box [lo, hi]? (Liang-Barsky clipping.)
bool SegmentMeetsBox(const Point2& a, const Point2& b, const double lo[2], const double hi[2])
{
  double t0 = 0.0, t1 = 1.0;
  for (int c = 0; c < 2; ++c)
  {
    const double d = b[c] - a[c];
    if (d == 0.0)
    {
      if (a[c] < lo[c] || a[c] > hi[c])
      {
        return false;
      }
      continue;
    }
    double tEnter = (lo[c] - a[c]) / d, tLeave = (hi[c] - a[c]) / d;
    if (tEnter > tLeave)
    {
      std::swap(tEnter, tLeave);
    }
    t0 = std::max(t0, tEnter);
    t1 = std::min(t1, tLeave);
    if (t0 > t1)
    {
      return false;
    }
  }
  return true;
}
}

bool vtkFiberPolygonSet::BoundaryMeetsBox(
  int polygon, const double range1[2], const double range2[2]) const
{
  const std::vector<Point2> verts = this->GetCleanVertices(polygon);
  const double lo[2] = { range1[0], range2[0] }, hi[2] = { range1[1], range2[1] };
  if (verts.size() == 1)
  {
    return SegmentMeetsBox(verts[0], verts[0], lo, hi);
  }
  const std::size_t n = verts.size();
  for (std::size_t s = 0; s < fibersurfaces::SegmentCount(n, this->GetClosed(polygon)); ++s)
  {
    if (SegmentMeetsBox(verts[s], verts[(s + 1) % n], lo, hi))
    {
      return true;
    }
  }
  return false;
}

std::string vtkFiberPolygonSet::DescribeMissedRanges(int polygon, const double range1[2],
  const double range2[2], const std::string& name1, const std::string& name2) const
{
  if (this->BoundaryMeetsBox(polygon, range1, range2))
  {
    return std::string();
  }
  const bool encloses = this->GetClosed(polygon) &&
    fibersurfaces::IsInside(this->GetCleanVertices(polygon), { range1[0], range2[0] });
  std::ostringstream text;
  text << (encloses ? "encloses the fields' whole ranges"
                    : "lies entirely outside the fields' ranges")
       << " (" << name1 << " in [" << range1[0] << ", " << range1[1] << "], " << name2 << " in ["
       << range2[0] << ", " << range2[1] << "])";
  return text.str();
}

bool vtkFiberPolygonSet::IsSelfIntersecting(int polygon) const
{
  const std::vector<Point2> verts = this->GetCleanVertices(polygon);
  const bool closed = this->GetClosed(polygon);
  const std::size_t n = verts.size();
  const std::size_t segments = fibersurfaces::SegmentCount(n, closed);
  for (std::size_t i = 0; i < segments; ++i)
  {
    for (std::size_t j = i + 2; j < segments; ++j)
    {
      if (closed && i == 0 && j == segments - 1)
      {
        continue; // adjacent through the closing vertex
      }
      if (fibersurfaces::SegmentsProperlyCross(
            verts[i], verts[(i + 1) % n], verts[j], verts[(j + 1) % n]))
      {
        return true;
      }
    }
  }
  return false;
}

bool vtkFiberPolygonSet::ReadFromString(const std::string& text, std::string* error)
{
  std::vector<vtkInternals::Polygon> polygons;
  std::istringstream lines(text);
  std::string line;
  int lineNumber = 0;
  auto fail = [&](const std::string& why) {
    if (error)
    {
      *error = "line " + std::to_string(lineNumber) + ": " + why;
    }
    return false;
  };
  while (std::getline(lines, line))
  {
    ++lineNumber;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#')
    {
      continue;
    }
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "polygon")
    {
      vtkInternals::Polygon p;
      std::string kind;
      words >> kind;
      if (kind != "closed" && kind != "open")
      {
        return fail("expected 'closed' or 'open' after 'polygon'");
      }
      p.Closed = kind == "closed";
      for (double& c : p.Color)
      {
        if (!(words >> c))
        {
          return fail("expected four colour components (r g b a)");
        }
      }
      polygons.push_back(p);
      continue;
    }
    if (polygons.empty())
    {
      return fail("a vertex before the first 'polygon' line");
    }
    std::istringstream numbers(line);
    Point2 v;
    std::string rest;
    if (!(numbers >> v[0] >> v[1]) || (numbers >> rest))
    {
      return fail("expected a vertex as two numbers");
    }
    polygons.back().Vertices.push_back(v);
  }
  this->Internals->Polygons = polygons;
  this->Modified();
  return true;
}

std::string vtkFiberPolygonSet::WriteToString() const
{
  std::ostringstream out;
  out.precision(17);
  for (const auto& p : this->Internals->Polygons)
  {
    out << "polygon " << (p.Closed ? "closed" : "open");
    for (double c : p.Color)
    {
      out << ' ' << c;
    }
    out << '\n';
    for (const auto& v : p.Vertices)
    {
      out << v[0] << ' ' << v[1] << '\n';
    }
  }
  return out.str();
}

void vtkFiberPolygonSet::DeepCopy(vtkFiberPolygonSet* other)
{
  if (other && other != this)
  {
    this->Internals->Polygons = other->Internals->Polygons;
    this->Modified();
  }
}

void vtkFiberPolygonSet::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPolygons: " << this->GetNumberOfPolygons() << "\n";
  for (int p = 0; p < this->GetNumberOfPolygons(); ++p)
  {
    const auto& polygon = this->Internals->Polygons[p];
    os << indent.GetNextIndent() << "Polygon " << p << ": " << polygon.Vertices.size()
       << " vertices, " << (polygon.Closed ? "closed" : "open") << ", rgba (" << polygon.Color[0]
       << ", " << polygon.Color[1] << ", " << polygon.Color[2] << ", " << polygon.Color[3] << ")"
       << (this->IsValid(p) ? "" : " [invalid]") << "\n";
  }
}
