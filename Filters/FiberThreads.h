// SPDX-License-Identifier: BSD-3-Clause
/**
 * The one place that picks the vtkSMPTools backend the project's loops run on.
 *
 * Debian's VTK 9.2 starts with the Sequential backend unless VTK_SMP_BACKEND_IN_USE names
 * another, so a frame or a filter would use one core of many. The rule: the backend the
 * process runs, except Sequential when the process did not choose it (no
 * VTK_SMP_BACKEND_IN_USE), where STDThread (built into every VTK 9.2).
 *
 * - Library code (the mapper's frame, the representation's data pass, the pipeline filters)
 *   runs its work through OnPreferredSMPBackend: vtkSMPTools::LocalScope switches the backend
 *   for that call only, and the process's own choice is back when it returns. No library call
 *   changes the backend of the whole process.
 * - A program chooses for its whole process, once, at the start of main():
 *   SetProcessSMPBackend(requested) (the programs' --backend-style options), or by setting
 *   VTK_SMP_BACKEND_IN_USE before it starts (what .ci/run does for the tests). Programs that
 *   do neither still get threads inside the library's calls.
 */
#ifndef FiberThreads_h
#define FiberThreads_h

#include "vtkSMPTools.h"

#include <cstdlib>
#include <string>
#include <type_traits>
#include <utility>

namespace fibersurfaces
{
/// The backend the project's loops should run on (see above).
inline std::string PreferredSMPBackend()
{
  const std::string current = vtkSMPTools::GetBackend();
  const char* chosen = std::getenv("VTK_SMP_BACKEND_IN_USE");
  const bool processChose = chosen && *chosen;
  return current == "Sequential" && !processChose ? std::string("STDThread") : current;
}

/// Runs `work` on the preferred backend and returns what it returns; the process's backend is
/// unchanged afterwards (and during the call for other threads' point of view, as far as
/// vtkSMPTools' one global state allows: call it from the thread that renders).
template <typename Work>
auto OnPreferredSMPBackend(Work&& work) -> decltype(work())
{
  const std::string preferred = PreferredSMPBackend();
  if (preferred == vtkSMPTools::GetBackend())
  {
    return work();
  }
  vtkSMPTools::Config config; // the current thread count and nesting
  config.Backend = preferred;
  if constexpr (std::is_void<decltype(work())>::value)
  {
    vtkSMPTools::LocalScope(config, std::forward<Work>(work));
  }
  else
  {
    decltype(work()) result{};
    vtkSMPTools::LocalScope(config, [&] { result = work(); });
    return result;
  }
}

/// For programs: makes `requested` (empty: the preferred backend) the whole process's backend.
/// False when VTK has no such backend.
inline bool SetProcessSMPBackend(const std::string& requested = std::string())
{
  return vtkSMPTools::SetBackend((requested.empty() ? PreferredSMPBackend() : requested).c_str());
}
}

#endif
