// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberHistogramChart.h"

#include "vtkFiberPolygonEditorItem.h"
#include "vtkFiberPolygonSet.h"

#include "vtkAxis.h"
#include "vtkColorLegend.h"
#include "vtkColorTransferFunction.h"
#include "vtkContext2D.h"
#include "vtkContextKeyEvent.h"
#include "vtkContextMouseEvent.h"
#include "vtkCommand.h"
#include "vtkContextScene.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPlotHistogram2D.h"
#include "vtkPointData.h"
#include "vtkTextProperty.h"
#include "vtkTooltipItem.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
// Log axes: columns of the resampled image per linear bin, within these bounds.
constexpr int MinLogSamples = 256, MaxLogSamples = 4096;

void StyleAxis(vtkAxis* axis, const char* title)
{
  axis->SetTitle(title);
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetGridVisible(false);
  axis->GetTitleProperties()->SetFontSize(15);
  axis->GetTitleProperties()->SetBold(true);
  axis->GetLabelProperties()->SetFontSize(12);
}
} // namespace

vtkStandardNewMacro(vtkFiberHistogramChart);

vtkFiberHistogramChart::vtkFiberHistogramChart()
{
  this->SetAutoAxes(false);
  this->SetRenderEmpty(true);
  this->SetLayoutStrategy(vtkChart::AXES_TO_RECT);
  // A map before any histogram: vtkColorLegend complains about an empty one.
  this->Colors->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  this->Colors->AddRGBPoint(1.0, 0.06, 0.06, 0.09);
  this->SetTransferFunction(this->Colors);
  this->SetShowLegend(true);
  if (auto* legend = vtkColorLegend::SafeDownCast(this->GetLegend()))
  {
    legend->GetLabelProperties()->SetFontSize(11);
  }
  StyleAxis(this->GetAxis(vtkAxis::BOTTOM), "f1");
  StyleAxis(this->GetAxis(vtkAxis::LEFT), "f2");
  this->GetAxis(vtkAxis::BOTTOM)->SetRange(0.0, 1.0);
  this->GetAxis(vtkAxis::LEFT)->SetRange(0.0, 1.0);
  // Left button: the polygon editor, else (empty space, Shift) pan; middle: box zoom; the
  // right button belongs to the editor (delete a vertex), not to a selection box.
  this->SetActionToButton(vtkChart::PAN, vtkContextMouseEvent::LEFT_BUTTON);
  this->SetActionToButton(vtkChart::ZOOM, vtkContextMouseEvent::MIDDLE_BUTTON);
  this->SetActionToButton(vtkChart::SELECT, -1);

  this->LegendTitleProperties->SetFontSize(12);
  this->LegendTitleProperties->SetColor(0.0, 0.0, 0.0);
  this->LegendTitleProperties->SetJustificationToRight();
  this->LegendTitleProperties->SetVerticalJustificationToBottom();

  // The editor is a child of the chart: picked before it, and what it leaves (empty space,
  // Shift, plain wheel) bubbles up to the chart's pan and zoom. The tooltip stays on top.
  this->PolygonEditor->SetChart(this);
  this->AddItem(this->PolygonEditor);
  // A drag in the editor takes the mouse from the chart, which would leave the tooltip of
  // where the drag began on screen: hide it when a drag starts and ends.
  this->PolygonEditor->AddObserver(
    vtkCommand::StartInteractionEvent, this, &vtkFiberHistogramChart::HideTooltip);
  this->PolygonEditor->AddObserver(
    vtkCommand::EndInteractionEvent, this, &vtkFiberHistogramChart::HideTooltip);
  this->RemoveItem(this->Tooltip);
  this->AddItem(this->Tooltip);
  this->Histogram->SetVisible(false);
}

vtkFiberHistogramChart::~vtkFiberHistogramChart() = default;

void vtkFiberHistogramChart::HideTooltip()
{
  if (this->Tooltip && this->Tooltip->GetVisible())
  {
    this->Tooltip->SetVisible(false);
    if (this->Scene)
    {
      this->Scene->SetDirty(true);
    }
  }
}

vtkFiberPolygonEditorItem* vtkFiberHistogramChart::GetPolygonEditor()
{
  return this->PolygonEditor;
}

void vtkFiberHistogramChart::SetPolygons(vtkFiberPolygonSet* polygons)
{
  this->PolygonEditor->SetPolygons(polygons);
}

vtkFiberPolygonSet* vtkFiberHistogramChart::GetPolygons()
{
  return this->PolygonEditor->GetPolygons();
}

vtkTextProperty* vtkFiberHistogramChart::GetLegendTitleProperties()
{
  return this->LegendTitleProperties;
}

void vtkFiberHistogramChart::SetFieldNames(const std::string& name1, const std::string& name2)
{
  this->GetAxis(vtkAxis::BOTTOM)->SetTitle(name1.empty() ? "f1" : name1);
  this->GetAxis(vtkAxis::LEFT)->SetTitle(name2.empty() ? "f2" : name2);
  this->Modified();
}

void vtkFiberHistogramChart::SetHistogram(vtkImageData* histogram)
{
  this->Input = histogram;
  this->UpdateHistogramImage();
  this->ResetView();
  this->Modified();
}

vtkImageData* vtkFiberHistogramChart::GetHistogram()
{
  return this->Input;
}

void vtkFiberHistogramChart::SetCountScale(int scale)
{
  if (scale != LOG_COUNT && scale != LINEAR_COUNT)
  {
    vtkWarningMacro(<< "SetCountScale: " << scale << " is neither LOG_COUNT nor LINEAR_COUNT.");
    return;
  }
  if (scale != this->CountScale)
  {
    this->CountScale = scale;
    this->UpdateHistogramImage();
    this->Modified();
  }
}

void vtkFiberHistogramChart::SetLogAxis1(bool on)
{
  if (on != this->LogAxis1)
  {
    this->LogAxis1 = on;
    this->UpdateHistogramImage();
    this->ResetView();
    this->Modified();
  }
}

void vtkFiberHistogramChart::SetLogAxis2(bool on)
{
  if (on != this->LogAxis2)
  {
    this->LogAxis2 = on;
    this->UpdateHistogramImage();
    this->ResetView();
    this->Modified();
  }
}

bool vtkFiberHistogramChart::HistogramRanges(double ranges[2][2])
{
  if (!this->Input)
  {
    return false;
  }
  for (int c = 0; c < 2; ++c)
  {
    vtkDataArray* range =
      this->Input->GetFieldData()->GetArray(c == 0 ? "FiberRange1" : "FiberRange2");
    if (!range || range->GetNumberOfValues() < 2)
    {
      return false;
    }
    ranges[c][0] = range->GetComponent(0, 0);
    ranges[c][1] =
      range->GetNumberOfTuples() >= 2 ? range->GetComponent(1, 0) : range->GetComponent(0, 1);
    if (!std::isfinite(ranges[c][0]) || !std::isfinite(ranges[c][1]) ||
      !(ranges[c][1] > ranges[c][0]))
    {
      return false;
    }
  }
  return true;
}

void vtkFiberHistogramChart::UpdateHistogramImage()
{
  this->HaveHistogram = false;
  this->LogActive[0] = this->LogActive[1] = false;
  if (this->Input)
  {
    this->DrawnTime = this->Input->GetMTime();
  }
  int dims[3] = { 0, 0, 0 };
  if (this->Input)
  {
    this->Input->GetDimensions(dims);
  }
  vtkDataArray* counts = this->Input ? this->Input->GetPointData()->GetArray("Count") : nullptr;
  double ranges[2][2];
  if (!this->Input)
  {
    // No histogram yet is a normal state of an editor: no warning.
  }
  else if (!counts || dims[0] < 1 || dims[1] < 1 || dims[2] != 1 ||
    counts->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    vtkWarningMacro(<< "SetHistogram: expected vtkFiberJointHistogram's output (a 2D image with a "
                       "'Count' value per bin); got "
                    << dims[0] << " x " << dims[1] << " x " << dims[2] << " points"
                    << (counts ? "" : " and no 'Count' array")
                    << ". The chart shows no histogram.");
  }
  else if (!this->HistogramRanges(ranges))
  {
    vtkWarningMacro(<< "SetHistogram: the histogram has no valid FiberRange1/FiberRange2 field "
                       "data (binned ranges). The chart shows no histogram.");
  }
  else
  {
    this->HaveHistogram = true;
  }
  if (!this->HaveHistogram)
  {
    this->Histogram->SetVisible(false);
    this->Legend->SetVisible(false); // no counts to explain
    for (int c = 0; c < 2; ++c)
    {
      const bool wanted = c == 0 ? this->LogAxis1 : this->LogAxis2;
      this->GetAxis(c == 0 ? vtkAxis::BOTTOM : vtkAxis::LEFT)->SetLogScale(false);
      this->LogActive[c] = false;
      if (wanted)
      {
        vtkDebugMacro(<< "Log axis " << c + 1 << " waits for a histogram.");
      }
    }
    return;
  }

  const int bins[2] = { dims[0], dims[1] };
  const double widths[2] = { (ranges[0][1] - ranges[0][0]) / bins[0],
    (ranges[1][1] - ranges[1][0]) / bins[1] };
  int samples[2];
  double origin[2], spacing[2];
  for (int c = 0; c < 2; ++c)
  {
    const bool wanted = c == 0 ? this->LogAxis1 : this->LogAxis2;
    if (wanted && !(ranges[c][0] > 0.0))
    {
      vtkWarningMacro(<< "Log axis " << c + 1 << ": the histogram range [" << ranges[c][0] << ", "
                      << ranges[c][1] << "] is not positive; the axis stays linear.");
    }
    this->LogActive[c] = wanted && ranges[c][0] > 0.0;
    if (this->LogActive[c])
    {
      samples[c] = std::min(MaxLogSamples, std::max(MinLogSamples, 2 * bins[c]));
      origin[c] = std::log10(ranges[c][0]);
      spacing[c] = (std::log10(ranges[c][1]) - origin[c]) / samples[c];
    }
    else
    {
      // vtkPlotHistogram2D draws point (i, j) as the cell whose LOWER-LEFT corner it is, and
      // the joint histogram's points are the bin centres: start at the lower bin edge.
      samples[c] = bins[c];
      origin[c] = ranges[c][0];
      spacing[c] = widths[c];
    }
  }

  // Bin of each drawn column / row: the identity on a linear axis, the bin holding the
  // pixel's value on a log axis.
  std::vector<int> binOf[2];
  for (int c = 0; c < 2; ++c)
  {
    binOf[c].resize(samples[c]);
    for (int i = 0; i < samples[c]; ++i)
    {
      if (!this->LogActive[c])
      {
        binOf[c][i] = i;
        continue;
      }
      const double value = std::pow(10.0, origin[c] + (i + 0.5) * spacing[c]);
      const int bin = static_cast<int>(std::floor((value - ranges[c][0]) / widths[c]));
      binOf[c][i] = std::min(bins[c] - 1, std::max(0, bin));
    }
  }

  const bool logCount = this->CountScale == LOG_COUNT;
  vtkNew<vtkDoubleArray> values;
  values->SetName(logCount ? "LogCount" : "Count");
  values->SetNumberOfValues(static_cast<vtkIdType>(samples[0]) * samples[1]);
  double maximum = 0.0;
  for (int j = 0; j < samples[1]; ++j)
  {
    for (int i = 0; i < samples[0]; ++i)
    {
      const vtkIdType bin = static_cast<vtkIdType>(binOf[1][j]) * bins[0] + binOf[0][i];
      double count = counts->GetTuple1(bin);
      if (!std::isfinite(count) || count < 0.0)
      {
        count = 0.0;
      }
      const double value = logCount ? std::log10(1.0 + count) : count;
      maximum = std::max(maximum, value);
      values->SetValue(static_cast<vtkIdType>(j) * samples[0] + i, value);
    }
  }
  this->Drawn->Initialize();
  this->Drawn->SetDimensions(samples[0], samples[1], 1);
  this->Drawn->SetOrigin(origin[0], origin[1], 0.0);
  this->Drawn->SetSpacing(spacing[0], spacing[1], 1.0);
  this->Drawn->GetPointData()->SetScalars(values);
  this->Drawn->Modified();

  // White for empty bins through blue-grey to near black, so that the polygons' saturated
  // colours stand out. The top is rounded up so the legend's end label stays short.
  double top = 1.0;
  if (maximum > 0.0)
  {
    top = logCount ? std::ceil(maximum * 10.0 - 1e-9) / 10.0 : std::ceil(maximum - 1e-9);
  }
  this->Colors->RemoveAllPoints();
  this->Colors->SetColorSpaceToLab();
  this->Colors->AddRGBPoint(0.0, 1.0, 1.0, 1.0);
  this->Colors->AddRGBPoint(0.15 * top, 0.80, 0.82, 0.86);
  this->Colors->AddRGBPoint(0.55 * top, 0.42, 0.45, 0.52);
  this->Colors->AddRGBPoint(top, 0.06, 0.06, 0.09);
  this->Colors->Build();

  this->Histogram->SetInputData(this->Drawn);
  this->Histogram->SetVisible(true);
  this->Legend->SetVisible(this->GetShowLegend());
  for (int c = 0; c < 2; ++c)
  {
    double range[2];
    vtkAxis* axis = this->GetAxis(c == 0 ? vtkAxis::BOTTOM : vtkAxis::LEFT);
    axis->GetUnscaledRange(range);
    this->ApplyAxisScale(c, range);
  }
}

void vtkFiberHistogramChart::ApplyAxisScale(int c, double range[2])
{
  vtkAxis* axis = this->GetAxis(c == 0 ? vtkAxis::BOTTOM : vtkAxis::LEFT);
  if (this->LogActive[c] && !(range[0] > 0.0))
  {
    // A log axis cannot show values <= 0: keep the positive part (or the histogram range).
    double ranges[2][2];
    if (this->HistogramRanges(ranges))
    {
      range[0] = ranges[c][0];
      range[1] = std::max(range[1], ranges[c][1]);
    }
  }
  axis->SetLogScale(false);
  axis->SetUnscaledRange(range[0], range[1]);
  axis->SetLogScale(this->LogActive[c]);
  if (this->Scene)
  {
    axis->RecalculateTickSpacing(); // needs the scene; otherwise the first paint does it
  }
}

void vtkFiberHistogramChart::ResetView()
{
  double view[2][2] = { { 0.0, 1.0 }, { 0.0, 1.0 } };
  double ranges[2][2];
  bool haveRange = this->HaveHistogram && this->HistogramRanges(ranges);
  if (haveRange)
  {
    std::copy(ranges[0], ranges[0] + 2, view[0]);
    std::copy(ranges[1], ranges[1] + 2, view[1]);
  }
  bool first[2] = { !haveRange, !haveRange };
  vtkFiberPolygonSet* polygons = this->PolygonEditor->GetPolygons();
  for (int p = 0; p < polygons->GetNumberOfPolygons(); ++p)
  {
    for (const auto& v : polygons->GetVertices(p))
    {
      for (int c = 0; c < 2; ++c)
      {
        if (!std::isfinite(v[c]) || (this->LogActive[c] && !(v[c] > 0.0)))
        {
          continue;
        }
        view[c][0] = first[c] ? v[c] : std::min(view[c][0], v[c]);
        view[c][1] = first[c] ? v[c] : std::max(view[c][1], v[c]);
        first[c] = false;
      }
    }
  }
  for (int c = 0; c < 2; ++c)
  {
    if (this->LogActive[c])
    {
      const double lo = std::log10(view[c][0]), hi = std::log10(view[c][1]);
      const double margin = this->ViewMargin * std::max(hi - lo, 1e-6);
      view[c][0] = std::pow(10.0, lo - margin);
      view[c][1] = std::pow(10.0, hi + margin);
    }
    else
    {
      double width = view[c][1] - view[c][0];
      if (!(width > 0.0))
      {
        width = std::max(std::abs(view[c][0]), 1.0) * 1e-3;
        view[c][0] -= 0.5 * width;
        view[c][1] += 0.5 * width;
      }
      view[c][0] -= this->ViewMargin * width;
      view[c][1] += this->ViewMargin * width;
    }
    this->ApplyAxisScale(c, view[c]);
  }
  this->RecalculatePlotTransforms();
  if (this->Scene)
  {
    this->Scene->SetDirty(true);
  }
}

bool vtkFiberHistogramChart::ZoomAbout(double x, double y, double factor)
{
  if (!(factor > 0.0) || !std::isfinite(factor))
  {
    vtkWarningMacro(<< "ZoomAbout: the factor must be positive and finite, not " << factor << ".");
    return false;
  }
  const double at[2] = { x, y };
  vtkAxis* axes[2] = { this->GetAxis(vtkAxis::BOTTOM), this->GetAxis(vtkAxis::LEFT) };
  double next[2][2];
  for (int c = 0; c < 2; ++c)
  {
    const double lo = axes[c]->GetMinimum(), hi = axes[c]->GetMaximum();
    const double p1 = axes[c]->GetPoint1()[c], p2 = axes[c]->GetPoint2()[c];
    if (!(p2 != p1) || !(hi != lo))
    {
      return false;
    }
    // In the axis' own units (log10 of the value on a log axis), where the mapping is linear.
    const double u = lo + (at[c] - p1) / (p2 - p1) * (hi - lo);
    next[c][0] = u - (u - lo) / factor;
    next[c][1] = u + (hi - u) / factor;
    if (!std::isfinite(next[c][0]) || !std::isfinite(next[c][1]) || !(next[c][1] > next[c][0]))
    {
      return false;
    }
  }
  for (int c = 0; c < 2; ++c)
  {
    axes[c]->SetRange(next[c][0], next[c][1]);
    if (this->Scene)
    {
      axes[c]->RecalculateTickSpacing();
    }
  }
  this->RecalculatePlotTransforms();
  if (this->Scene)
  {
    this->Scene->SetDirty(true);
  }
  return true;
}

bool vtkFiberHistogramChart::MouseWheelEvent(const vtkContextMouseEvent& mouse, int delta)
{
  if (this->Tooltip)
  {
    this->Tooltip->SetVisible(false);
  }
  if (!this->GetZoomWithMouseWheel() || delta == 0)
  {
    return false;
  }
  if (this->ZoomAbout(
        mouse.GetPos().GetX(), mouse.GetPos().GetY(), std::pow(this->ZoomStep, delta)))
  {
    this->InvokeEvent(vtkCommand::InteractionEvent);
  }
  return true;
}

bool vtkFiberHistogramChart::KeyPressEvent(const vtkContextKeyEvent& key)
{
  // Not forwarded to the editor: the editor forwards the keys it does not use to here.
  if (key.GetKeyCode() == 'r' || key.GetKeyCode() == 'R')
  {
    this->ResetView();
    return true;
  }
  return false;
}

bool vtkFiberHistogramChart::Paint(vtkContext2D* painter)
{
  if (this->Scene)
  {
    const float w = static_cast<float>(this->Scene->GetSceneWidth());
    const float h = static_cast<float>(this->Scene->GetSceneHeight());
    const float* m = this->PlotMargins;
    this->SetSize(
      vtkRectf(m[0], m[1], std::max(10.f, w - m[0] - m[2]), std::max(10.f, h - m[1] - m[3])));
  }
  if (this->Input && this->Input->GetMTime() != this->DrawnTime)
  {
    this->UpdateHistogramImage(); // the histogram filter ran again
  }
  const bool painted = this->Superclass::Paint(painter);
  if (this->HaveHistogram && this->GetShowLegend() && this->Scene)
  {
    painter->ApplyTextProp(this->LegendTitleProperties);
    painter->DrawString(static_cast<float>(this->Scene->GetSceneWidth()) - 6.f,
      this->Point2[1] + 14.f, this->CountScale == LOG_COUNT ? "log10(1 + count)" : "count");
  }
  return painted;
}

void vtkFiberHistogramChart::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Histogram: " << this->Input.GetPointer()
     << (this->HaveHistogram ? "" : " (not shown)") << "\n";
  os << indent << "CountScale: " << (this->CountScale == LOG_COUNT ? "log10(1 + count)" : "count")
     << "\n";
  os << indent << "LogAxis1: " << this->LogAxis1 << (this->LogActive[0] ? " (active)" : "") << "\n";
  os << indent << "LogAxis2: " << this->LogAxis2 << (this->LogActive[1] ? " (active)" : "") << "\n";
  os << indent << "ZoomStep: " << this->ZoomStep << "\n";
  os << indent << "ViewMargin: " << this->ViewMargin << "\n";
  os << indent << "PlotMargins: " << this->PlotMargins[0] << " " << this->PlotMargins[1] << " "
     << this->PlotMargins[2] << " " << this->PlotMargins[3] << "\n";
  os << indent << "PolygonEditor:\n";
  this->PolygonEditor->PrintSelf(os, indent.GetNextIndent());
}
