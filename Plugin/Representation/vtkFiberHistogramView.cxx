// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberHistogramView.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkFiberHistogramView);

vtkFiberHistogramView::vtkFiberHistogramView() = default;
vtkFiberHistogramView::~vtkFiberHistogramView() = default;

void vtkFiberHistogramView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
