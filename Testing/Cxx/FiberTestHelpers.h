// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the GoogleTest suites.
#ifndef FiberTestHelpers_h
#define FiberTestHelpers_h

#include "vtkCommand.h"
#include "vtkObject.h"
#include "vtkOutputWindow.h"

#include <string>
#include <vector>

namespace fibertest
{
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
