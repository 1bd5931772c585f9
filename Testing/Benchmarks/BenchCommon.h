// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BenchCommon.h
 * @brief What the benchmark programs share: process CPU time, vtkSMPTools as the core's
 * ParallelFor, a table-driven command line, the command-line tool's time and memory as a
 * whole process, and the min-curvature edge weights of --weights min.
 *
 * Header-only, for the programs of Testing/Benchmarks that link VTK::CommonCore (the
 * module's own SMPFor, vtkCurvatureCyclesConversion.h, is not installed with it). The
 * figures of README.md report CPU seconds beside wall times, as the shared machine needs.
 */
#ifndef curvaturecycles_BenchCommon_h
#define curvaturecycles_BenchCommon_h

#include "CoreTypes.h"
#include "CurvatureFrame.h"
#include "EdgeWeighting.h"
#include "FundamentalCycles.h"
#include "SurfaceMesh.h"

#include <vtkSMPTools.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace curvaturecycles
{
namespace bench
{

/** CPU time of the whole process (all threads), in ms. */
inline double ProcessCpuMs()
{
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/** Best wall ms of `repeat` runs of f, with the CPU ms (all threads) of that run. */
struct Timing
{
  double Wall = 1e300, Cpu = 0.0;
};
inline Timing Best(int repeat, const std::function<void()>& f)
{
  Timing t;
  for (int r = 0; r < repeat; ++r)
  {
    const double c0 = ProcessCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (wall < t.Wall)
    {
      t.Wall = wall;
      t.Cpu = ProcessCpuMs() - c0;
    }
  }
  return t;
}

/** vtkSMPTools::For as a core ParallelFor (ParallelFor.h). */
inline void SMPFor(Id n, const std::function<void(Id, Id)>& body)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&body](vtkIdType begin, vtkIdType end)
    { body(static_cast<Id>(begin), static_cast<Id>(end)); });
}

/** Per-edge weights of the minimum curvature direction (Sec. 5 defaults), as --weights min. */
inline std::vector<double> MinCurvatureWeights(const PolygonSoup& soup, const SurfaceMesh& mesh)
{
  CurvatureFrameOptions fo;
  fo.For = SMPFor;
  const CurvatureField field = ComputeCurvatureFrame(soup, fo);
  EdgeWeightOptions wo;
  wo.For = SMPFor;
  const EdgeWeights w = ComputeEdgeWeights(soup, field.MinDirection, field.Singular, wo);
  return EdgeWeightsFromSides(mesh, w.Weights);
}

/**
 * Wall seconds and peak resident memory (MiB, getrusage of the child) of the command-line
 * tool `cli` run with args as a whole process, its standard output to /dev/null; false when
 * it could not be started or did not exit with status 0.
 */
inline bool RunCli(
  const std::string& cli, const std::vector<std::string>& args, double& seconds, double& peakMiB)
{
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0)
  {
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    std::vector<char*> argv{ const_cast<char*>(cli.c_str()) };
    for (const std::string& a : args)
    {
      argv.push_back(const_cast<char*>(a.c_str()));
    }
    argv.push_back(nullptr);
    execv(cli.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  struct rusage usage;
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid)
  {
    return false;
  }
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  peakMiB = usage.ru_maxrss / 1024.0;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/**
 * A benchmark's command line as a table: each option bound to what it sets. An option that
 * takes a value reads the next argument (the empty string when there is none, so a number
 * reads as 0); anything not in the table prints the usage line and fails Parse.
 */
class CommandLine
{
public:
  explicit CommandLine(std::string usage)
    : Usage(std::move(usage))
  {
  }

  /** `name` runs `action`. */
  void On(const char* name, std::function<void()> action)
  {
    this->Entries.push_back({ name, false, [action](const std::string&) { action(); } });
  }
  /** `name VALUE` runs `action(VALUE)`. */
  void With(const char* name, std::function<void(const std::string&)> action)
  {
    this->Entries.push_back({ name, true, std::move(action) });
  }
  /** `name` sets `target` to `value`. */
  void Flag(const char* name, bool& target, bool value = true)
  {
    this->On(name, [&target, value]() { target = value; });
  }
  void Text(const char* name, std::string& target)
  {
    this->With(name, [&target](const std::string& v) { target = v; });
  }
  /** Repeatable: each `name VALUE` appends VALUE. */
  void Texts(const char* name, std::vector<std::string>& target)
  {
    this->With(name, [&target](const std::string& v) { target.push_back(v); });
  }
  void Int(const char* name, int& target)
  {
    this->With(name, [&target](const std::string& v) { target = std::atoi(v.c_str()); });
  }
  /** Repeatable: each `name NUMBER` appends NUMBER. */
  void Numbers(const char* name, std::vector<double>& target)
  {
    this->With(name, [&target](const std::string& v) { target.push_back(std::atof(v.c_str())); });
  }

  /** Arguments that do not start with "--" (file names) are appended to `target`; without
   * this they are unknown. */
  void Operands(std::vector<std::string>& target) { this->Rest = &target; }

  /** Applies argv[1..] in order; false, with the usage on stderr, at an unknown argument. */
  bool Parse(int argc, char* argv[]) const
  {
    for (int i = 1; i < argc; ++i)
    {
      const Entry* entry = this->Find(argv[i]);
      if (entry == nullptr && this->Rest != nullptr && std::string(argv[i]).rfind("--", 0) != 0)
      {
        this->Rest->push_back(argv[i]);
        continue;
      }
      if (entry == nullptr)
      {
        std::fprintf(stderr, "usage: %s\n", this->Usage.c_str());
        return false;
      }
      const std::string value = entry->TakesValue && i + 1 < argc ? argv[++i] : "";
      entry->Apply(value);
    }
    return true;
  }

private:
  struct Entry
  {
    std::string Name;
    bool TakesValue;
    std::function<void(const std::string&)> Apply;
  };

  const Entry* Find(const std::string& name) const
  {
    for (const Entry& e : this->Entries)
    {
      if (e.Name == name)
      {
        return &e;
      }
    }
    return nullptr;
  }

  std::string Usage;
  std::vector<Entry> Entries;
  std::vector<std::string>* Rest = nullptr;
};

} // namespace bench
} // namespace curvaturecycles

#endif
