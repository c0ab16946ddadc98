// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberBenchmarkHarness.h
 * @brief What the benchmark programs share: wall and process CPU time, median / min / max of
 * repeated measurements, resident memory and the machine's load.
 *
 * Wall time is std::chrono::steady_clock (monotonic; vtkTimerLog's universal time is the
 * wall clock, which may jump). Process CPU time (all threads, llvmpipe's included) is
 * vtkTimerLog::GetCPUTime, less sensitive than wall time to other processes on a shared
 * machine. Memory is vtksys::SystemInformation's.
 */
#ifndef FiberBenchmarkHarness_h
#define FiberBenchmarkHarness_h

#include "vtkTimerLog.h"
#include "vtksys/SystemInformation.hxx"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace fiberbench
{
using Clock = std::chrono::steady_clock;

inline double MillisecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// CPU time of this process so far, all threads, in milliseconds.
inline double ProcessCpuMilliseconds()
{
  return 1e3 * vtkTimerLog::GetCPUTime();
}

/// Median, extremes and count of repeated measurements.
struct Stats
{
  double Median = 0.0, Min = 0.0, Max = 0.0;
  int Count = 0;
};

/**
 * The statistics of `values` (all zero when empty). The median is the middle value, for an
 * even count the upper of the two middle ones: always a value that was measured, as the
 * benchmarks' records have reported it from the start (their default counts are odd).
 */
inline Stats Summarise(std::vector<double> values)
{
  Stats s;
  s.Count = static_cast<int>(values.size());
  if (values.empty())
  {
    return s;
  }
  std::sort(values.begin(), values.end());
  s.Median = values[values.size() / 2];
  s.Min = values.front();
  s.Max = values.back();
  return s;
}

inline double Median(std::vector<double> values)
{
  return Summarise(std::move(values)).Median;
}

/// Resident memory of this process in MiB (Linux: VmRSS of /proc/self/status); NaN when the
/// system does not say.
inline double ResidentMiB()
{
  vtksys::SystemInformation info;
  const long long kib = info.GetProcMemoryUsed();
  return kib > 0 ? static_cast<double>(kib) / 1024.0 : std::numeric_limits<double>::quiet_NaN();
}

/// The line of /proc/loadavg (load over 1, 5 and 15 minutes, runnable/all threads, last pid),
/// without its newline; empty where there is none. Other processes skew the numbers: the
/// benchmarks print it so that a reader knows how busy the machine was.
inline std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string line;
  std::getline(in, line);
  return line;
}
} // namespace fiberbench

#endif
