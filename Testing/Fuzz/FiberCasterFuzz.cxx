// SPDX-License-Identifier: BSD-3-Clause
// The long run of the differential fuzzer (FiberCasterFuzz.h): every seed of a range runs in
// a child process with a time limit, so that a crash or a hang is counted, not fatal.
//   FiberCasterFuzz [FIRST LAST] [--time-limit SECONDS] [--verbose]
// prints one line per seed that fails (crash, hang or broken invariant) and a table of
// counts per mode.
#include "FiberCasterFuzz.h"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>

namespace
{
/// What a child sends back through its pipe: per mode, missed, false, compared.
struct Summary
{
  double Missed[8] = {};
  double False[8] = {};
  int Compared[8] = {};
  int Violations = 0;
  bool ClosedForm = false;
};
}

int main(int argc, char* argv[])
{
  std::uint32_t first = 1, last = 1000;
  int limit = 60;
  bool verbose = false;
  int positional = 0;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--time-limit") && i + 1 < argc)
    {
      limit = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--verbose"))
    {
      verbose = true;
    }
    else if (positional < 2)
    {
      (positional++ == 0 ? first : last) =
        static_cast<std::uint32_t>(std::strtoul(argv[i], nullptr, 10));
    }
    else
    {
      std::cerr << "usage: FiberCasterFuzz [FIRST LAST] [--time-limit SECONDS] [--verbose]\n";
      return 2;
    }
  }
  const std::vector<fiberfuzz::Mode>& modes = fiberfuzz::Modes();
  int cases = 0, crashes = 0, hangs = 0, broken = 0, closedForms = 0;
  std::vector<int> missing(modes.size(), 0), falsePositive(modes.size(), 0),
    compared(modes.size(), 0);
  std::vector<double> worstMissed(modes.size(), 0.0), worstFalse(modes.size(), 0.0);
  std::vector<double> sumMissed(modes.size(), 0.0);
  for (std::uint32_t seed = first; seed <= last; ++seed)
  {
    int channel[2];
    if (pipe(channel) != 0)
    {
      std::perror("pipe");
      return 1;
    }
    const pid_t child = fork();
    if (child == 0)
    {
      close(channel[0]);
      alarm(static_cast<unsigned>(limit));
      fiberfuzz::Result result = fiberfuzz::Run(fiberfuzz::Draw(seed));
      fiberfuzz::Check(result);
      Summary summary;
      summary.ClosedForm = result.Scene.ClosedForm();
      summary.Violations = static_cast<int>(result.Violations.size());
      for (std::size_t m = 0; m < modes.size() && m < 8; ++m)
      {
        summary.Missed[m] = result.Modes[m].Errors.MissedFraction;
        summary.False[m] = result.Modes[m].Errors.FalseFraction;
        summary.Compared[m] = result.Modes[m].Compared ? 1 : 0;
      }
      for (const std::string& v : result.Violations)
      {
        std::cout << result.Scene.Describe() << ": " << v << std::endl;
      }
      if (verbose)
      {
        std::cout << result.Scene.Describe() << ": reference hits " << result.ReferenceHits << " ("
                  << (result.Scene.ClosedForm() ? "closed form" : "tracer") << "); missed/false";
        for (std::size_t m = 0; m < modes.size(); ++m)
        {
          std::cout << " " << modes[m].Name << " " << result.Modes[m].Errors.MissedFraction << "/"
                    << result.Modes[m].Errors.FalseFraction;
        }
        std::cout << std::endl;
      }
      const ssize_t written = write(channel[1], &summary, sizeof(summary));
      _exit(written == static_cast<ssize_t>(sizeof(summary)) ? 0 : 3);
    }
    close(channel[1]);
    Summary summary;
    const ssize_t got = read(channel[0], &summary, sizeof(summary));
    close(channel[0]);
    int status = 0;
    waitpid(child, &status, 0);
    ++cases;
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    {
      ++hangs;
      std::cout << fiberfuzz::Draw(seed).Describe() << ": HANG (over " << limit << " s)"
                << std::endl;
      continue;
    }
    if (WIFSIGNALED(status) || got != static_cast<ssize_t>(sizeof(summary)))
    {
      ++crashes;
      std::cout << fiberfuzz::Draw(seed).Describe() << ": CRASH (signal "
                << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << ")" << std::endl;
      continue;
    }
    broken += summary.Violations > 0 ? 1 : 0;
    closedForms += summary.ClosedForm ? 1 : 0;
    for (std::size_t m = 0; m < modes.size(); ++m)
    {
      if (!summary.Compared[m])
      {
        continue;
      }
      ++compared[m];
      missing[m] += summary.Missed[m] > 0.001 ? 1 : 0;
      falsePositive[m] += summary.False[m] > 0.001 ? 1 : 0;
      worstMissed[m] = std::max(worstMissed[m], summary.Missed[m]);
      worstFalse[m] = std::max(worstFalse[m], summary.False[m]);
      sumMissed[m] += summary.Missed[m];
    }
  }
  std::cout << "\n"
            << cases << " cases (seeds " << first << " to " << last << "), " << closedForms
            << " against the closed form: " << crashes << " crashes, " << hangs << " hangs (over "
            << limit << " s), " << broken << " with broken invariants\n\n";
  std::cout << "| mode | compared | cases > 0.1 % missed | worst missed | mean missed | cases > "
               "0.1 % false | worst false |\n";
  std::cout << "|---|---|---|---|---|---|---|\n";
  for (std::size_t m = 0; m < modes.size(); ++m)
  {
    std::cout << "| " << modes[m].Name << " | " << compared[m] << " | " << missing[m] << " | "
              << worstMissed[m] << " | " << (compared[m] ? sumMissed[m] / compared[m] : 0.0)
              << " | " << falsePositive[m] << " | " << worstFalse[m] << " |\n";
  }
  return crashes + hangs + broken > 0 ? 1 : 0;
}
