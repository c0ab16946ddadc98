// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the GoogleTest suites.
#ifndef FiberTestHelpers_h
#define FiberTestHelpers_h

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkOutputWindow.h"
#include "vtkUnsignedCharArray.h"

#include <string>
#include <vector>

namespace fibertest
{
/// Marks the cells of `image` outside the point box `owned` (lo, hi per axis, in the image's
/// indices) as ghost cells, as ParaView's ghost levels leave a piece of a split volume.
inline void MarkGhostCellsOutside(vtkImageData* image, const int owned[6])
{
  int extent[6];
  image->GetExtent(extent);
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  for (int k = extent[4]; k < extent[5]; ++k)
  {
    for (int j = extent[2]; j < extent[3]; ++j)
    {
      for (int i = extent[0]; i < extent[1]; ++i)
      {
        const int ijk[3] = { i, j, k };
        bool mine = true;
        for (int a = 0; a < 3; ++a)
        {
          mine = mine && owned[2 * a] <= ijk[a] && ijk[a] < owned[2 * a + 1];
        }
        ghosts->InsertNextValue(mine ? 0 : vtkDataSetAttributes::DUPLICATECELL);
      }
    }
  }
  image->GetCellData()->AddArray(ghosts);
}

/// Collects the error and warning messages an object emits while it is attached, so tests
/// can assert that bad input is reported (and not silently accepted) without console noise.
class MessageCollector : public vtkCommand
{
public:
  static MessageCollector* New() { return new MessageCollector; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }
  void Attach(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  bool ErrorContains(const std::string& s) const { return Contains(this->Errors, s); }
  bool WarningContains(const std::string& s) const { return Contains(this->Warnings, s); }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

private:
  static bool Contains(const std::vector<std::string>& messages, const std::string& s)
  {
    for (const auto& m : messages)
    {
      if (m.find(s) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
};
}

#endif
