// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberPolygonEditorItem.h"

#include "FiberRangeGeometry.h"
#include "vtkFiberPolygonSet.h"

#include "vtkAxis.h"
#include "vtkBrush.h"
#include "vtkChartXY.h"
#include "vtkContext2D.h"
#include "vtkContextDevice2D.h"
#include "vtkContextKeyEvent.h"
#include "vtkContextMouseEvent.h"
#include "vtkContextScene.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"
#include "vtkRenderWindowInteractor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

namespace
{
/// Scene pixels, as a range-space point: FiberRangeGeometry.h's distance and even-odd inside
/// test (the renderer's rule) apply to it.
using ScenePoint = fibersurfaces::Point2;

// Pieces per edge on a log axis: a straight edge in data units is a curve there.
constexpr int LogAxisPiecesPerEdge = 24;

/// A polygon's outline in scene pixels: Points[k] -> Points[k + 1] lies on edge EdgeOf[k]
/// (edge e runs from vertex e to vertex e + 1, the last one of a closed polygon back to 0).
struct ScenePath
{
  std::vector<ScenePoint> Points;
  std::vector<int> EdgeOf;
  bool Closed = false;
};

/**
 * Fills a closed outline with the even-odd rule, as trapezoids. The context device's
 * DrawPolygon is a triangle fan, right only for convex polygons; control polygons are often
 * concave or self-intersecting. Between consecutive "event" heights (vertices and edge
 * crossings) no two edges cross, so the edges that span a slab, sorted by x, pair up into
 * the slab's inside spans.
 */
void FillEvenOdd(vtkContext2D* painter, const std::vector<ScenePoint>& outline)
{
  const std::size_t n = outline.size();
  if (n < 3)
  {
    return;
  }
  std::vector<double> heights;
  heights.reserve(n);
  for (const auto& p : outline)
  {
    heights.push_back(p[1]);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const ScenePoint& a = outline[i];
    const ScenePoint& b = outline[(i + 1) % n];
    for (std::size_t j = i + 2; j < n; ++j)
    {
      if (i == 0 && j == n - 1)
      {
        continue; // adjacent through the closing edge
      }
      const ScenePoint& c = outline[j];
      const ScenePoint& d = outline[(j + 1) % n];
      const double denominator = (b[0] - a[0]) * (d[1] - c[1]) - (b[1] - a[1]) * (d[0] - c[0]);
      if (denominator == 0.0)
      {
        continue;
      }
      const double s =
        ((c[0] - a[0]) * (d[1] - c[1]) - (c[1] - a[1]) * (d[0] - c[0])) / denominator;
      const double t =
        ((c[0] - a[0]) * (b[1] - a[1]) - (c[1] - a[1]) * (b[0] - a[0])) / denominator;
      if (s > 0.0 && s < 1.0 && t > 0.0 && t < 1.0)
      {
        heights.push_back(a[1] + s * (b[1] - a[1]));
      }
    }
  }
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());

  std::vector<std::array<double, 3>> spans; // x at the slab's bottom, middle, top
  for (std::size_t h = 0; h + 1 < heights.size(); ++h)
  {
    const double y0 = heights[h], y1 = heights[h + 1];
    if (y1 - y0 < 1e-6)
    {
      continue;
    }
    const double ym = 0.5 * (y0 + y1);
    spans.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
      const ScenePoint& a = outline[i];
      const ScenePoint& b = outline[(i + 1) % n];
      if ((a[1] > ym) == (b[1] > ym))
      {
        continue;
      }
      auto xAt = [&](double y) { return a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]); };
      spans.push_back({ xAt(y0), xAt(ym), xAt(y1) });
    }
    std::sort(spans.begin(), spans.end(),
      [](const std::array<double, 3>& l, const std::array<double, 3>& r) { return l[1] < r[1]; });
    for (std::size_t k = 0; k + 1 < spans.size(); k += 2)
    {
      const auto& l = spans[k];
      const auto& r = spans[k + 1];
      painter->DrawQuad(static_cast<float>(l[0]), static_cast<float>(y0), static_cast<float>(r[0]),
        static_cast<float>(y0), static_cast<float>(r[2]), static_cast<float>(y1),
        static_cast<float>(l[2]), static_cast<float>(y1));
    }
  }
}

/// Scene coordinate along one axis, or NaN.
double AxisToScene(vtkAxis* axis, int component, double value)
{
  const double lo = axis->GetMinimum(), hi = axis->GetMaximum();
  if (!(hi != lo) || !std::isfinite(lo) || !std::isfinite(hi))
  {
    return std::nan("");
  }
  double u = value;
  if (axis->GetLogScaleActive())
  {
    u = value > 0.0 ? std::log10(value) : std::nan("");
  }
  const double p1 = axis->GetPoint1()[component], p2 = axis->GetPoint2()[component];
  return p1 + (u - lo) / (hi - lo) * (p2 - p1);
}

double SceneToAxis(vtkAxis* axis, int component, double scene)
{
  const double lo = axis->GetMinimum(), hi = axis->GetMaximum();
  const double p1 = axis->GetPoint1()[component], p2 = axis->GetPoint2()[component];
  if (!(p2 != p1) || !(hi != lo))
  {
    return std::nan("");
  }
  const double u = lo + (scene - p1) / (p2 - p1) * (hi - lo);
  return axis->GetLogScaleActive() ? std::pow(10.0, u) : u;
}
} // namespace

struct vtkFiberPolygonEditorItem::Pick
{
  int Polygon = -1;
  int Vertex = -1;                  // a vertex within VertexTolerance
  int Edge = -1;                    // else an edge within EdgeTolerance
  bool Inside = false;              // else inside a closed polygon
  ScenePoint EdgePoint{ 0.0, 0.0 }; // closest point on Edge
};

struct vtkFiberPolygonEditorItem::DragState
{
  enum Mode
  {
    None,
    Vertex,
    Polygon
  };
  Mode What = None;
  int PolygonIndex = -1;
  int VertexIndex = -1;
  ScenePoint Press{ 0.0, 0.0 };
  std::vector<ScenePoint> StartScene; // every vertex of the polygon at the press
};

vtkStandardNewMacro(vtkFiberPolygonEditorItem);

vtkFiberPolygonEditorItem::vtkFiberPolygonEditorItem()
  : Polygons(vtkSmartPointer<vtkFiberPolygonSet>::New())
  , Drag(new DragState)
{}

vtkFiberPolygonEditorItem::~vtkFiberPolygonEditorItem()
{
  delete this->Drag;
}

void vtkFiberPolygonEditorItem::SetPolygons(vtkFiberPolygonSet* polygons)
{
  vtkFiberPolygonSet* next = polygons;
  vtkSmartPointer<vtkFiberPolygonSet> empty;
  if (!next)
  {
    empty = vtkSmartPointer<vtkFiberPolygonSet>::New();
    next = empty;
  }
  if (next == this->Polygons)
  {
    return;
  }
  this->Polygons = next;
  this->Drag->What = DragState::None;
  if (this->SelectedPolygon >= this->Polygons->GetNumberOfPolygons())
  {
    this->SelectionChanged(-1, -1);
  }
  this->Modified();
  this->PolygonsChanged();
}

vtkFiberPolygonSet* vtkFiberPolygonEditorItem::GetPolygons()
{
  return this->Polygons;
}

void vtkFiberPolygonEditorItem::SetChart(vtkChartXY* chart)
{
  if (this->Chart != chart)
  {
    this->Chart = chart;
    this->Modified();
  }
}

vtkChartXY* vtkFiberPolygonEditorItem::GetChart()
{
  return this->Chart;
}

void vtkFiberPolygonEditorItem::PolygonsChanged()
{
  this->InvokeEvent(PolygonsModifiedEvent, this->Polygons.GetPointer());
  if (this->Scene)
  {
    this->Scene->SetDirty(true);
  }
}

void vtkFiberPolygonEditorItem::SelectionChanged(int polygon, int vertex)
{
  if (polygon == this->SelectedPolygon && vertex == this->SelectedVertex)
  {
    return;
  }
  this->SelectedPolygon = polygon;
  this->SelectedVertex = polygon >= 0 ? vertex : -1;
  this->InvokeEvent(vtkCommand::SelectionChangedEvent);
  if (this->Scene)
  {
    this->Scene->SetDirty(true);
  }
}

void vtkFiberPolygonEditorItem::SetSelection(int polygon, int vertex)
{
  if (polygon >= this->Polygons->GetNumberOfPolygons() || polygon < -1)
  {
    vtkWarningMacro(<< "SetSelection: no polygon " << polygon << " (there are "
                    << this->Polygons->GetNumberOfPolygons() << "); selection cleared.");
    polygon = -1;
  }
  if (polygon >= 0 && (vertex < -1 || vertex >= this->Polygons->GetNumberOfVertices(polygon)))
  {
    vtkWarningMacro(<< "SetSelection: polygon " << polygon << " has no vertex " << vertex
                    << "; the polygon is selected as a whole.");
    vertex = -1;
  }
  this->SelectionChanged(polygon, vertex);
}

//------------------------------------------------------------------------------
// Editing API

int vtkFiberPolygonEditorItem::AddPolygon(
  const double* xy, int count, bool closed, const double rgba[4])
{
  if (!xy || count < (closed ? 3 : 2))
  {
    vtkWarningMacro(<< "AddPolygon: "
                    << (closed ? "a closed polygon needs at least 3"
                               : "an open polyline needs at least 2")
                    << " vertices, got " << (xy ? count : 0) << "; nothing added.");
    return -1;
  }
  for (int i = 0; i < 2 * count; ++i)
  {
    if (!std::isfinite(xy[i]))
    {
      vtkWarningMacro(<< "AddPolygon: vertex " << i / 2 << " is not finite; nothing added.");
      return -1;
    }
  }
  double color[4];
  vtkFiberPolygonSet::GetDefaultColor(this->Polygons->GetNumberOfPolygons(), color);
  const int added = this->Polygons->AddPolygon(xy, count, closed, rgba ? rgba : color);
  this->PolygonsChanged();
  return added;
}

void vtkFiberPolygonEditorItem::RemovePolygon(int polygon)
{
  if (polygon < 0 || polygon >= this->Polygons->GetNumberOfPolygons())
  {
    vtkWarningMacro(<< "RemovePolygon: no polygon " << polygon << " (there are "
                    << this->Polygons->GetNumberOfPolygons() << ").");
    return;
  }
  this->Drag->What = DragState::None;
  this->Polygons->RemovePolygon(polygon);
  if (this->SelectedPolygon == polygon)
  {
    this->SelectionChanged(-1, -1);
  }
  else if (this->SelectedPolygon > polygon)
  {
    this->SelectionChanged(this->SelectedPolygon - 1, this->SelectedVertex);
  }
  this->PolygonsChanged();
}

void vtkFiberPolygonEditorItem::RemoveAllPolygons()
{
  this->Drag->What = DragState::None;
  this->SelectionChanged(-1, -1);
  if (this->Polygons->GetNumberOfPolygons() > 0)
  {
    this->Polygons->RemoveAllPolygons();
    this->PolygonsChanged();
  }
}

void vtkFiberPolygonEditorItem::SetPolygonClosed(int polygon, bool closed)
{
  if (polygon < 0 || polygon >= this->Polygons->GetNumberOfPolygons())
  {
    vtkWarningMacro(<< "SetPolygonClosed: no polygon " << polygon << ".");
    return;
  }
  if (this->Polygons->GetClosed(polygon) == closed)
  {
    return;
  }
  const int count = this->Polygons->GetNumberOfVertices(polygon);
  if (closed && count < 3)
  {
    vtkWarningMacro(<< "SetPolygonClosed: polygon " << polygon << " has " << count
                    << " vertices; a closed polygon needs at least 3. It stays open.");
    return;
  }
  this->Polygons->SetClosed(polygon, closed);
  this->PolygonsChanged();
}

bool vtkFiberPolygonEditorItem::GetPolygonClosed(int polygon)
{
  if (polygon < 0 || polygon >= this->Polygons->GetNumberOfPolygons())
  {
    vtkWarningMacro(<< "GetPolygonClosed: no polygon " << polygon << ".");
    return false;
  }
  return this->Polygons->GetClosed(polygon);
}

void vtkFiberPolygonEditorItem::TogglePolygonClosed(int polygon)
{
  if (polygon < 0 || polygon >= this->Polygons->GetNumberOfPolygons())
  {
    vtkWarningMacro(<< "TogglePolygonClosed: no polygon " << polygon << ".");
    return;
  }
  this->SetPolygonClosed(polygon, !this->Polygons->GetClosed(polygon));
}

void vtkFiberPolygonEditorItem::SetPolygonColor(int polygon, double r, double g, double b, double a)
{
  if (polygon < 0 || polygon >= this->Polygons->GetNumberOfPolygons())
  {
    vtkWarningMacro(<< "SetPolygonColor: no polygon " << polygon << ".");
    return;
  }
  double old[4];
  this->Polygons->GetColor(polygon, old);
  if (old[0] == r && old[1] == g && old[2] == b && old[3] == a)
  {
    return;
  }
  this->Polygons->SetColor(polygon, r, g, b, a);
  this->PolygonsChanged();
}

void vtkFiberPolygonEditorItem::ScalePolygon(int polygon, double factor)
{
  if (polygon < 0 || polygon >= this->Polygons->GetNumberOfPolygons())
  {
    vtkWarningMacro(<< "ScalePolygon: no polygon " << polygon << ".");
    return;
  }
  if (!(factor > 0.0) || !std::isfinite(factor))
  {
    vtkWarningMacro(<< "ScalePolygon: the factor must be positive and finite, not " << factor
                    << ".");
    return;
  }
  this->Polygons->ScalePolygon(polygon, factor);
  this->PolygonsChanged();
}

bool vtkFiberPolygonEditorItem::RemoveVertexChecked(int polygon, int vertex)
{
  const int count = this->Polygons->GetNumberOfVertices(polygon);
  const bool closed = this->Polygons->GetClosed(polygon);
  const int minimum = closed ? 3 : 2;
  if (count <= minimum)
  {
    vtkWarningMacro(<< "Polygon " << polygon << " keeps its " << count << " vertices: "
                    << (closed ? "a closed polygon needs at least 3"
                               : "an open polyline needs at least 2")
                    << ". Remove the whole polygon instead (RemovePolygon).");
    return false;
  }
  this->Drag->What = DragState::None;
  this->Polygons->RemoveVertex(polygon, vertex);
  this->SelectionChanged(polygon, -1);
  this->PolygonsChanged();
  return true;
}

//------------------------------------------------------------------------------
// Properties

bool vtkFiberPolygonEditorItem::SetFromFiberPolygonProperties(const std::vector<double>& triplets,
  const std::vector<double>& colors, const std::vector<int>& closed)
{
  // The one codec of the three properties (vtkFiberPolygonSet::SetFromProperties), so that
  // the editor reads a list exactly as the representation draws it.
  vtkNew<vtkFiberPolygonSet> next;
  std::string error;
  std::vector<std::string> notes;
  if (!next->SetFromProperties(triplets, colors, closed, &error, &notes))
  {
    vtkWarningMacro(<< error << " The polygons are unchanged.");
    return false;
  }
  for (const std::string& note : notes)
  {
    vtkWarningMacro(<< note);
  }
  const int count = next->GetNumberOfPolygons();
  for (int p = 0; p < count; ++p)
  {
    std::string reason;
    if (next->GetNumberOfVertices(p) > 0 && !next->IsValid(p, &reason))
    {
      vtkWarningMacro(<< "Polygon " << p << " will not give a surface: " << reason);
    }
  }

  // Unchanged input fires nothing, so that a widget syncing both ways does not loop.
  std::vector<double> oldTriplets, oldColors, newTriplets, newColors;
  std::vector<int> oldClosed, newClosed;
  this->Polygons->GetProperties(oldTriplets, oldColors, oldClosed);
  next->GetProperties(newTriplets, newColors, newClosed);
  if (oldTriplets == newTriplets && oldColors == newColors && oldClosed == newClosed)
  {
    return true;
  }

  this->Drag->What = DragState::None;
  this->Polygons->DeepCopy(next);
  if (this->SelectedPolygon >= count)
  {
    this->SelectionChanged(-1, -1);
  }
  else if (this->SelectedPolygon >= 0 &&
    this->SelectedVertex >= this->Polygons->GetNumberOfVertices(this->SelectedPolygon))
  {
    this->SelectionChanged(this->SelectedPolygon, -1);
  }
  this->PolygonsChanged();
  return true;
}

void vtkFiberPolygonEditorItem::GetFiberPolygonProperties(
  std::vector<double>& triplets, std::vector<double>& colors, std::vector<int>& closed)
{
  this->Polygons->GetProperties(triplets, colors, closed);
}

bool vtkFiberPolygonEditorItem::SetFromFiberPolygonProperties(
  vtkDoubleArray* triplets, vtkDoubleArray* colors, vtkIntArray* closed)
{
  std::vector<double> t, c;
  std::vector<int> k;
  if (triplets)
  {
    t.assign(triplets->GetPointer(0), triplets->GetPointer(0) + triplets->GetNumberOfValues());
  }
  if (colors)
  {
    c.assign(colors->GetPointer(0), colors->GetPointer(0) + colors->GetNumberOfValues());
  }
  if (closed)
  {
    k.assign(closed->GetPointer(0), closed->GetPointer(0) + closed->GetNumberOfValues());
  }
  return this->SetFromFiberPolygonProperties(t, c, k);
}

void vtkFiberPolygonEditorItem::GetFiberPolygonProperties(
  vtkDoubleArray* triplets, vtkDoubleArray* colors, vtkIntArray* closed)
{
  std::vector<double> t, c;
  std::vector<int> k;
  this->GetFiberPolygonProperties(t, c, k);
  if (triplets)
  {
    triplets->SetNumberOfComponents(1);
    triplets->SetNumberOfValues(static_cast<vtkIdType>(t.size()));
    std::copy(t.begin(), t.end(), triplets->GetPointer(0));
  }
  if (colors)
  {
    colors->SetNumberOfComponents(1);
    colors->SetNumberOfValues(static_cast<vtkIdType>(c.size()));
    std::copy(c.begin(), c.end(), colors->GetPointer(0));
  }
  if (closed)
  {
    closed->SetNumberOfComponents(1);
    closed->SetNumberOfValues(static_cast<vtkIdType>(k.size()));
    std::copy(k.begin(), k.end(), closed->GetPointer(0));
  }
}

//------------------------------------------------------------------------------
// Geometry

bool vtkFiberPolygonEditorItem::DataToScene(const double data[2], double scene[2])
{
  if (!this->Chart)
  {
    return false;
  }
  scene[0] = AxisToScene(this->Chart->GetAxis(vtkAxis::BOTTOM), 0, data[0]);
  scene[1] = AxisToScene(this->Chart->GetAxis(vtkAxis::LEFT), 1, data[1]);
  return std::isfinite(scene[0]) && std::isfinite(scene[1]);
}

bool vtkFiberPolygonEditorItem::SceneToData(const double scene[2], double data[2])
{
  if (!this->Chart)
  {
    return false;
  }
  data[0] = SceneToAxis(this->Chart->GetAxis(vtkAxis::BOTTOM), 0, scene[0]);
  data[1] = SceneToAxis(this->Chart->GetAxis(vtkAxis::LEFT), 1, scene[1]);
  return std::isfinite(data[0]) && std::isfinite(data[1]);
}

bool vtkFiberPolygonEditorItem::PlotRectangle(double rect[4])
{
  if (!this->Chart)
  {
    return false;
  }
  vtkAxis* x = this->Chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* y = this->Chart->GetAxis(vtkAxis::LEFT);
  rect[0] = std::min(x->GetPoint1()[0], x->GetPoint2()[0]);
  rect[1] = std::min(y->GetPoint1()[1], y->GetPoint2()[1]);
  rect[2] = std::max(x->GetPoint1()[0], x->GetPoint2()[0]);
  rect[3] = std::max(y->GetPoint1()[1], y->GetPoint2()[1]);
  return rect[2] > rect[0] && rect[3] > rect[1];
}

namespace
{
/// The outline of `polygon` in scene pixels; false when a vertex cannot be mapped.
template <typename Mapper>
bool BuildScenePath(
  vtkFiberPolygonSet* polygons, int polygon, bool logAxes, Mapper&& toScene, ScenePath& path)
{
  const auto& vertices = polygons->GetVertices(polygon);
  const int n = static_cast<int>(vertices.size());
  path.Points.clear();
  path.EdgeOf.clear();
  path.Closed = polygons->GetClosed(polygon) && n >= 3;
  if (n == 0)
  {
    return true;
  }
  const int edges = path.Closed ? n : n - 1;
  const int pieces = logAxes ? LogAxisPiecesPerEdge : 1;
  double scene[2];
  if (!toScene(vertices[0].data(), scene))
  {
    return false;
  }
  path.Points.push_back({ scene[0], scene[1] });
  for (int e = 0; e < edges; ++e)
  {
    const auto& a = vertices[e];
    const auto& b = vertices[(e + 1) % n];
    for (int k = 1; k <= pieces; ++k)
    {
      const double t = static_cast<double>(k) / pieces;
      const double data[2] = { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]) };
      if (!toScene(data, scene))
      {
        return false;
      }
      path.Points.push_back({ scene[0], scene[1] });
      path.EdgeOf.push_back(e);
    }
  }
  return true;
}
} // namespace

vtkFiberPolygonEditorItem::Pick vtkFiberPolygonEditorItem::PickAt(double x, double y)
{
  Pick pick;
  const int count = this->Polygons->GetNumberOfPolygons();
  if (!this->Chart || count == 0)
  {
    return pick;
  }
  const bool logAxes = this->Chart->GetAxis(vtkAxis::BOTTOM)->GetLogScaleActive() ||
    this->Chart->GetAxis(vtkAxis::LEFT)->GetLogScaleActive();
  auto toScene = [this](const double* d, double* s) { return this->DataToScene(d, s); };

  // The selected polygon first (it is drawn on top), then from the last drawn down.
  std::vector<int> order;
  if (this->SelectedPolygon >= 0 && this->SelectedPolygon < count)
  {
    order.push_back(this->SelectedPolygon);
  }
  for (int p = count - 1; p >= 0; --p)
  {
    if (p != this->SelectedPolygon)
    {
      order.push_back(p);
    }
  }

  const ScenePoint at{ x, y };
  std::vector<ScenePath> paths(count);
  std::vector<bool> mapped(count, false);
  double bestVertex = this->VertexTolerance;
  for (int p : order)
  {
    mapped[p] = BuildScenePath(this->Polygons, p, logAxes, toScene, paths[p]);
    if (!mapped[p])
    {
      continue;
    }
    const auto& vertices = this->Polygons->GetVertices(p);
    for (int v = 0; v < static_cast<int>(vertices.size()); ++v)
    {
      double s[2];
      if (this->DataToScene(vertices[v].data(), s))
      {
        const double d = std::hypot(s[0] - x, s[1] - y);
        if (d <= bestVertex && (pick.Vertex < 0 || d < bestVertex))
        {
          bestVertex = d;
          pick.Polygon = p;
          pick.Vertex = v;
        }
      }
    }
  }
  if (pick.Vertex >= 0)
  {
    return pick;
  }

  double bestEdge = this->EdgeTolerance;
  for (int p : order)
  {
    if (!mapped[p])
    {
      continue;
    }
    const ScenePath& path = paths[p];
    for (std::size_t k = 0; k + 1 < path.Points.size(); ++k)
    {
      // Scene pixels are a 2D space like range space: the range geometry's own rules.
      const ScenePoint closest =
        fibersurfaces::ClosestPointOnSegment(at, path.Points[k], path.Points[k + 1]);
      const double d =
        std::sqrt(fibersurfaces::SegmentDistanceSquared(at, path.Points[k], path.Points[k + 1]));
      if (d <= bestEdge && (pick.Edge < 0 || d < bestEdge))
      {
        bestEdge = d;
        pick.Polygon = p;
        pick.Edge = path.EdgeOf[k];
        pick.EdgePoint = closest;
      }
    }
  }
  if (pick.Edge >= 0)
  {
    return pick;
  }

  for (int p : order)
  {
    if (mapped[p] && paths[p].Closed && fibersurfaces::IsInside(paths[p].Points, at))
    {
      pick.Polygon = p;
      pick.Inside = true;
      return pick;
    }
  }
  return pick;
}

//------------------------------------------------------------------------------
// Painting

bool vtkFiberPolygonEditorItem::Paint(vtkContext2D* painter)
{
  double rect[4];
  if (!this->Visible || !this->PlotRectangle(rect))
  {
    return true;
  }
  const int count = this->Polygons->GetNumberOfPolygons();
  const bool logAxes = this->Chart->GetAxis(vtkAxis::BOTTOM)->GetLogScaleActive() ||
    this->Chart->GetAxis(vtkAxis::LEFT)->GetLogScaleActive();
  auto toScene = [this](const double* d, double* s) { return this->DataToScene(d, s); };

  // Clip to the plot area, as the chart clips its plots: zoomed in, polygons must not paint
  // over the axes.
  int clip[4] = { vtkContext2D::FloatToInt(static_cast<float>(rect[0])),
    vtkContext2D::FloatToInt(static_cast<float>(rect[1])),
    vtkContext2D::FloatToInt(static_cast<float>(rect[2] - rect[0])),
    vtkContext2D::FloatToInt(static_cast<float>(rect[3] - rect[1])) };
  painter->GetDevice()->SetClipping(clip);
  painter->GetDevice()->EnableClipping(true);

  std::vector<int> order;
  for (int p = 0; p < count; ++p)
  {
    if (p != this->SelectedPolygon)
    {
      order.push_back(p);
    }
  }
  if (this->SelectedPolygon >= 0 && this->SelectedPolygon < count)
  {
    order.push_back(this->SelectedPolygon);
  }

  ScenePath path;
  std::vector<float> line;
  for (int p : order)
  {
    if (!BuildScenePath(this->Polygons, p, logAxes, toScene, path) || path.Points.empty())
    {
      continue; // e.g. a value <= 0 on a log axis
    }
    const bool selected = p == this->SelectedPolygon;
    double rgba[4];
    this->Polygons->GetColor(p, rgba);

    if (path.Closed)
    {
      std::vector<ScenePoint> outline(path.Points.begin(), path.Points.end() - 1);
      painter->GetPen()->SetLineType(vtkPen::NO_PEN);
      // The selected polygon's fill is a little stronger.
      const double alpha = std::min(1.0, rgba[3] * this->FillOpacity * (selected ? 1.4 : 1.0));
      painter->GetBrush()->SetColorF(rgba[0], rgba[1], rgba[2], alpha);
      FillEvenOdd(painter, outline);
    }

    line.clear();
    for (const auto& s : path.Points)
    {
      line.push_back(static_cast<float>(s[0]));
      line.push_back(static_cast<float>(s[1]));
    }
    const int points = static_cast<int>(path.Points.size());
    painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
    if (selected)
    {
      // A dark halo under the outline marks the selection on light and dark bins alike.
      painter->GetPen()->SetColorF(0.0, 0.0, 0.0, 0.7);
      painter->GetPen()->SetWidth(this->SelectedLineWidth + 3.f);
      painter->DrawPoly(line.data(), points);
    }
    painter->GetPen()->SetColorF(rgba[0], rgba[1], rgba[2], 1.0);
    painter->GetPen()->SetWidth(selected ? this->SelectedLineWidth : this->LineWidth);
    painter->DrawPoly(line.data(), points);

    // Vertex handles: small squares; the selected polygon's are larger and white, its
    // selected vertex filled with the polygon colour.
    const auto& vertices = this->Polygons->GetVertices(p);
    painter->GetPen()->SetWidth(1.f);
    painter->GetPen()->SetColorF(0.0, 0.0, 0.0, 1.0);
    for (int v = 0; v < static_cast<int>(vertices.size()); ++v)
    {
      double s[2];
      if (!this->DataToScene(vertices[v].data(), s))
      {
        continue;
      }
      const float half = selected ? 4.5f : 3.f;
      if (selected && v != this->SelectedVertex)
      {
        painter->GetBrush()->SetColorF(1.0, 1.0, 1.0, 1.0);
      }
      else
      {
        painter->GetBrush()->SetColorF(rgba[0], rgba[1], rgba[2], 1.0);
      }
      const float h = selected && v == this->SelectedVertex ? half + 1.5f : half;
      painter->DrawRect(
        static_cast<float>(s[0]) - h, static_cast<float>(s[1]) - h, 2.f * h, 2.f * h);
    }
  }
  painter->GetDevice()->EnableClipping(false);
  return true;
}

//------------------------------------------------------------------------------
// Events

bool vtkFiberPolygonEditorItem::Hit(const vtkContextMouseEvent& mouse)
{
  double rect[4];
  if (!this->Interactive || !this->Visible || !this->PlotRectangle(rect))
  {
    return false;
  }
  const vtkVector2f pos = mouse.GetPos();
  return pos.GetX() >= rect[0] && pos.GetX() <= rect[2] && pos.GetY() >= rect[1] &&
    pos.GetY() <= rect[3];
}

bool vtkFiberPolygonEditorItem::MouseButtonPressEvent(const vtkContextMouseEvent& mouse)
{
  if (!this->Interactive || (mouse.GetModifiers() & vtkContextMouseEvent::SHIFT_MODIFIER))
  {
    return false; // Shift + drag pans the chart
  }
  const double x = mouse.GetPos().GetX(), y = mouse.GetPos().GetY();
  const Pick pick = this->PickAt(x, y);
  if (mouse.GetButton() == vtkContextMouseEvent::LEFT_BUTTON)
  {
    if (pick.Polygon < 0)
    {
      this->SelectionChanged(-1, -1);
      return false; // empty space: the chart pans
    }
    this->SelectionChanged(pick.Polygon, pick.Vertex);
    DragState& drag = *this->Drag;
    drag.What = pick.Vertex >= 0 ? DragState::Vertex : DragState::Polygon;
    drag.PolygonIndex = pick.Polygon;
    drag.VertexIndex = pick.Vertex;
    drag.Press = { x, y };
    drag.StartScene.clear();
    for (const auto& v : this->Polygons->GetVertices(pick.Polygon))
    {
      double s[2] = { 0.0, 0.0 };
      this->DataToScene(v.data(), s); // mappable: the pick found it on screen
      drag.StartScene.push_back({ s[0], s[1] });
    }
    this->InvokeEvent(vtkCommand::StartInteractionEvent);
    return true;
  }
  if (mouse.GetButton() == vtkContextMouseEvent::RIGHT_BUTTON && pick.Vertex >= 0)
  {
    this->SelectionChanged(pick.Polygon, pick.Vertex);
    this->RemoveVertexChecked(pick.Polygon, pick.Vertex);
    return true;
  }
  return false;
}

bool vtkFiberPolygonEditorItem::MouseMoveEvent(const vtkContextMouseEvent& mouse)
{
  DragState& drag = *this->Drag;
  if (drag.What == DragState::None || mouse.GetButton() != vtkContextMouseEvent::LEFT_BUTTON)
  {
    return false;
  }
  if (drag.PolygonIndex >= this->Polygons->GetNumberOfPolygons() ||
    static_cast<int>(drag.StartScene.size()) !=
      this->Polygons->GetNumberOfVertices(drag.PolygonIndex))
  {
    drag.What = DragState::None; // the polygons changed under the drag
    return false;
  }
  const double dx = mouse.GetPos().GetX() - drag.Press[0];
  const double dy = mouse.GetPos().GetY() - drag.Press[1];
  // Vertices follow the cursor on screen (from where they were at the press, so that no
  // error accumulates); on a log axis that is a multiplicative move in data units.
  const int first = drag.What == DragState::Vertex ? drag.VertexIndex : 0;
  const int last = drag.What == DragState::Vertex ? drag.VertexIndex + 1
                                                  : static_cast<int>(drag.StartScene.size());
  bool changed = false;
  for (int v = first; v < last; ++v)
  {
    const double scene[2] = { drag.StartScene[v][0] + dx, drag.StartScene[v][1] + dy };
    double data[2];
    if (this->SceneToData(scene, data))
    {
      double old[2];
      this->Polygons->GetVertex(drag.PolygonIndex, v, old);
      if (old[0] != data[0] || old[1] != data[1])
      {
        this->Polygons->SetVertex(drag.PolygonIndex, v, data[0], data[1]);
        changed = true;
      }
    }
  }
  if (changed)
  {
    this->PolygonsChanged();
  }
  return true;
}

bool vtkFiberPolygonEditorItem::MouseButtonReleaseEvent(const vtkContextMouseEvent&)
{
  if (this->Drag->What == DragState::None)
  {
    return false;
  }
  this->Drag->What = DragState::None;
  this->InvokeEvent(vtkCommand::EndInteractionEvent);
  return true;
}

bool vtkFiberPolygonEditorItem::MouseDoubleClickEvent(const vtkContextMouseEvent& mouse)
{
  if (!this->Interactive || mouse.GetButton() != vtkContextMouseEvent::LEFT_BUTTON)
  {
    return false;
  }
  const Pick pick = this->PickAt(mouse.GetPos().GetX(), mouse.GetPos().GetY());
  if (pick.Vertex >= 0)
  {
    return true; // on a vertex: nothing to insert
  }
  if (pick.Edge < 0)
  {
    return false;
  }
  double data[2];
  const double scene[2] = { pick.EdgePoint[0], pick.EdgePoint[1] };
  if (!this->SceneToData(scene, data))
  {
    return false;
  }
  this->Drag->What = DragState::None;
  const int inserted = pick.Edge + 1; // == count for a closed polygon's closing edge: appended
  this->Polygons->InsertVertex(pick.Polygon, inserted, data[0], data[1]);
  this->SelectionChanged(pick.Polygon, inserted);
  this->PolygonsChanged();
  return true;
}

bool vtkFiberPolygonEditorItem::MouseWheelEvent(const vtkContextMouseEvent& mouse, int delta)
{
  if (!this->Interactive || !(mouse.GetModifiers() & vtkContextMouseEvent::CONTROL_MODIFIER))
  {
    return false; // the chart zooms
  }
  const Pick pick = this->PickAt(mouse.GetPos().GetX(), mouse.GetPos().GetY());
  const int polygon = pick.Polygon >= 0 ? pick.Polygon : this->SelectedPolygon;
  if (polygon < 0 || polygon >= this->Polygons->GetNumberOfPolygons() || delta == 0)
  {
    return false;
  }
  this->ScalePolygon(polygon, std::pow(this->ScaleStep, delta));
  return true;
}

bool vtkFiberPolygonEditorItem::KeyPressEvent(const vtkContextKeyEvent& key)
{
  const char code = key.GetKeyCode();
  std::string symbol;
  if (key.GetInteractor() && key.GetInteractor()->GetKeySym())
  {
    symbol = key.GetInteractor()->GetKeySym();
  }
  const int polygon = this->SelectedPolygon;
  const bool haveSelection =
    this->Interactive && polygon >= 0 && polygon < this->Polygons->GetNumberOfPolygons();
  if (haveSelection)
  {
    if (symbol == "Delete" || symbol == "BackSpace" || code == 127 || code == 8)
    {
      if (this->SelectedVertex >= 0)
      {
        this->RemoveVertexChecked(polygon, this->SelectedVertex);
      }
      return true;
    }
    if (code == '+' || code == '=' || symbol == "plus" || symbol == "KP_Add")
    {
      this->ScalePolygon(polygon, this->ScaleStep);
      return true;
    }
    if (code == '-' || symbol == "minus" || symbol == "KP_Subtract")
    {
      this->ScalePolygon(polygon, 1.0 / this->ScaleStep);
      return true;
    }
    if (code == 'c' || code == 'C')
    {
      this->TogglePolygonClosed(polygon);
      return true;
    }
  }
  // The scene hands keys to the picked item only; let the chart see the rest (e.g. 'r').
  vtkAbstractContextItem* parent = this->GetParent();
  return parent ? parent->KeyPressEvent(key) : false;
}

void vtkFiberPolygonEditorItem::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Polygons: " << this->Polygons->GetNumberOfPolygons() << "\n";
  this->Polygons->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Chart: " << this->Chart.GetPointer() << "\n";
  os << indent << "SelectedPolygon: " << this->SelectedPolygon << "\n";
  os << indent << "SelectedVertex: " << this->SelectedVertex << "\n";
  os << indent << "VertexTolerance: " << this->VertexTolerance << "\n";
  os << indent << "EdgeTolerance: " << this->EdgeTolerance << "\n";
  os << indent << "ScaleStep: " << this->ScaleStep << "\n";
  os << indent << "LineWidth: " << this->LineWidth << "\n";
  os << indent << "SelectedLineWidth: " << this->SelectedLineWidth << "\n";
  os << indent << "FillOpacity: " << this->FillOpacity << "\n";
  os << indent << "Interactive: " << this->Interactive << "\n";
}
