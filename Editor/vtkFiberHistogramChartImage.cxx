// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberHistogramChartImage.h"

#include "vtkFiberHistogramChart.h"
#include "vtkFiberJointHistogram.h"
#include "vtkFiberPolygonEditorItem.h"

#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>

vtkStandardNewMacro(vtkFiberHistogramChartImage);

vtkFiberHistogramChartImage::vtkFiberHistogramChartImage() = default;
vtkFiberHistogramChartImage::~vtkFiberHistogramChartImage() = default;

void vtkFiberHistogramChartImage::SetFieldName1(const char* name)
{
  if (this->FieldNames[0] != (name ? name : ""))
  {
    this->FieldNames[0] = name ? name : "";
    this->Modified();
  }
}

void vtkFiberHistogramChartImage::SetFieldName2(const char* name)
{
  if (this->FieldNames[1] != (name ? name : ""))
  {
    this->FieldNames[1] = name ? name : "";
    this->Modified();
  }
}

void vtkFiberHistogramChartImage::ClearPolygonValues()
{
  this->Triplets.clear();
  this->Modified();
}

void vtkFiberHistogramChartImage::AddPolygonValue(double value)
{
  this->Triplets.push_back(value);
  this->Modified();
}

void vtkFiberHistogramChartImage::ClearPolygonColorValues()
{
  this->Colors.clear();
  this->Modified();
}

void vtkFiberHistogramChartImage::AddPolygonColorValue(double value)
{
  this->Colors.push_back(value);
  this->Modified();
}

void vtkFiberHistogramChartImage::ClearPolygonClosed()
{
  this->Closed.clear();
  this->Modified();
}

void vtkFiberHistogramChartImage::AddPolygonClosed(int closed)
{
  this->Closed.push_back(closed != 0 ? 1 : 0);
  this->Modified();
}

int vtkFiberHistogramChartImage::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // an empty image on ranks without the data
  return 1;
}

int vtkFiberHistogramChartImage::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int extent[6] = { 0, std::max(1, this->Size[0]) - 1, 0, std::max(1, this->Size[1]) - 1, 0,
    0 };
  outputVector->GetInformationObject(0)->Set(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkFiberHistogramChartImage::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole histogram, whatever image piece is asked for.
  if (inputVector[0]->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

int vtkFiberHistogramChartImage::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() > 0
    ? vtkImageData::GetData(inputVector[0])
    : nullptr;
  // A rank that holds no histogram (it was reduced onto another one) draws nothing.
  vtkSmartPointer<vtkImageData> histogram = vtkFiberJointHistogram::FromCounts(input);
  if (!histogram)
  {
    output->Initialize();
    return 1;
  }
  const int width = std::max(1, this->Size[0]), height = std::max(1, this->Size[1]);
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkFiberHistogramChart> chart;
  chart->SetHistogram(histogram);
  chart->SetFieldNames(this->FieldNames[0], this->FieldNames[1]);
  chart->GetPolygonEditor()->SetInteractive(false);
  if (!chart->GetPolygonEditor()->SetFromFiberPolygonProperties(
        this->Triplets, this->Colors, this->Closed))
  {
    vtkErrorMacro(<< "The polygons were refused (see the warning above); the histogram is "
                     "drawn without them.");
  }
  view->GetScene()->AddItem(chart);
  view->Render(); // lays the chart out (the axes depend on the scene size)
  chart->ResetView();
  view->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  output->ShallowCopy(grab->GetOutput());
  output->GetPointData()->GetScalars()->SetName("ChartImage");
  return 1;
}

void vtkFiberHistogramChartImage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "FieldNames: " << this->FieldNames[0] << ", " << this->FieldNames[1] << "\n";
  os << indent << "Polygon values: " << this->Triplets.size() << "\n";
}
