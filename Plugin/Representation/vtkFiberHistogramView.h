// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberHistogramView
 * @brief The server-manager side of the "Fiber Histogram View": a view with nothing to render
 * on the servers.
 *
 * The view's chart (the joint histogram of the active Fiber Surface display with its
 * polygons, edited with the mouse) lives in the client's Qt widget (pqFiberHistogramView,
 * in the GUI part of the plugin); the histogram it shows is computed where the data is and
 * fetched, as the properties panel's. This class only gives the view proxy a vtkPVView to
 * stand on, so that the view takes a place in ParaView's layouts and state files like any
 * other view. It holds no representations of its own.
 */
#ifndef vtkFiberHistogramView_h
#define vtkFiberHistogramView_h

#include "FiberSurfacesRepresentationModule.h" // for export macro
#include "vtkPVView.h"

class FIBERSURFACESREPRESENTATION_EXPORT vtkFiberHistogramView : public vtkPVView
{
public:
  static vtkFiberHistogramView* New();
  vtkTypeMacro(vtkFiberHistogramView, vtkPVView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Nothing to render here: the chart renders in the client's widget.
  void StillRender() override {}
  void InteractiveRender() override {}

protected:
  vtkFiberHistogramView();
  ~vtkFiberHistogramView() override;

private:
  vtkFiberHistogramView(const vtkFiberHistogramView&) = delete;
  void operator=(const vtkFiberHistogramView&) = delete;
};

#endif
