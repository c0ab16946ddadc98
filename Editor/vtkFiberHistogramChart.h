// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberHistogramChart
 * @brief The fiber surface editor's chart: the joint histogram of two fields with the
 * control polygons over it.
 *
 * Feed it the output of vtkFiberJointHistogram (SetHistogram): an image of bin counts with
 * its points at the bin centres, arrays "Count" and "LogCount" (log10(1 + count)), field data
 * "FiberRange1"/"FiberRange2". The chart shows log10(1 + count) by default
 * (SetCountScaleToLinear for plain counts) through a grey colour map with a legend, with the
 * axes in data units titled with the field names. It owns a vtkFiberPolygonEditorItem
 * (GetPolygonEditor) that draws and edits the polygons in the same data units.
 *
 * View: the mouse wheel zooms about the cursor (ZoomStep per notch); a left drag on empty
 * space, or Shift + left drag anywhere, pans (vtkChartXY's pan); 'r' or ResetView() fits the
 * histogram's ranges and every polygon. Each axis may be logarithmic (SetLogAxis1/2) for a
 * field spanning decades: vtkAxis::SetLogScale alone would leave the histogram image at the
 * wrong place (vtkPlotHistogram2D draws its image linearly in the plot's coordinates, which
 * are log10 values on a log axis), so the chart resamples the histogram onto a grid uniform
 * in log10 of the value (each pixel shows the linear bin its value falls in). A log axis
 * needs a positive range; otherwise it stays linear with a warning.
 *
 * The layout is a fixed plot rectangle inside the scene (PlotMargins, pixels), leaving room
 * for the axis titles and, on the right, the colour legend and its title.
 */
#ifndef vtkFiberHistogramChart_h
#define vtkFiberHistogramChart_h

#include "FiberSurfacesEditorModule.h" // for export macro
#include "vtkChartHistogram2D.h"
#include "vtkNew.h"          // for vtkNew
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string> // for std::string

class vtkColorTransferFunction;
class vtkFiberPolygonEditorItem;
class vtkFiberPolygonSet;
class vtkImageData;
class vtkTextProperty;

class FIBERSURFACESEDITOR_EXPORT vtkFiberHistogramChart : public vtkChartHistogram2D
{
public:
  static vtkFiberHistogramChart* New();
  vtkTypeMacro(vtkFiberHistogramChart, vtkChartHistogram2D);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The joint histogram (vtkFiberJointHistogram's output; not copied). Null or a histogram
  /// without counts or ranges shows an empty chart, with a warning.
  void SetHistogram(vtkImageData* histogram);
  vtkImageData* GetHistogram();
  ///@}

  /// Colour the bins by log10(1 + count) (default) or by the count.
  enum CountScales
  {
    LOG_COUNT = 0,
    LINEAR_COUNT = 1
  };
  ///@{
  void SetCountScale(int scale);
  vtkGetMacro(CountScale, int);
  void SetCountScaleToLog() { this->SetCountScale(LOG_COUNT); }
  void SetCountScaleToLinear() { this->SetCountScale(LINEAR_COUNT); }
  ///@}

  ///@{
  /// Logarithmic value axes (default off): 1 = bottom (field 1), 2 = left (field 2).
  void SetLogAxis1(bool on);
  vtkGetMacro(LogAxis1, bool);
  void SetLogAxis2(bool on);
  vtkGetMacro(LogAxis2, bool);
  ///@}

  /// Axis titles: the two fields' names (default "f1", "f2").
  void SetFieldNames(const std::string& name1, const std::string& name2);

  /// The polygon editor drawn over the histogram (owned by the chart).
  vtkFiberPolygonEditorItem* GetPolygonEditor();
  /// Shorthand for GetPolygonEditor()->SetPolygons / GetPolygons (shared, not copied).
  void SetPolygons(vtkFiberPolygonSet* polygons);
  vtkFiberPolygonSet* GetPolygons();

  /// Fits the axes to the histogram's ranges and every polygon vertex, plus ViewMargin.
  void ResetView();

  /**
   * Zooms both axes by `factor` (> 1 zooms in) about the scene point (x, y): the data value
   * under it stays there. Returns false (no change) for a bad factor or a degenerate axis.
   */
  bool ZoomAbout(double x, double y, double factor);

  ///@{
  /// Zoom factor per wheel notch (default 1.25).
  vtkSetClampMacro(ZoomStep, double, 1.0001, 10.0);
  vtkGetMacro(ZoomStep, double);
  ///@}

  ///@{
  /// Fraction of each range added on both sides by ResetView (default 0.03).
  vtkSetClampMacro(ViewMargin, double, 0.0, 1.0);
  vtkGetMacro(ViewMargin, double);
  ///@}

  ///@{
  /// Plot rectangle margins in pixels: left, bottom, right, top (default 75, 60, 130, 45).
  vtkSetVector4Macro(PlotMargins, float);
  vtkGetVector4Macro(PlotMargins, float);
  ///@}

  /// The legend's title ("log10(1 + count)" or "count").
  vtkTextProperty* GetLegendTitleProperties();

  bool Paint(vtkContext2D* painter) override;
  bool MouseWheelEvent(const vtkContextMouseEvent& mouse, int delta) override;
  bool KeyPressEvent(const vtkContextKeyEvent& key) override;

protected:
  vtkFiberHistogramChart();
  ~vtkFiberHistogramChart() override;

  /// Hides the tooltip (at the start and end of an editor drag).
  void HideTooltip();

  /// Rebuilds the image the histogram plot draws, the colour map and the axes' scales.
  void UpdateHistogramImage();

private:
  vtkFiberHistogramChart(const vtkFiberHistogramChart&) = delete;
  void operator=(const vtkFiberHistogramChart&) = delete;

  bool HistogramRanges(double ranges[2][2]);
  void ApplyAxisScale(int axis, double range[2]);

  vtkSmartPointer<vtkImageData> Input;
  vtkNew<vtkImageData> Drawn;
  vtkNew<vtkColorTransferFunction> Colors;
  vtkNew<vtkFiberPolygonEditorItem> PolygonEditor;
  vtkNew<vtkTextProperty> LegendTitleProperties;
  vtkMTimeType DrawnTime = 0;
  int CountScale = LOG_COUNT;
  bool LogAxis1 = false;
  bool LogAxis2 = false;
  bool LogActive[2] = { false, false };
  double ZoomStep = 1.25;
  double ViewMargin = 0.03;
  float PlotMargins[4] = { 75.f, 60.f, 130.f, 45.f };
  bool HaveHistogram = false;
};

#endif
