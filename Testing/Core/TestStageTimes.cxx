// SPDX-License-Identifier: BSD-3-Clause
// StageTimes (issue 16): consecutive laps are named in order and add up to the clock's whole
// span; AddTo accumulates a stage measured in parts; Elapsed does not restart; the process
// counters are monotonic (CPU time spent in a loop shows, a first touch of fresh memory is
// a minor fault, the peak resident size covers a buffer held); AppendStageTimes suffixes.
// No timing thresholds: only orderings and sums.
#include "StageTimes.h"
#include "TestChecker.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace curvaturecycles;

namespace
{

testing::Checker Check;

/** Busy work the compiler cannot drop: about `ms` milliseconds of CPU. */
double Spin(int ms)
{
  volatile double x = 0.0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < end)
  {
    for (int i = 0; i < 1000; ++i)
    {
      x = x + 1e-9 * i;
    }
  }
  return x;
}

void CheckLaps()
{
  const StageClock whole;
  StageClock clock;
  StageTimes times;
  Spin(20);
  clock.Lap(StageNames::Tree, times);
  Spin(20);
  clock.Lap(StageNames::Cograph, times);
  // A stage measured in two parts.
  Spin(10);
  clock.AddTo(times.front());
  const StageTime span = whole.Elapsed("whole");
  Check(
    times.size() == 2 && times[0].Name == StageNames::Tree && times[1].Name == StageNames::Cograph,
    "laps appended in order with their names");
  double sum = 0.0;
  double cpu = 0.0;
  for (const StageTime& t : times)
  {
    Check(t.Seconds >= 0.0 && t.CpuSeconds >= 0.0 && t.MinorFaults >= 0,
      t.Name + ": non-negative wall, CPU and faults");
    sum += t.Seconds;
    cpu += t.CpuSeconds;
  }
  Check(sum <= span.Seconds + 1e-9, "the laps add up to at most the clock's whole span");
  Check(cpu <= span.CpuSeconds + 1e-9, "the laps' CPU adds up to at most the whole span's");
  Check(span.CpuSeconds > 0.0, "busy loops show as CPU time");
  // Elapsed does not restart: a second reading is not earlier than the first.
  const StageTime again = whole.Elapsed("whole");
  Check(again.Seconds >= span.Seconds && again.CpuSeconds >= span.CpuSeconds,
    "Elapsed does not restart the clock");
}

void CheckMemory()
{
  const ProcessUsage before = ProcessUsage::Now();
  StageClock clock;
  StageTimes times;
  const size_t bytes = 64u << 20;
  std::vector<char> buffer(bytes, 1); // touched: every page faults in once
  clock.Lap("touch", times);
  const ProcessUsage after = ProcessUsage::Now();
  Check(after.CpuSeconds >= before.CpuSeconds && after.MinorFaults >= before.MinorFaults,
    "process counters are monotonic");
#if defined(__linux__)
  Check(times[0].MinorFaults > 0, "touching 64 MiB of fresh memory is counted as minor faults");
  Check(after.PeakResidentBytes >= static_cast<long long>(bytes),
    "the peak resident size covers the 64 MiB held (" + std::to_string(after.PeakResidentBytes) +
      " bytes)");
#endif
  Check(buffer[bytes / 2] == 1, "buffer kept");
}

void CheckAppend()
{
  StageTimes to(1);
  to[0].Name = StageNames::Read;
  StageTimes from(2);
  from[0].Name = StageNames::Weights;
  from[0].Seconds = 1.5;
  from[1].Name = StageNames::Tree;
  AppendStageTimes(to, from, " (second set)");
  Check(to.size() == 3 && to[1].Name == "weights (second set)" &&
      to[2].Name == "tree (second set)" && to[1].Seconds == 1.5,
    "AppendStageTimes keeps the values and suffixes the names");
}

} // namespace

int main()
{
  CheckLaps();
  CheckMemory();
  CheckAppend();
  return Check.Result("TestStageTimes");
}
