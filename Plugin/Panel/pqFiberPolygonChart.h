// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class pqFiberPolygonChart
 * @brief The editable joint histogram chart of one Fiber Surface display, kept in step with
 * the display's polygon properties: what the "Fiber Polygons" panel and the "Fiber Histogram
 * View" both show.
 *
 * It lays out in a host widget a QVTKRenderWidget (object name "FiberHistogramView") with a
 * vtkContextView and a vtkFiberHistogramChart (with its vtkFiberPolygonEditorItem), two rows
 * of buttons (AddPolygon, RemovePolygon, PolygonColor, PolygonClosed, ResetView,
 * RefreshHistogram) and a status line ("Status"), and keeps both directions in step:
 * - an edit in the chart writes FiberPolygons, FiberPolygonColors and FiberPolygonClosed
 *   straight into the display proxy, updates it and renders its views (polygonsEdited
 *   follows, for the panel's changeAvailable);
 * - a change of the properties from elsewhere (Python, undo, a state file, the other chart:
 *   the panel and the view may both be open) reaches the chart through the properties'
 *   ModifiedEvent, coalesced into one update per event-loop turn.
 * The editor fires nothing for unchanged input, so the directions cannot loop.
 *
 * While FiberPolygons is empty the chart shows the representation's default polygon, as the
 * representation publishes it (read where the data is, through the data-server proxy
 * misc/FiberSurfacePublished), without writing it; the first edit makes it explicit.
 *
 * The histogram is computed on the server over the display's drawn arrays and moved to the
 * client (pqFiberJointHistogramFetcher), so the chart also works against a remote or MPI
 * server. It is recomputed when either array property or the input's data changes.
 */
#ifndef pqFiberPolygonChart_h
#define pqFiberPolygonChart_h

#include "QVTKRenderWidget.h" // for QVTKRenderWidget (an alias, not a class to declare)

#include <QObject>
#include <QString>

#include <memory> // for std::unique_ptr

class QWidget;
class vtkFiberHistogramChart;
class vtkImageData;
class vtkSMProxy;

class pqFiberPolygonChart : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  /// Lays the chart, the buttons and the status line out in `host` (a new QVBoxLayout).
  pqFiberPolygonChart(QWidget* host, QObject* parent = nullptr);
  ~pqFiberPolygonChart() override;

  QVTKRenderWidget* widget() const;
  vtkFiberHistogramChart* chart() const;
  /// The histogram last fetched from the server, or null.
  vtkImageData* histogram() const;

  ///@{
  /// The Fiber Surface display shown and edited (null: none; the chart is then empty).
  void setRepresentation(vtkSMProxy* representation);
  vtkSMProxy* representation() const;
  ///@}

  /// The status line: what the chart shows, or why it shows nothing.
  QString status() const;

  /// Shows or hides the Extract Mesh button (shown by default; the Fiber Histogram View,
  /// whose chart fills its frame, leaves it to the properties panel).
  void setExtractButtonVisible(bool visible);

public Q_SLOTS:
  /// Recomputes the histogram on the server now.
  void updateHistogram();
  /// Copies the three properties (or the published default polygon) into the chart now.
  void updateChartFromProperties();
  /// Fits the chart's axes to the histogram and the polygons.
  void resetView();
  /// Renders the chart at the next event-loop turn.
  void scheduleRender();
  /// Adds a triangle in the middle of the visible range.
  void addPolygon();
  /// Removes the selected polygon (or the last one).
  void removePolygon();
  /// Asks for the selected polygon's colour and opacity (QColorDialog).
  void choosePolygonColor();
  /// Opens / closes the selected polygon.
  void setPolygonClosed(bool closed);
  /// Adds an Extract Fiber Surface filter of the display's input with the arrays drawn and
  /// the polygons shown (pending Apply, as a filter from the Filters menu).
  void extractSurfaces();

Q_SIGNALS:
  /// The status line changed.
  void statusChanged(const QString& status);
  /// An edit in the chart was written into the display's properties.
  void polygonsEdited();
  /// The polygons (from either side) or the selection changed: the panel's buttons follow.
  void polygonsChanged();

protected:
  /// Renders the chart when its widget is resized.
  bool eventFilter(QObject* watched, QEvent* event) override;

private Q_SLOTS:
  void scheduleHistogramUpdate();
  void schedulePropertiesToChart();
  void onPolygonsModified();
  /// An editor drag starts / ends: interactive frames while it lasts, a still one after.
  void onDragStarted();
  void onDragEnded();
  void renderNow();

private:
  Q_DISABLE_COPY(pqFiberPolygonChart)

  void pushPropertiesFromChart();
  void setStatus(const QString& status);
  void updateButtons();

  class pqInternals;
  std::unique_ptr<pqInternals> Internals;
};

#endif
