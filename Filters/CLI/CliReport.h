// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CliReport.h
 * @brief What curvature-cycles prints: the topology per component and every cycle, as
 * text or JSON, read back from the arrays vtkFundamentalCycles writes.
 */
#ifndef curvaturecycles_CliReport_h
#define curvaturecycles_CliReport_h

#include "CurvatureFrame.h" // CrossFieldSummary
#include "StageTimes.h"

#include <ostream>
#include <string>
#include <vector>

class vtkPolyData;

namespace curvaturecycles
{
namespace cli
{

struct Report
{
  std::string Input;
  long long Points = 0;
  long long Faces = 0;
  std::vector<std::string> Problems; ///< errors and warnings of the run, one line each
  /** Every stage of the run, in order (StageNames: read, the chain's stages, write). */
  StageTimes Stages;
  StageTime Whole;                 ///< the whole run, from the start of main to the report
  long long PeakMemoryBytes = 0;   ///< peak resident memory of the process
  std::string Parallel;            ///< the SMP backend and its threads, e.g. "TBB, 2 threads"
  bool Verbose = false;            ///< the text report lists every stage
  vtkPolyData* Topology = nullptr; ///< vtkFundamentalCycles output: per-component field data
  /** The second set of a merge (its BasisOptimal and BasisBound join the first's). */
  vtkPolyData* SecondTopology = nullptr;
  /** Names of the two merged sets (SourceSet 0 and 1): --merge, or --partners shortest. */
  std::string SetNames[2] = { "min", "max" };
  /** Lines of the loop stages (--remove-handles, --cut), also in the JSON's "notes". */
  std::vector<std::string> Notes;
  /** --field optimal: the cross field's solve and indices (JSON "cross_field", and the text
   * report with --verbose); null when no such frame was computed. */
  const CrossFieldSummary* Field = nullptr;
};

/** cycles: the final cycle set (vtkFundamentalCycles' or vtkCyclePairing's output). */
void PrintText(std::ostream& os, const Report& report, vtkPolyData* cycles);
void PrintJson(std::ostream& os, const Report& report, vtkPolyData* cycles);

/** The JSON object of a failed run: {"input": ..., "error": ...}. */
void PrintJsonError(std::ostream& os, const std::string& input, const std::string& error);

} // namespace cli
} // namespace curvaturecycles

#endif
