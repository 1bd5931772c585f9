// SPDX-License-Identifier: BSD-3-Clause
// curvature-cycles: read a surface, compute its fundamental cycles, print and write them.
// main is read (ReadSurface), run (RunChain: the filters' chain on the surface prepared
// once), report (Report: messages, files, text or JSON).
#include "ArrayNames.h"
#include "CliOptions.h"
#include "CliRender.h"
#include "CliReport.h"
#include "InputChecks.h"

#include "vtkCurvatureCyclesChain.h"
#include "vtkCutToDisk.h"
#include "vtkHandleTunnelLoops.h"
#include "vtkOFFReader.h"
#include "vtkRemoveSmallHandles.h"
#include "vtkSurfaceOBJReader.h"
#include "vtkSurfacePLYReader.h"

#include <vtkCallbackCommand.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSMPTools.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <unistd.h> // access

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace curvaturecycles;
using namespace curvaturecycles::cli;

namespace
{

/** Collects VTK error and warning messages as one line each (without file/line noise). */
struct MessageLog
{
  std::vector<std::string> Errors, Warnings;
  static void Record(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* log = static_cast<MessageLog*>(clientData);
    std::string text = callData ? static_cast<const char*>(callData) : "";
    const auto colon = text.find("): ");
    text = colon == std::string::npos ? text : text.substr(colon + 3);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    std::replace(text.begin(), text.end(), '\n', ' ');
    (event == vtkCommand::ErrorEvent ? log->Errors : log->Warnings).push_back(text);
  }
  void Watch(vtkObject* object)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&MessageLog::Record);
    cb->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, cb);
    object->AddObserver(vtkCommand::WarningEvent, cb);
  }
};

std::string Extension(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

template<typename ReaderT>
vtkSmartPointer<vtkAlgorithm> NewReader(const std::string& path)
{
  auto r = vtkSmartPointer<ReaderT>::New();
  r->SetFileName(path.c_str());
  return r;
}

/** A reader for the file's extension, or null. */
vtkSmartPointer<vtkAlgorithm> MakeReader(const std::string& path)
{
  using Factory = vtkSmartPointer<vtkAlgorithm> (*)(const std::string&);
  static const std::pair<const char*, Factory> readers[] = {
    { "vtp", &NewReader<vtkXMLPolyDataReader> },
    { "vtk", &NewReader<vtkPolyDataReader> },
    { "obj", &NewReader<vtkSurfaceOBJReader> },
    { "ply", &NewReader<vtkSurfacePLYReader> },
    { "stl", &NewReader<vtkSTLReader> },
    { "off", &NewReader<vtkOFFReader> },
  };
  const std::string ext = Extension(path);
  for (const auto& [name, make] : readers)
  {
    if (ext == name)
    {
      return make(path);
    }
  }
  return nullptr;
}

/** A failed run: one line on stderr, and with --json the JSON object with "error". */
int Fail(const Options& o, const std::string& reason)
{
  std::cerr << "curvature-cycles: error: " << reason << "\n";
  if (o.Json)
  {
    PrintJsonError(std::cout, o.Input, reason);
  }
  return 1;
}

/** Why `path` cannot be written, "" when it can (checked before the computation). */
std::string CannotWrite(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    return "it is a directory";
  }
  if (OutputFormat(path).empty())
  {
    return "the format follows the extension, and only .vtp (XML) and .vtk (legacy) are written";
  }
  const fs::path parent =
    fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (!fs::is_directory(parent, ec))
  {
    return "no such directory '" + parent.string() + "'";
  }
  const bool exists = fs::exists(path, ec);
  if (access(exists ? path.c_str() : parent.c_str(), W_OK) != 0)
  {
    return std::string(std::strerror(errno)) +
      (exists ? "" : " (creating a file in '" + parent.string() + "')");
  }
  return "";
}

/** The warning of a run without -o that keeps an existing default output. */
std::string KeptDefaultOutput(const Options& o)
{
  return "'" + o.Output + "' exists and was kept: the cycles were not written (give -o FILE " +
    "to write them, or --force to replace it)";
}

/**
 * The outputs can be written. A run without -o does not replace an existing default output
 * (it keeps it, says so, and writes the rest): -o names a file to write, --force replaces.
 */
bool CheckOutputs(Options& o, std::string& error)
{
  o.KeepOutput = !o.OutputGiven && !o.Force && std::filesystem::exists(o.Output);
  const std::string repaired = o.Removal.MaximumLoopLength > 0.0 ? o.Repaired : std::string();
  for (const std::string& path :
    { o.KeepOutput ? std::string() : o.Output, o.Edges, repaired, o.Cut })
  {
    const std::string why = path.empty() ? "" : CannotWrite(path);
    if (!why.empty())
    {
      error = "cannot write '" + path + "': " + why;
      return false;
    }
  }
  return true;
}

/** Runs a writer (XML or legacy: both Write() and report by error events and codes). */
template<typename WriterT>
bool RunWriter(WriterT* writer, vtkPolyData* data, const std::string& path, std::string& error)
{
  MessageLog log;
  log.Watch(writer);
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  // VTK's writers report some failures only as an error event and an error code, with
  // Write() returning 1 (a missing directory did, before CheckOutputs).
  if (writer->Write() == 1 && writer->GetErrorCode() == 0 && log.Errors.empty())
  {
    return true;
  }
  const unsigned long code = writer->GetErrorCode();
  error = "cannot write '" + path + "': " +
    (!log.Errors.empty() ? log.Errors.front()
        : code != 0      ? std::string(vtkErrorCode::GetStringFromErrorCode(code))
                         : std::string("the writer failed"));
  return false;
}

/** Writes `data` in the format of the path's extension (.vtp XML, .vtk legacy). */
bool Write(vtkPolyData* data, const std::string& path, std::string& error)
{
  if (OutputFormat(path) == "vtk")
  {
    vtkNew<vtkPolyDataWriter> legacy;
    legacy->SetFileTypeToBinary();
    return RunWriter(legacy.GetPointer(), data, path, error);
  }
  vtkNew<vtkXMLPolyDataWriter> xml;
  xml->SetDataModeToBinary();
  return RunWriter(xml.GetPointer(), data, path, error);
}

/** The command line's names in the messages: its flags, and the sets a merge merges. */
OptionNames Names(const Options& o)
{
  OptionNames names = OptionNames::CommandLine();
  names.Merge = o.Merge ? "--merge" : "--partners shortest";
  if (o.ShortestPartners)
  {
    names.SetNames[0] = o.Chain.Weighting == ChainOptions::Field::Maximum ? "max" : "min";
    names.SetNames[1] = "shortest-path";
  }
  return names;
}

/** The surface as read, with the reader's messages and the time it took. */
struct Input
{
  vtkSmartPointer<vtkAlgorithm> Reader;
  vtkPolyData* Surface = nullptr;
  MessageLog Log;
  StageTimes Times; ///< StageNames::Read
};

/** Reads o.Input with the reader of its extension, after the checks VTK's readers lack. */
bool ReadSurface(const std::string& path, Input& in, std::string& error)
{
  if (!std::ifstream(path).good())
  {
    error = "cannot open input file '" + path + "'";
    return false;
  }
  in.Reader = MakeReader(path);
  if (!in.Reader)
  {
    error = "unknown file type '" + path + "' (use .vtp .vtk .obj .ply .stl .off)";
    return false;
  }
  const std::string ext = Extension(path);
  if (ext == "stl" && !CheckStlFile(path, error))
  {
    return false;
  }
  in.Log.Watch(in.Reader);
  StageClock clock;
  in.Reader->Update();
  clock.Lap(StageNames::Read, in.Times);
  in.Surface = vtkPolyData::SafeDownCast(in.Reader->GetOutputDataObject(0));
  if (!in.Log.Errors.empty() || in.Surface == nullptr)
  {
    error =
      in.Log.Errors.empty() ? "'" + path + "' does not hold polygonal data" : in.Log.Errors.front();
    return false;
  }
  return true;
}

/** What the loop stages of issue 13 made: handle removal before the chain, the loops and
 * the disks after it. */
struct LoopStages
{
  vtkSmartPointer<vtkRemoveSmallHandles> Removal;
  vtkSmartPointer<vtkHandleTunnelLoops> Loops;
  vtkSmartPointer<vtkCutToDisk> Cut;
  std::vector<std::string> Notes; ///< one line each, printed after the report
  StageTimes Before;              ///< StageNames::HandleRemoval, when it ran
  StageTimes After;               ///< StageNames::Loops and StageNames::Cut, when they ran
  /** Some component's loops were refused (bounded, self-intersecting, no complete basis):
   * LoopProblems of the removal or the loops is not empty. Exit status 3, as for the
   * components the chain skips. */
  bool Refused = false;
};

/** What the run found, as CliReport prints it (the timings of writing and of the whole
 * process are added once the files are written). */
Report MakeReport(
  const Options& o, const Input& in, const ChainResult& run, const LoopStages& stages)
{
  Report report;
  report.Input = o.Input;
  report.Points = in.Surface->GetNumberOfPoints();
  report.Faces = in.Surface->GetNumberOfPolys() + in.Surface->GetNumberOfStrips();
  report.Problems = run.Messages.Errors;
  report.Problems.insert(report.Problems.end(), in.Log.Warnings.begin(), in.Log.Warnings.end());
  report.Problems.insert(
    report.Problems.end(), run.Messages.Warnings.begin(), run.Messages.Warnings.end());
  if (o.KeepOutput)
  {
    report.Problems.push_back(KeptDefaultOutput(o));
  }
  report.Stages = in.Times;
  AppendStageTimes(report.Stages, stages.Before);
  AppendStageTimes(report.Stages, run.Times);
  AppendStageTimes(report.Stages, stages.After);
  report.Verbose = o.Verbose;
  report.Topology = run.Cycles;
  report.SecondTopology = run.SecondCycles;
  if (o.ShortestPartners)
  {
    report.SetNames[0] = o.Chain.Weighting == ChainOptions::Field::Maximum ? "max" : "min";
    report.SetNames[1] = "shortest-path";
  }
  report.Notes = stages.Notes;
  report.Field = run.Field.Computed ? &run.Field : nullptr;
  return report;
}

/** Writes the files the options ask for: the cycles (unless kept), the decomposition, the
 * repaired surface, the disk and the picture (its views in `views`); false with `error`. */
bool WriteOutputs(const Options& o, const Input& in, const ChainResult& run,
  const LoopStages& stages, vtkPolyData* result, std::vector<std::string>& views,
  std::string& error)
{
  if ((!o.KeepOutput && !Write(result, o.Output, error)) ||
    (!o.Edges.empty() && !Write(run.Decomposition, o.Edges, error)) ||
    (stages.Removal && !Write(stages.Removal->GetOutput(), o.Repaired, error)) ||
    (stages.Cut && !Write(stages.Cut->GetOutput(0), o.Cut, error)))
  {
    return false;
  }
  if (!o.Png.empty())
  {
    std::string renderError;
    std::vector<long long> hidden;
    if (!RenderPicture(in.Surface, result, o.Png, o.Views, views, hidden, renderError))
    {
      error = "cannot render " + o.Png + ": " + renderError;
      return false;
    }
    for (long long c : hidden)
    {
      std::cerr << "warning: cycle " << c << " does not show in any view of " << o.Png
                << (o.Views > 0 ? " (try --views auto)" : "") << "\n";
    }
  }
  return true;
}

/** The text report's last line: what was written ("wrote A and B ..."). */
void PrintWritten(const Options& o, const LoopStages& stages, vtkPolyData* result,
  const std::vector<std::string>& views)
{
  std::vector<std::string> written;
  if (!o.KeepOutput)
  {
    written.push_back(o.Output + " (" + std::to_string(result->GetNumberOfCells()) + " cycles)");
  }
  if (stages.Removal)
  {
    written.push_back(o.Repaired);
  }
  if (stages.Cut)
  {
    written.push_back(o.Cut);
  }
  if (!o.Edges.empty())
  {
    written.push_back(o.Edges);
  }
  if (!o.Png.empty())
  {
    std::string entry = o.Png + " (";
    for (size_t k = 0; k < views.size(); ++k)
    {
      entry += (k ? ", " : "") + views[k];
    }
    written.push_back(entry + ")");
  }
  for (size_t i = 0; i < written.size(); ++i)
  {
    std::cout << (i == 0 ? "wrote " : " and ") << written[i]
              << (i + 1 == written.size() ? "\n" : "");
  }
}

/** Prints the problems, writes the files, prints the report; the exit status. `process`
 * started when main did: the report's whole run. */
int ReportRun(const Options& o, Input& in, const ChainResult& run, const LoopStages& stages,
  const StageClock& process)
{
  Report report = MakeReport(o, in, run, stages);
  const size_t errors = run.Messages.Errors.size();
  for (size_t i = 0; i < report.Problems.size(); ++i)
  {
    std::cerr << "curvature-cycles: " << (i < errors ? "error: " : "warning: ")
              << report.Problems[i] << "\n";
  }
  vtkPolyData* result = stages.Loops ? stages.Loops->GetOutput() : run.Result.Get();
  StageClock clock;
  std::string error;
  std::vector<std::string> views;
  if (!WriteOutputs(o, in, run, stages, result, views, error))
  {
    return Fail(o, error);
  }
  clock.Lap(StageNames::Write, report.Stages);
  report.Whole = process.Elapsed("whole");
  report.PeakMemoryBytes = ProcessUsage::Now().PeakResidentBytes;
  report.Parallel = std::string(vtkSMPTools::GetBackend()) + ", " +
    std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()) + " threads";
  if (o.Json)
  {
    PrintJson(std::cout, report, result);
  }
  else
  {
    PrintText(std::cout, report, result);
    for (const std::string& note : stages.Notes)
    {
      std::cout << note << "\n";
    }
    PrintWritten(o, stages, result, views);
  }
  return errors == 0 && !stages.Refused ? 0 : 3;
}

double Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : 0.0;
}

/** Did the loop filter that made `data` refuse some component (LoopProblems)? */
bool RefusedSome(vtkPolyData* data)
{
  vtkAbstractArray* a = data->GetFieldData()->GetAbstractArray(ArrayNames::LoopProblems);
  return a != nullptr && a->GetNumberOfTuples() > 0;
}

/**
 * Updates a loop filter; false, with its last error, when its request failed. The errors of
 * a request that succeeded name invalid components, which the chain reports itself (with
 * the command line's names): they are dropped from the log.
 */
bool UpdateLoopFilter(vtkAlgorithm* filter, MessageLog& log, std::string& error)
{
  const size_t before = log.Errors.size();
  if (filter->GetExecutive()->Update() == 0)
  {
    error = log.Errors.size() > before ? log.Errors.back() : "the loop filter failed";
    return false;
  }
  log.Errors.resize(before);
  return true;
}

/** --remove-handles: the repaired surface (the chain then runs on it). */
bool RemoveHandles(
  const Options& o, vtkPolyData* surface, MessageLog& log, LoopStages& stages, std::string& error)
{
  StageClock clock;
  stages.Removal = vtkSmartPointer<vtkRemoveSmallHandles>::New();
  log.Watch(stages.Removal);
  stages.Removal->SetInputData(surface);
  stages.Removal->SetMaximumLoopLength(o.Removal.MaximumLoopLength);
  stages.Removal->SetLoopKinds(static_cast<int>(o.Removal.Kinds));
  if (!UpdateLoopFilter(stages.Removal, log, error))
  {
    return false;
  }
  clock.Lap(StageNames::HandleRemoval, stages.Before);
  vtkPolyData* repaired = stages.Removal->GetOutput();
  stages.Refused = stages.Refused || RefusedSome(repaired);
  std::ostringstream note;
  note << "removed " << Field(repaired, ArrayNames::RemovedLoops) << " loops shorter than "
       << o.Removal.MaximumLoopLength << ": genus " << Field(repaired, ArrayNames::GenusBefore)
       << " -> " << Field(repaired, ArrayNames::GenusAfter);
  stages.Notes.push_back(note.str());
  return true;
}

/** --loops handle-tunnel and --cut after the chain, on the surface it ran on. */
bool LoopsAndCut(const Options& o, vtkPolyData* surface, vtkPolyData* cycles, MessageLog& log,
  LoopStages& stages, std::string& error)
{
  StageClock clock;
  if (o.HandleTunnel)
  {
    stages.Loops = vtkSmartPointer<vtkHandleTunnelLoops>::New();
    log.Watch(stages.Loops);
    stages.Loops->SetInputData(surface);
    if (!UpdateLoopFilter(stages.Loops, log, error))
    {
      return false;
    }
    cycles = stages.Loops->GetOutput();
    stages.Refused = stages.Refused || RefusedSome(cycles);
    clock.Lap(StageNames::Loops, stages.After);
  }
  if (!o.Cut.empty())
  {
    stages.Cut = vtkSmartPointer<vtkCutToDisk>::New();
    log.Watch(stages.Cut);
    stages.Cut->SetInputData(0, surface);
    stages.Cut->SetInputData(1, cycles);
    if (!UpdateLoopFilter(stages.Cut, log, error))
    {
      return false;
    }
    clock.Lap(StageNames::Cut, stages.After);
    // No loops to follow (every component refused by --loops, or none has genus): the
    // seams are still made, by the dual spanning tree alone; say so.
    std::ostringstream note;
    const vtkIdType loops = cycles->GetNumberOfCells();
    note << "cut to disks along "
         << (loops > 0 ? std::to_string(loops) + " loops"
                       : std::string("the cut graph of a dual spanning tree (no loops to follow)"))
         << ": seam length " << Field(stages.Cut->GetOutput(0), ArrayNames::SeamLength) << ", "
         << stages.Cut->GetOutput(1)->GetNumberOfCells() << " seam edges";
    stages.Notes.push_back(note.str());
  }
  return true;
}

} // namespace

int main(int argc, char* argv[])
{
  const StageClock process; // the whole run, for the report
  Options o;
  std::string error;
  if (!ParseOptions(argc, argv, o, error))
  {
    // --json anywhere on the line asks for the JSON error, even after a bad option.
    o.Json =
      std::any_of(argv + 1, argv + argc, [](const char* a) { return std::string(a) == "--json"; });
    return Fail(o, error);
  }
  if (o.Help || o.Version)
  {
    std::cout << (o.Help ? Usage() : Version() + "\n");
    return 0;
  }
  // Messages reach the MessageLog of the reader and the writers, or the chain's own list;
  // the pipeline's "returned failure" lines are not for users: every problem is one line.
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  Input in;
  if (!ReadSurface(o.Input, in, error) || !CheckOutputs(o, error))
  {
    return Fail(o, error);
  }
  LoopStages stages;
  vtkPolyData* surface = in.Surface;
  if (o.Removal.MaximumLoopLength > 0.0)
  {
    if (!RemoveHandles(o, surface, in.Log, stages, error))
    {
      return Fail(o, error);
    }
    surface = stages.Removal->GetOutput();
  }
  const ChainResult run = RunChain(surface, o.Chain, Names(o));
  if (!run.Computed)
  {
    // No component could be processed (a partial result is exit status 3).
    return Fail(o, run.Failure);
  }
  if (!LoopsAndCut(o, surface, run.Result, in.Log, stages, error))
  {
    return Fail(o, error);
  }
  return ReportRun(o, in, run, stages, process);
}
