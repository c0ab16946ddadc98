// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberHistogramChartImage
 * @brief Renders the editor's chart (vtkFiberHistogramChart: the joint histogram with the
 * control polygons over it, in the editor's colours) off screen into an RGB image.
 *
 * Input: a joint histogram, either vtkFiberJointHistogram's output or only its counts on the
 * bin-centre geometry (what a reduction over MPI ranks leaves; vtkFiberJointHistogram::
 * FromCounts completes it). The polygons come as the representation's three flat properties
 * (read by the one codec, vtkFiberPolygonSet::SetFromProperties). Output: Size[0] x Size[1]
 * points of unsigned char RGB ("ChartImage"), the chart as the panel shows it. pvpython's
 * fibersurfaces.save_histogram writes it to a PNG; in client-server mode it renders on the
 * server and only the image travels.
 */
#ifndef vtkFiberHistogramChartImage_h
#define vtkFiberHistogramChartImage_h

#include "FiberSurfacesEditorModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string> // for std::string
#include <vector> // for std::vector

class FIBERSURFACESEDITOR_EXPORT vtkFiberHistogramChartImage : public vtkImageAlgorithm
{
public:
  static vtkFiberHistogramChartImage* New();
  vtkTypeMacro(vtkFiberHistogramChartImage, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The image size in pixels (default 400 x 400).
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  ///@{
  /// The axis titles (the two fields' names).
  void SetFieldName1(const char* name);
  void SetFieldName2(const char* name);
  ///@}

  ///@{
  /// The polygons, as the representation's FiberPolygons / FiberPolygonColors /
  /// FiberPolygonClosed, one value at a time.
  void ClearPolygonValues();
  void AddPolygonValue(double value);
  void ClearPolygonColorValues();
  void AddPolygonColorValue(double value);
  void ClearPolygonClosed();
  void AddPolygonClosed(int closed);
  ///@}

protected:
  vtkFiberHistogramChartImage();
  ~vtkFiberHistogramChartImage() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkFiberHistogramChartImage(const vtkFiberHistogramChartImage&) = delete;
  void operator=(const vtkFiberHistogramChartImage&) = delete;

  int Size[2] = { 400, 400 };
  std::string FieldNames[2] = { "f1", "f2" };
  std::vector<double> Triplets;
  std::vector<double> Colors;
  std::vector<int> Closed;
};

#endif
