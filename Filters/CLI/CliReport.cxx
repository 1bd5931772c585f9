// SPDX-License-Identifier: BSD-3-Clause
#include "CliReport.h"
#include "Alignment.h"
#include "ArrayNames.h"
#include "CombinedBasis.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace curvaturecycles
{
namespace cli
{

namespace
{

/** The arrays the report reads; any may be missing (then it is not printed). */
struct Tables
{
  vtkDataArray *Genus, *Loops, *Chi, *Valid;
  vtkDataArray *Component, *EdgeCount, *Length, *Generator, *Boundary;
  vtkDataArray *PairId, *Partner, *Source;
  vtkDataArray *Matrix, *Canonical, *Merged;
  vtkStringArray *Repairs, *MergeReason;
  vtkDataArray* LoopType; ///< vtkHandleTunnelLoops' labels (--loops handle-tunnel)
  vtkDataArray* WeightedLength;
};

/**
 * Issue 12: the route and edge angle (Alignment.h, degrees) of the cycles against the frame
 * their point data carries (runs that computed one: --weights min|max, --merge, --partners);
 * false when there is none or nothing is anisotropic. A cycle whose last point copies its
 * first (same vtkOriginalPointIds) is closed without it.
 */
bool CycleAngles(vtkPolyData* cycles, CycleAlignment& angles)
{
  vtkPointData* pd = cycles->GetPointData();
  vtkDataArray* arrays[] = { pd->GetArray(ArrayNames::MinCurvatureDirection),
    pd->GetArray(ArrayNames::MaxCurvatureDirection), pd->GetArray(ArrayNames::MinCurvature),
    pd->GetArray(ArrayNames::MaxCurvature) };
  const vtkIdType np = cycles->GetNumberOfPoints();
  for (vtkDataArray* a : arrays)
  {
    if (a == nullptr || a->GetNumberOfTuples() != np)
    {
      return false;
    }
  }
  CurvatureField frame;
  std::vector<double> points(3 * static_cast<size_t>(np));
  frame.MinDirection.resize(3 * static_cast<size_t>(np));
  frame.MaxDirection.resize(3 * static_cast<size_t>(np));
  for (vtkIdType p = 0; p < np; ++p)
  {
    cycles->GetPoint(p, &points[3 * p]);
    arrays[0]->GetTuple(p, &frame.MinDirection[3 * p]);
    arrays[1]->GetTuple(p, &frame.MaxDirection[3 * p]);
    frame.MinCurvature.push_back(arrays[2]->GetComponent(p, 0));
    frame.MaxCurvature.push_back(arrays[3]->GetComponent(p, 0));
  }
  vtkDataArray* original = pd->GetArray(ArrayNames::OriginalPointIds);
  std::vector<std::vector<Id>> walks;
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < cycles->GetNumberOfCells(); ++c)
  {
    cycles->GetCellPoints(c, cell);
    std::vector<Id> walk(cell->GetPointer(0), cell->GetPointer(0) + cell->GetNumberOfIds());
    if (walk.size() > 1 && original != nullptr &&
      original->GetComponent(walk.front(), 0) == original->GetComponent(walk.back(), 0))
    {
      walk.back() = walk.front();
    }
    walks.push_back(walk);
  }
  angles = MeasureAlignment(points, frame, walks);
  return angles.Route.Weight > 0.0 && angles.Edge.Weight > 0.0;
}

/** The basis the sets were computed with: its method, and for the shortest basis whether
 * every set is proven optimal and the worst certified ratio over the sets. */
struct BasisSummary
{
  bool Known = false;    ///< the output names its method (BasisMethod)
  bool Shortest = false; ///< --basis shortest
  bool Combined = false; ///< --curvature: the greedy over two metrics (CombinedBasis.h)
  bool Optimal = true;
  double Bound = 1.0;
};

BasisSummary SummarizeBasis(const Report& r, vtkPolyData* cycles)
{
  BasisSummary b;
  if (cycles->GetCellData()->GetArray(ArrayNames::LoopType) != nullptr)
  {
    return b; // --loops handle-tunnel: loops of their own, not of the basis
  }
  for (vtkPolyData* set : { r.Topology ? r.Topology : cycles, r.SecondTopology })
  {
    vtkFieldData* fd = set ? set->GetFieldData() : nullptr;
    auto* method =
      fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(ArrayNames::BasisMethod)) : nullptr;
    if (method == nullptr || method->GetNumberOfValues() == 0)
    {
      continue;
    }
    b.Known = true;
    b.Shortest = method->GetValue(0) == "Shortest";
    b.Combined = method->GetValue(0) == "Combined";
    vtkDataArray* optimal = fd->GetArray(ArrayNames::BasisOptimal);
    vtkDataArray* bound = fd->GetArray(ArrayNames::BasisBound);
    b.Optimal = b.Optimal && optimal && optimal->GetNumberOfTuples() > 0 && optimal->GetTuple1(0);
    b.Bound =
      bound && bound->GetNumberOfTuples() > 0 ? std::max(b.Bound, bound->GetTuple1(0)) : b.Bound;
  }
  return b;
}

Tables GetTables(const Report& r, vtkPolyData* c)
{
  vtkFieldData* fd = (r.Topology ? r.Topology : c)->GetFieldData();
  vtkCellData* cd = c->GetCellData();
  vtkFieldData* pd = c->GetFieldData();
  return { fd->GetArray(ArrayNames::Genus), fd->GetArray(ArrayNames::BoundaryLoops),
    fd->GetArray(ArrayNames::EulerCharacteristic), fd->GetArray(ArrayNames::ComponentValid),
    cd->GetArray(ArrayNames::Component), cd->GetArray(ArrayNames::EdgeCount),
    cd->GetArray(ArrayNames::Length), cd->GetArray(ArrayNames::GeneratorEdge),
    cd->GetArray(ArrayNames::BoundaryLoop), cd->GetArray(ArrayNames::PairId),
    cd->GetArray(ArrayNames::PairedCycleId), cd->GetArray(ArrayNames::SourceSet),
    pd->GetArray(ArrayNames::IntersectionMatrix), pd->GetArray(ArrayNames::CanonicalSchema),
    pd->GetArray(ArrayNames::Merged),
    vtkStringArray::SafeDownCast(fd->GetAbstractArray(ArrayNames::Repairs)),
    vtkStringArray::SafeDownCast(pd->GetAbstractArray(ArrayNames::MergeReason)),
    cd->GetArray(ArrayNames::LoopType), cd->GetArray(ArrayNames::WeightedLength) };
}

/** HandleTunnel.h's LoopType values by name. */
const char* LoopTypeWord(double value)
{
  static const char* names[] = { "handle", "tunnel", "mixed", "trivial" };
  const int v = static_cast<int>(value);
  return v >= 0 && v <= 3 ? names[v] : "unclassified";
}

double Value(vtkDataArray* a, vtkIdType i, double fallback = -1)
{
  return a && i < a->GetNumberOfTuples() ? a->GetTuple1(i) : fallback;
}

std::string JsonString(const std::string& s)
{
  std::ostringstream o;
  o << '"';
  for (char ch : s)
  {
    if (ch == '"' || ch == '\\')
    {
      o << '\\' << ch;
    }
    else if (static_cast<unsigned char>(ch) < 0x20)
    {
      o << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(ch)
        << std::dec;
    }
    else
    {
      o << ch;
    }
  }
  o << '"';
  return o.str();
}

vtkIdType CyclesOf(const Tables& t, vtkIdType comp, vtkIdType ncells)
{
  vtkIdType n = 0;
  for (vtkIdType i = 0; i < ncells; ++i)
  {
    n += static_cast<vtkIdType>(Value(t.Component, i)) == comp ? 1 : 0;
  }
  return n;
}

void PrintCycle(std::ostream& os, const Tables& t, vtkIdType i, const Report& r)
{
  os << "  cycle " << i << ": " << Value(t.EdgeCount, i) << " edges, length "
     << std::setprecision(6) << Value(t.Length, i);
  if (Value(t.Boundary, i, 0) != 0)
  {
    os << " (boundary loop)";
  }
  else if (t.Generator)
  {
    const double* g = t.Generator->GetTuple2(i);
    os << ", generator edge " << static_cast<long long>(g[0]) << "-"
       << static_cast<long long>(g[1]);
  }
  const double length = Value(t.Length, i);
  const double weighted = Value(t.WeightedLength, i, length);
  if (std::abs(weighted - length) > 1e-12 * std::max(1.0, length))
  {
    os << ", weighted length " << weighted;
  }
  if (t.PairId)
  {
    os << ", pair " << Value(t.PairId, i) << " with cycle " << Value(t.Partner, i);
  }
  if (t.Source && t.Merged)
  {
    os << ", from the " << r.SetNames[Value(t.Source, i) == 0 ? 0 : 1] << " set";
  }
  if (t.LoopType)
  {
    os << ", " << LoopTypeWord(Value(t.LoopType, i)) << " loop";
  }
  os << "\n";
}

/** --curvature's choice per component (CombinedBasis.h): empty when the run made none. */
std::vector<std::string> CurvatureSelections(vtkPolyData* cycles)
{
  static const char* words[] = { "combined", "nearer", "euclidean" };
  std::vector<std::string> out;
  vtkDataArray* a = cycles->GetFieldData()->GetArray(ArrayNames::CurvatureSelection);
  for (vtkIdType i = 0; a != nullptr && i < a->GetNumberOfTuples(); ++i)
  {
    const int v = static_cast<int>(a->GetTuple1(i));
    out.push_back(v >= 0 && v <= 2 ? words[v] : "unknown");
  }
  return out;
}

StageTime Total(const StageTimes& stages)
{
  StageTime total;
  total.Name = "total";
  for (const StageTime& t : stages)
  {
    total.Seconds += t.Seconds;
    total.CpuSeconds += t.CpuSeconds;
    total.MinorFaults += t.MinorFaults;
  }
  return total;
}

/** The time line (read, the computation, write), or with --verbose every stage. */
void PrintTimes(std::ostream& os, const Report& r)
{
  if (r.Stages.empty())
  {
    return;
  }
  const double mib = static_cast<double>(r.PeakMemoryBytes) / (1024.0 * 1024.0);
  os << std::fixed;
  if (!r.Verbose)
  {
    // read, the chain's stages as "cycles", write
    double cycles = 0.0;
    os << "time:";
    for (const StageTime& t : r.Stages)
    {
      if (t.Name == StageNames::Read || t.Name == StageNames::Write)
      {
        if (t.Name == StageNames::Write)
        {
          os << " cycles " << std::setprecision(3) << cycles << " s";
        }
        os << " " << t.Name << " " << std::setprecision(3) << t.Seconds << " s";
      }
      else
      {
        cycles += t.Seconds;
      }
    }
    os << ", peak memory " << std::setprecision(0) << mib << " MiB" << std::defaultfloat << "\n";
    return;
  }
  os << "stages: wall s, CPU s (user + system, all threads), minor page faults\n";
  StageTimes rows = r.Stages;
  rows.push_back(Total(r.Stages));
  rows.push_back(r.Whole);
  for (const StageTime& t : rows)
  {
    os << "  " << std::left << std::setw(30) << t.Name << std::right << std::setprecision(3)
       << std::setw(9) << t.Seconds << std::setw(9) << t.CpuSeconds << std::setw(10)
       << t.MinorFaults << "\n";
  }
  os << "peak memory " << std::setprecision(1) << mib << " MiB";
  if (!r.Parallel.empty())
  {
    os << ", parallel loops: " << r.Parallel;
  }
  os << std::defaultfloat << "\n";
}

/** "seconds" (wall time by stage, their total, and the whole run from the start of main,
 * which the stages do not fill: option parsing, checks, messages) and "performance" (every
 * stage's wall and CPU time and page faults, the whole run's, peak memory, the parallel
 * backend), one line each. */
/** Issue 12: the cross field's solve and, per component, its mode and Poincare-Hopf sums
 * (real faces + boundary loops = 4 (2 - 2 genus), in quarter turns). */
void PrintFieldText(std::ostream& os, const CrossFieldSummary& f)
{
  os << "cross field: " << f.Solver << " solver, " << f.SolverIterations
     << " conjugate gradient iterations";
  if (f.Solver != "cholesky")
  {
    os << ", relative residual " << std::setprecision(3) << f.SolverResidual << std::defaultfloat;
  }
  if (f.SolverLevels > 0)
  {
    os << ", " << f.SolverLevels << " multigrid levels";
  }
  os << (f.SolverConverged ? "" : " (NOT converged)") << "\n";
  for (size_t c = 0; c < f.Components.size(); ++c)
  {
    const CrossFieldSummary::Component& k = f.Components[c];
    os << "  component " << c << ": " << k.Mode << ", " << k.SingularFaces
       << " singular faces, index sum " << k.IndexSum << " + boundary " << k.BoundaryIndexSum
       << " = " << k.IndexSum + k.BoundaryIndexSum
       << " quarter turns (Poincare-Hopf: " << k.ExpectedIndexSum << ")";
    if (k.Mode == "smoothest" || k.Mode == "isotropic")
    {
      os << ", " << k.PowerIterations << " inverse power iterations"
         << (k.Converged ? "" : " (NOT converged)");
    }
    os << "\n";
  }
}

void PrintJsonField(std::ostream& os, const CrossFieldSummary& f)
{
  Id singular = 0;
  for (const CrossFieldSummary::Component& k : f.Components)
  {
    singular += k.SingularFaces;
  }
  os << "  \"cross_field\": {\"solver\": " << JsonString(f.Solver)
     << ", \"solver_iterations\": " << f.SolverIterations
     << ", \"solver_residual\": " << f.SolverResidual
     << ", \"solver_converged\": " << (f.SolverConverged ? "true" : "false")
     << ", \"multigrid_levels\": " << f.SolverLevels << ", \"singular_faces\": " << singular
     << ", \"components\": [";
  for (size_t c = 0; c < f.Components.size(); ++c)
  {
    const CrossFieldSummary::Component& k = f.Components[c];
    os << (c ? ", " : "") << "{\"component\": " << c << ", \"mode\": " << JsonString(k.Mode)
       << ", \"singular_faces\": " << k.SingularFaces << ", \"index_sum\": " << k.IndexSum
       << ", \"boundary_index_sum\": " << k.BoundaryIndexSum
       << ", \"expected_index_sum\": " << k.ExpectedIndexSum
       << ", \"power_iterations\": " << k.PowerIterations
       << ", \"converged\": " << (k.Converged ? "true" : "false") << "}";
  }
  os << "]},\n";
}

void PrintJsonTimes(std::ostream& os, const Report& r)
{
  const StageTime total = Total(r.Stages);
  os << "  \"seconds\": {";
  for (const StageTime& t : r.Stages)
  {
    os << JsonString(t.Name) << ": " << t.Seconds << ", ";
  }
  os << "\"total\": " << total.Seconds << ", \"whole\": " << r.Whole.Seconds
     << "},\n  \"performance\": {\"stages\": [";
  for (size_t i = 0; i < r.Stages.size(); ++i)
  {
    const StageTime& t = r.Stages[i];
    os << (i ? ", " : "") << "{\"name\": " << JsonString(t.Name) << ", \"seconds\": " << t.Seconds
       << ", \"cpu_seconds\": " << t.CpuSeconds << ", \"minor_page_faults\": " << t.MinorFaults
       << "}";
  }
  os << "], \"cpu_seconds\": " << total.CpuSeconds
     << ", \"minor_page_faults\": " << total.MinorFaults
     << ", \"whole_seconds\": " << r.Whole.Seconds
     << ", \"whole_cpu_seconds\": " << r.Whole.CpuSeconds
     << ", \"whole_minor_page_faults\": " << r.Whole.MinorFaults
     << ", \"peak_memory_bytes\": " << r.PeakMemoryBytes
     << ", \"parallel\": " << JsonString(r.Parallel) << "}\n";
}

} // namespace

void PrintText(std::ostream& os, const Report& r, vtkPolyData* cycles)
{
  const Tables t = GetTables(r, cycles);
  const vtkIdType ncomp = t.Genus ? t.Genus->GetNumberOfTuples() : 0;
  const vtkIdType ncells = cycles->GetNumberOfCells();
  os << r.Input << ": " << r.Points << " points, " << r.Faces << " faces, " << ncomp
     << (ncomp == 1 ? " component\n" : " components\n");
  for (vtkIdType c = 0; c < ncomp; ++c)
  {
    os << "component " << c << ": ";
    if (Value(t.Valid, c) == 0)
    {
      os << "skipped (not a valid surface, see the errors above)\n";
      continue;
    }
    os << "genus " << Value(t.Genus, c) << ", " << Value(t.Loops, c)
       << " boundary loops, Euler characteristic " << Value(t.Chi, c) << ", "
       << CyclesOf(t, c, ncells) << " cycles\n";
    for (vtkIdType i = 0; i < ncells; ++i)
    {
      if (static_cast<vtkIdType>(Value(t.Component, i)) == c)
      {
        PrintCycle(os, t, i, r);
      }
    }
  }
  if (t.Canonical)
  {
    os << "pairing: " << (Value(t.Canonical, 0) != 0 ? "canonical schema" : "perfect matching")
       << "\n";
  }
  if (t.Merged)
  {
    os << "merge: "
       << (Value(t.Merged, 0) != 0
              ? r.SetNames[0] + " and " + r.SetNames[1] + " sets merged into one basis"
              : std::string("not merged, the output is the ") +
                r.SetNames[Value(cycles->GetFieldData()->GetArray(ArrayNames::FallbackSet), 0) == 1
                    ? 1
                    : 0] +
                " set unchanged");
    if (t.MergeReason && t.MergeReason->GetNumberOfValues() > 0 &&
      !t.MergeReason->GetValue(0).empty())
    {
      os << " (" << t.MergeReason->GetValue(0) << ")";
    }
    os << "\n";
  }
  const std::vector<std::string> selections = CurvatureSelections(cycles);
  if (!selections.empty())
  {
    // The guard of CombinedBasis.h: "euclidean" is the fall-back to the plain shortest basis.
    os << "curvature selection per component:";
    for (const std::string& w : selections)
    {
      os << " " << w;
    }
    os << " (combined: the greedy over the candidates of all metrics; nearer: the nearer-metric "
          "shortest basis; "
          "euclidean: the Euclidean shortest basis, nothing routed better within "
       << CombinedBasisOptions().MaxLengthRatio << "x its length)\n";
  }
  const BasisSummary basis = SummarizeBasis(r, cycles);
  if (basis.Known)
  {
    os << "basis: "
       << (basis.Combined
              ? "combined (greedy over the Euclidean, nearer- and line-metric candidates)"
              : !basis.Shortest ? "paper (the best cycles of one spanning tree, Sec. 3)"
              : basis.Optimal   ? "shortest (proven optimal)"
                                : "shortest (certified: total at most ")
       << (basis.Shortest && !basis.Optimal ? std::to_string(basis.Bound) + " x the optimum)" : "")
       << "\n";
  }
  for (vtkIdType i = 0; t.Repairs && i < t.Repairs->GetNumberOfValues(); ++i)
  {
    os << "repaired: " << t.Repairs->GetValue(i) << "\n";
  }
  CycleAlignment angles;
  if (CycleAngles(cycles, angles))
  {
    os << "alignment: route angle " << std::fixed << std::setprecision(1) << angles.Route.Angle
       << " deg, edge angle " << angles.Edge.Angle << " deg (against the run's frame)"
       << std::defaultfloat << "\n";
  }
  if (r.Field && r.Verbose)
  {
    PrintFieldText(os, *r.Field);
  }
  PrintTimes(os, r);
}

void PrintJson(std::ostream& os, const Report& r, vtkPolyData* cycles)
{
  const Tables t = GetTables(r, cycles);
  const vtkIdType ncomp = t.Genus ? t.Genus->GetNumberOfTuples() : 0;
  const vtkIdType ncells = cycles->GetNumberOfCells();
  os << std::setprecision(10);
  os << "{\n  \"input\": " << JsonString(r.Input) << ",\n  \"points\": " << r.Points
     << ",\n  \"faces\": " << r.Faces << ",\n  \"components\": [";
  for (vtkIdType c = 0; c < ncomp; ++c)
  {
    os << (c ? ",\n" : "\n") << "    {\"id\": " << c
       << ", \"valid\": " << (Value(t.Valid, c) != 0 ? "true" : "false")
       << ", \"genus\": " << Value(t.Genus, c) << ", \"boundary_loops\": " << Value(t.Loops, c)
       << ", \"euler_characteristic\": " << Value(t.Chi, c)
       << ", \"cycles\": " << CyclesOf(t, c, ncells) << "}";
  }
  os << (ncomp ? "\n  ],\n" : "],\n") << "  \"cycles\": [";
  for (vtkIdType i = 0; i < ncells; ++i)
  {
    const double* g = t.Generator ? t.Generator->GetTuple2(i) : nullptr;
    os << (i ? ",\n" : "\n") << "    {\"id\": " << i << ", \"component\": " << Value(t.Component, i)
       << ", \"edges\": " << Value(t.EdgeCount, i) << ", \"length\": " << Value(t.Length, i)
       << ", \"weighted_length\": " << Value(t.WeightedLength, i, Value(t.Length, i))
       << ", \"boundary_loop\": " << (Value(t.Boundary, i, 0) != 0 ? "true" : "false")
       << ", \"generator_edge\": [" << static_cast<long long>(g ? g[0] : -1) << ", "
       << static_cast<long long>(g ? g[1] : -1) << "]";
    if (t.PairId)
    {
      os << ", \"pair\": " << Value(t.PairId, i) << ", \"paired_cycle\": " << Value(t.Partner, i);
    }
    if (t.Source)
    {
      os << ", \"source_set\": " << Value(t.Source, i);
    }
    if (t.LoopType)
    {
      os << ", \"loop_type\": " << JsonString(LoopTypeWord(Value(t.LoopType, i)));
    }
    os << "}";
  }
  os << (ncells ? "\n  ],\n" : "],\n");
  if (t.Matrix)
  {
    os << "  \"intersection_matrix\": [";
    for (vtkIdType i = 0; i < t.Matrix->GetNumberOfTuples(); ++i)
    {
      os << (i ? ", " : "") << "[";
      for (int j = 0; j < t.Matrix->GetNumberOfComponents(); ++j)
      {
        os << (j ? ", " : "") << t.Matrix->GetComponent(i, j);
      }
      os << "]";
    }
    os << "],\n";
  }
  if (t.Canonical)
  {
    os << "  \"canonical_schema\": " << (Value(t.Canonical, 0) != 0 ? "true" : "false") << ",\n";
  }
  if (t.Merged)
  {
    os << "  \"merged\": " << (Value(t.Merged, 0) != 0 ? "true" : "false") << ",\n";
    vtkDataArray* fallback = cycles->GetFieldData()->GetArray(ArrayNames::FallbackSet);
    if (Value(t.Merged, 0) == 0 && fallback != nullptr && fallback->GetNumberOfTuples() > 0)
    {
      // Which input set came out unchanged (Sec. 4.2 found no mixed basis).
      os << "  \"merge_fallback_set\": " << JsonString(r.SetNames[Value(fallback, 0) == 1 ? 1 : 0])
         << ",\n";
    }
    os << "  \"merged_sets\": [" << JsonString(r.SetNames[0]) << ", " << JsonString(r.SetNames[1])
       << "],\n";
  }
  const std::vector<std::string> selections = CurvatureSelections(cycles);
  if (!selections.empty())
  {
    os << "  \"curvature_selection\": [";
    for (size_t k = 0; k < selections.size(); ++k)
    {
      os << (k ? ", " : "") << JsonString(selections[k]);
    }
    os << "],\n";
  }
  CycleAlignment angles;
  if (CycleAngles(cycles, angles))
  {
    os << "  \"route_angle\": " << angles.Route.Angle
       << ",\n  \"edge_angle\": " << angles.Edge.Angle << ",\n";
  }
  if (r.Field)
  {
    PrintJsonField(os, *r.Field);
  }
  const BasisSummary basis = SummarizeBasis(r, cycles);
  if (basis.Known)
  {
    os << "  \"basis\": "
       << (basis.Combined      ? "\"combined\""
              : basis.Shortest ? "\"shortest\""
                               : "\"paper\"")
       << ",\n  \"basis_optimal\": "
       << (basis.Shortest ? (basis.Optimal ? "true" : "false") : "null")
       << ",\n  \"basis_bound\": ";
    if (basis.Shortest && std::isfinite(basis.Bound))
    {
      os << basis.Bound;
    }
    else
    {
      os << "null";
    }
    os << ",\n";
  }
  os << "  \"problems\": [";
  for (size_t i = 0; i < r.Problems.size(); ++i)
  {
    os << (i ? ", " : "") << JsonString(r.Problems[i]);
  }
  os << "],\n  \"repairs\": [";
  for (vtkIdType i = 0; t.Repairs && i < t.Repairs->GetNumberOfValues(); ++i)
  {
    os << (i ? ", " : "") << JsonString(t.Repairs->GetValue(i));
  }
  os << "],\n  \"notes\": [";
  for (size_t i = 0; i < r.Notes.size(); ++i)
  {
    os << (i ? ", " : "") << JsonString(r.Notes[i]);
  }
  os << "],\n";
  PrintJsonTimes(os, r);
  os << "}\n";
}

void PrintJsonError(std::ostream& os, const std::string& input, const std::string& error)
{
  os << "{\n  \"input\": " << JsonString(input) << ",\n  \"error\": " << JsonString(error)
     << "\n}\n";
}

} // namespace cli
} // namespace curvaturecycles
