// SPDX-License-Identifier: BSD-3-Clause
#include "CliOptions.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace curvaturecycles
{
namespace cli
{

namespace
{

/** A value of a flag that takes one of a few words. */
template<typename T>
struct Word
{
  const char* Name;
  T Value;
};

const Word<TreeKind> Trees[] = { { "mst", TreeKind::MinimumSpanning },
  { "bfs", TreeKind::BreadthFirst }, { "spt", TreeKind::ShortestPath } };
const Word<CurvatureFrameOptions::Estimator> Estimators[] = {
  { "tensor", CurvatureFrameOptions::Estimator::CurvatureTensor },
  { "covariance", CurvatureFrameOptions::Estimator::NormalCovariance }
};
const Word<CurvatureFrameOptions::Smoothing> FieldSmoothings[] = {
  { "laplacian", CurvatureFrameOptions::Smoothing::Laplacian },
  { "optimal", CurvatureFrameOptions::Smoothing::GloballyOptimal }
};
const Word<CycleLength> Lengths[] = { { "hops", CycleLength::Hops },
  { "geometric", CycleLength::Geometric }, { "weighted", CycleLength::Weighted } };
const Word<SelectionMethod> Selections[] = { { "matroid", SelectionMethod::Matroid },
  { "paper", SelectionMethod::RepeatedBridges } };
const Word<BasisMethod> Bases[] = { { "paper", BasisMethod::TreeCotree },
  { "shortest", BasisMethod::Shortest } };
const Word<bool> LoopSets[] = { { "fundamental", false }, { "handle-tunnel", true } };
const Word<LoopKinds> Kinds[] = { { "both", LoopKinds::HandlesAndTunnels },
  { "handles", LoopKinds::Handles }, { "tunnels", LoopKinds::Tunnels } };

/** --weights: the tree's own weights (no field) or a curvature field (Sec. 5). */
struct WeightsWord
{
  ChainOptions::Field Field;
  WeightMode Mode;
  bool operator==(const WeightsWord& other) const
  {
    // A field's weights do not depend on the mode (the mode is for no field).
    return this->Field == other.Field &&
      (this->Field != ChainOptions::Field::None || this->Mode == other.Mode);
  }
};
const Word<WeightsWord> WeightWords[] = { { "uniform",
                                            { ChainOptions::Field::None, WeightMode::Uniform } },
  { "length", { ChainOptions::Field::None, WeightMode::EdgeLength } },
  { "min", { ChainOptions::Field::Minimum, WeightMode::EdgeLength } },
  { "max", { ChainOptions::Field::Maximum, WeightMode::EdgeLength } },
  { "nearer", { ChainOptions::Field::Nearer, WeightMode::EdgeLength } } };

template<typename T, size_t N>
bool SetWord(const Word<T> (&words)[N], const char* text, T& target)
{
  for (const Word<T>& w : words)
  {
    if (std::string(text) == w.Name)
    {
      target = w.Value;
      return true;
    }
  }
  return false;
}

template<typename T, size_t N>
std::string NameOf(const Word<T> (&words)[N], T value)
{
  for (const Word<T>& w : words)
  {
    if (w.Value == value)
    {
      return w.Name;
    }
  }
  return "";
}

/** A number as --help shows it: 0.0625, 1e-9, 0.1. */
std::string Show(double value)
{
  std::ostringstream s;
  s << value;
  std::string text = s.str();
  const auto e = text.find("e-0");
  return e == std::string::npos ? text : text.erase(e + 2, 1);
}

/** A whole number of all of `text` in [lo, hi]. */
bool ParseCount(const char* text, long long lo, long long hi, long long& value)
{
  double v = 0.0;
  if (!ParseNumber(text, v) || !(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) ||
    v != std::floor(v))
  {
    return false;
  }
  value = static_cast<long long>(v);
  return true;
}

/**
 * One flag: its spellings, the value it takes ("" for a switch), its help (lines split by
 * '\n'), what it does, and the default --help shows (from the core's structs; null: none).
 * `value` is null for a switch and for an optional value that is absent.
 */
struct Flag
{
  const char* Names;
  const char* Value;
  const char* Help;
  bool (*Apply)(Options& o, const char* value, std::string& error);
  std::string (*Default)(const Options& o);
  bool OptionalValue = false;
};

bool Refuse(std::string& error, const std::string& why)
{
  error = why;
  return false;
}

const Flag Flags[] = {
  { "-o, --output", "FILE",
    "cycles as closed polylines, .vtp (XML) or .vtk (legacy); without\n"
    "-o an existing cycles.vtp is kept, not replaced (see --force)",
    [](Options& o, const char* v, std::string&)
    {
      o.Output = v;
      o.OutputGiven = true;
      return true;
    },
    [](const Options& o) { return o.Output; } },
  { "--force", "", "without -o, replace an existing cycles.vtp",
    [](Options& o, const char*, std::string&)
    {
      o.Force = true;
      return true;
    },
    nullptr },
  { "--edges", "FILE",
    "tree-cotree decomposition, one line per edge with EdgeRole\n"
    "(.vtp or .vtk)",
    [](Options& o, const char* v, std::string&)
    {
      o.Edges = v;
      return true;
    },
    nullptr },
  { "--tree", "mst|bfs|spt",
    "spanning tree: minimum spanning tree on the weights, breadth\n"
    "first, or shortest paths (by length; with min|max by\n"
    "length * ({epsilon} + weight): no spirals, less aligned)",
    [](Options& o, const char* v, std::string&) { return SetWord(Trees, v, o.Chain.Cycles.Tree); },
    [](const Options& o) { return NameOf(Trees, o.Chain.Cycles.Tree); } },
  { "--weights", "uniform|length|min|max|nearer",
    "edge weights for the minimum spanning tree: none, edge\n"
    "length, or the angle to the minimum / maximum principal\n"
    "curvature direction (paper Sec. 5); nearer: anisotropy x the\n"
    "angle to the nearer of the two + (1 - anisotropy) x pi/8\n"
    "(issue 12; with --basis shortest the curvature-aware basis)",
    [](Options& o, const char* v, std::string&)
    {
      WeightsWord w{ o.Chain.Weighting, o.Chain.Cycles.Weights };
      if (!SetWord(WeightWords, v, w))
      {
        return false;
      }
      o.Chain.Weighting = w.Field;
      o.Chain.Cycles.Weights = w.Mode;
      return true;
    },
    [](const Options& o) {
      return NameOf(WeightWords, WeightsWord{ o.Chain.Weighting, o.Chain.Cycles.Weights });
    } },
  { "--estimator", "tensor|covariance",
    "principal directions for min|max: per-face curvature tensor\n"
    "or the paper's normal covariance",
    [](Options& o, const char* v, std::string&)
    { return SetWord(Estimators, v, o.Chain.Frame.Method); },
    [](const Options& o) { return NameOf(Estimators, o.Chain.Frame.Method); } },
  { "--smoothing", "N", "line-field smoothing iterations for min|max",
    [](Options& o, const char* v, std::string& error)
    {
      long long n = 0;
      if (!ParseCount(v, 0, 100000, n))
      {
        return Refuse(error, "--smoothing needs a number of iterations (0 to 100000)");
      }
      o.Chain.Frame.SmoothingIterations = static_cast<int>(n);
      return true;
    },
    [](const Options& o) { return std::to_string(o.Chain.Frame.SmoothingIterations); } },
  { "--field", "laplacian|optimal",
    "line field for min|max: the paper's Laplacian passes, or the\n"
    "globally optimal cross field (Knoppel et al. 2013) whose\n"
    "singularities, counted by index, are the hubs",
    [](Options& o, const char* v, std::string&)
    { return SetWord(FieldSmoothings, v, o.Chain.Frame.FieldSmoothing); },
    [](const Options& o) { return NameOf(FieldSmoothings, o.Chain.Frame.FieldSmoothing); } },
  { "--field-alignment", "A",
    "--field optimal: fidelity to the curvature tensor against\n"
    "smoothness, 0 (smoothest) to 1 (the tensor's own directions)",
    [](Options& o, const char* v, std::string& error)
    {
      double a = 0.0;
      if (!ParseNumber(v, a) || !(a >= 0.0 && a <= 1.0))
      {
        return Refuse(error, "--field-alignment needs a number from 0 to 1");
      }
      o.Chain.Frame.CrossField.FieldAlignment = a;
      return true;
    },
    [](const Options& o) { return Show(o.Chain.Frame.CrossField.FieldAlignment); } },
  { "--pair", "", "pair complementary cycles (paper Sec. 4.1): PairId, matrix",
    [](Options& o, const char*, std::string&)
    {
      o.Chain.Pair = true;
      return true;
    },
    nullptr },
  { "--merge", "",
    "compute min and max cycle sets and merge them into one basis\n"
    "of complementary pairs (paper Sec. 4.2)",
    [](Options& o, const char*, std::string&)
    {
      o.Merge = true;
      return true;
    },
    nullptr },
  { "--partners", "shortest",
    "with --weights min|max: keep, per complementary pair, one\n"
    "cycle of the weighted set and take its partner from the\n"
    "shortest-path cycles (the Sec. 4.2 merge of the two sets)",
    [](Options& o, const char* v, std::string&)
    {
      o.ShortestPartners = std::string(v) == "shortest";
      return o.ShortestPartners;
    },
    nullptr },
  { "--loops", "fundamental|handle-tunnel",
    "loops written: the fundamental cycles, or g handle and g\n"
    "tunnel loops per closed component, told apart by linking\n"
    "numbers (LoopType: 0 handle, 1 tunnel)",
    [](Options& o, const char* v, std::string&) { return SetWord(LoopSets, v, o.HandleTunnel); },
    [](const Options& o) { return NameOf(LoopSets, o.HandleTunnel); } },
  { "--remove-handles", "SIZE",
    "first cut every handle or tunnel loop shorter than SIZE\n"
    "and cap both sides (topological noise: genus drops by one\n"
    "per loop); the loops are then those of the repaired surface",
    [](Options& o, const char* v, std::string& error)
    {
      double size = 0.0;
      if (!ParseNumber(v, size) || !(size > 0.0 && size <= std::numeric_limits<double>::max()))
      {
        return Refuse(error, "--remove-handles needs a positive length");
      }
      o.Removal.MaximumLoopLength = size;
      return true;
    },
    nullptr },
  { "--remove-kinds", "both|handles|tunnels", "which loops --remove-handles cuts",
    [](Options& o, const char* v, std::string&) { return SetWord(Kinds, v, o.Removal.Kinds); },
    [](const Options& o) { return NameOf(Kinds, o.Removal.Kinds); } },
  { "--repaired", "FILE", "where --remove-handles writes the repaired surface (.vtp)",
    [](Options& o, const char* v, std::string&)
    {
      o.Repaired = v;
      return true;
    },
    [](const Options& o) { return o.Repaired; } },
  { "--cut", "FILE",
    "cut the surface open along the loops written into one disk\n"
    "per component (.vtp: vtkOriginalPointIds, SeamLength)",
    [](Options& o, const char* v, std::string&)
    {
      o.Cut = v;
      return true;
    },
    nullptr },
  { "--png", "FILE", "render the surface and the cycles (tubes, colored by pair)",
    [](Options& o, const char* v, std::string&)
    {
      o.Png = v;
      return true;
    },
    nullptr },
  { "--views", "auto|N",
    "panels of the --png picture, side by side, out of the views\n"
    "from above, below, front, back, left, right: auto takes\n"
    "the one showing most cycles, then the one showing most of\n"
    "those still hidden, until every cycle shows; N: the first\n"
    "N of that list (1 to 6)",
    [](Options& o, const char* v, std::string& error)
    {
      long long n = 0;
      if (std::string(v) != "auto" && !ParseCount(v, 1, 6, n))
      {
        return Refuse(error, "--views needs auto or a number of views from 1 to 6");
      }
      o.Views = static_cast<int>(n);
      return true;
    },
    [](const Options& o) { return o.Views == 0 ? std::string("auto") : std::to_string(o.Views); } },
  { "--length", "hops|geometric|weighted",
    "how candidate cycles are measured: edges, length, or the\n"
    "sum of length * ({epsilon} + weight) over the cycle",
    [](Options& o, const char* v, std::string&)
    { return SetWord(Lengths, v, o.Chain.Cycles.Length); },
    [](const Options& o) { return NameOf(Lengths, o.Chain.Cycles.Length); } },
  { "--epsilon", "E",
    "epsilon of the edge cost length * (E + weight) used by\n"
    "--length weighted and by --tree spt with min|max",
    [](Options& o, const char* v, std::string& error)
    {
      double e = 0.0;
      if (!ParseNumber(v, e) || !(e >= 1e-12 && e <= std::numeric_limits<double>::max()))
      {
        return Refuse(error, "--epsilon needs a positive number (1e-12 or more)");
      }
      o.Chain.Cycles.WeightEpsilon = e;
      return true;
    },
    [](const Options& o) { return Show(o.Chain.Cycles.WeightEpsilon); } },
  { "--tolerance", "T",
    "weight tolerance of the minimum spanning tree, a fraction of\n"
    "the weight range: near-equal weights tie and go to the edge\n"
    "nearest the root, so no tree path winds (0 = exact)",
    [](Options& o, const char* v, std::string& error)
    {
      double t = 0.0;
      if (!ParseNumber(v, t) || !(t >= 0.0 && t <= std::numeric_limits<double>::max()))
      {
        return Refuse(error, "--tolerance needs a number >= 0");
      }
      o.Chain.Cycles.WeightTolerance = t;
      return true;
    },
    [](const Options& o) { return Show(o.Chain.Cycles.WeightTolerance); } },
  { "--selection", "matroid|paper",
    "generator selection: O(n log n) matroid greedy or the\n"
    "paper's O(gn) repeated bridge removal (same result)",
    [](Options& o, const char* v, std::string&)
    { return SetWord(Selections, v, o.Chain.Cycles.Selection); },
    [](const Options& o) { return NameOf(Selections, o.Chain.Cycles.Selection); } },
  { "--curvature", "",
    "the recommended curvature-aware cycles: one greedy over the\n"
    "candidates of the Euclidean and the nearer-metric shortest\n"
    "bases, ranked by length and route angle; never longer than\n"
    "1.25x the Euclidean shortest basis nor routed worse in the\n"
    "field (else that basis is returned, the report says so);\n"
    "not with --merge, --partners or other --weights / --basis",
    [](Options& o, const char*, std::string&)
    {
      o.Curvature = true;
      return true;
    },
    nullptr },
  { "--basis", "paper|shortest",
    "which basis: the paper's best cycles of one spanning tree, or\n"
    "the shortest homology basis (Erickson-Whittlesey) in the\n"
    "metric of the weights (with min|max: length * ({epsilon} +\n"
    "weight); --merge merges the min and max shortest bases)",
    [](Options& o, const char* v, std::string&) { return SetWord(Bases, v, o.Chain.Basis.Method); },
    [](const Options& o) { return NameOf(Bases, o.Chain.Basis.Method); } },
  { "--basis-tolerance", "T",
    "--basis shortest: 0 = exact (proven optimal), T > 0 = faster,\n"
    "total at most (1 + 2T) x optimum (basis_bound: the ratio proved)",
    [](Options& o, const char* v, std::string& error)
    {
      double t = 0.0;
      if (!ParseNumber(v, t) || !(t >= 0.0 && t <= std::numeric_limits<double>::max()))
      {
        return Refuse(error, "--basis-tolerance needs a number >= 0");
      }
      o.Chain.Basis.Shortest.Tolerance = t;
      return true;
    },
    [](const Options& o) { return Show(o.Chain.Basis.Shortest.Tolerance); } },
  { "--no-tighten", "", "keep the raw tree cycles",
    [](Options& o, const char*, std::string&)
    {
      o.Chain.Cycles.Tighten = false;
      return true;
    },
    nullptr },
  { "--no-wider-tightening", "", "only the paper's triangle shortcut",
    [](Options& o, const char*, std::string&)
    {
      o.Chain.Cycles.WiderTightening = false;
      return true;
    },
    nullptr },
  { "--boundary-generators", "", "also output b-1 boundary loops per bounded component",
    [](Options& o, const char*, std::string&)
    {
      o.Chain.Cycles.BoundaryGenerators = true;
      return true;
    },
    nullptr },
  { "--root", "ID", "root the tree of ID's component at point ID",
    [](Options& o, const char* v, std::string& error)
    {
      long long root = 0;
      if (!ParseCount(v, 0, std::numeric_limits<long long>::max() / 2, root))
      {
        return Refuse(error, "--root needs a non-negative point id");
      }
      o.Chain.RootPoint = root;
      return true;
    },
    nullptr },
  { "--merge-points", "[TOL]",
    "repair: glue points closer than TOL times the bounding-box\n"
    "diagonal (default {mergetolerance}; 0: identical points only), e.g. the\n"
    "unmerged seams of parametric surfaces",
    [](Options& o, const char* v, std::string& error)
    {
      o.Chain.Prepare.MergePoints = true;
      double tolerance = 0.0;
      if (v != nullptr)
      {
        if (!ParseNumber(v, tolerance) || !(tolerance >= 0.0 && tolerance <= 1.0))
        {
          return Refuse(error, "--merge-points needs a tolerance from 0 to 1");
        }
        o.Chain.Prepare.MergeTolerance = tolerance;
      }
      return true;
    },
    nullptr, true },
  { "--split-non-manifold", "",
    "repair: give each fan of faces at a point its own copy, so\n"
    "non-manifold components become manifold pieces",
    [](Options& o, const char*, std::string&)
    {
      o.Chain.Prepare.SplitNonManifold = true;
      return true;
    },
    nullptr },
  { "--json", "", "print the report as JSON on stdout",
    [](Options& o, const char*, std::string&)
    {
      o.Json = true;
      return true;
    },
    nullptr },
  { "--verbose", "",
    "report every stage: wall and CPU seconds, page faults, and\n"
    "the peak memory (in the text report, or always in --json)",
    [](Options& o, const char*, std::string&)
    {
      o.Verbose = true;
      return true;
    },
    nullptr },
  { "--version", "", "print the version",
    [](Options& o, const char*, std::string&)
    {
      o.Version = true;
      return true;
    },
    nullptr },
  { "-h, --help", "", "this text",
    [](Options& o, const char*, std::string&)
    {
      o.Help = true;
      return true;
    },
    nullptr },
};

const Flag* FindFlag(const std::string& arg)
{
  for (const Flag& flag : Flags)
  {
    std::istringstream names(flag.Names);
    for (std::string name; std::getline(names, name, ',');)
    {
      if (name.erase(0, name.find_first_not_of(' ')) == arg)
      {
        return &flag;
      }
    }
  }
  return nullptr;
}

/** The help of one flag, its lines aligned at column 25, the default after the last. */
std::string FlagHelp(const Flag& flag, const Options& defaults)
{
  const std::string head = std::string(flag.Names) + (*flag.Value ? " " : "") + flag.Value;
  std::string help = flag.Help;
  const std::pair<const char*, double> values[] = { { "{epsilon}",
                                                      defaults.Chain.Cycles.WeightEpsilon },
    { "{mergetolerance}", defaults.Chain.Prepare.MergeTolerance } };
  for (const auto& [placeholder, value] : values)
  {
    for (auto at = help.find(placeholder); at != std::string::npos; at = help.find(placeholder))
    {
      help.replace(at, std::string(placeholder).size(), Show(value));
    }
  }
  if (flag.Default != nullptr)
  {
    help += " [" + flag.Default(defaults) + "]";
  }
  std::string text = "  " + head;
  text += head.size() > 22 ? "\n" + std::string(25, ' ') : std::string(23 - head.size(), ' ');
  for (char c : help)
  {
    text += c == '\n' ? "\n" + std::string(25, ' ') : std::string(1, c);
  }
  return text + "\n";
}

} // namespace

std::string OutputFormat(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return ext == "vtp" || ext == "vtk" ? ext : "";
}

std::string Version()
{
  return std::string("curvature-cycles ") + CURVATURECYCLES_VERSION;
}

bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
  {
    return false;
  }
  value = v;
  return true;
}

std::string Usage()
{
  std::string text = "usage: curvature-cycles INPUT [options]\n"
                     "\n"
                     "Computes the 2g fundamental cycles of each genus-g component of a surface "
                     "mesh\n"
                     "(tree-cotree decomposition guided by edge weights, Diaz-Gutierrez, Eppstein "
                     "and\n"
                     "Gopi, 'Curvature Aware Fundamental Cycles'). INPUT: .vtp .vtk .obj .ply .stl "
                     ".off\n"
                     "\n"
                     "options:\n";
  const Options defaults;
  for (const Flag& flag : Flags)
  {
    text += FlagHelp(flag, defaults);
  }
  return text +
    "\n"
    "exit status: 0 success, 1 bad input or usage, 3 some components were skipped\n"
    "(non-manifold, non-orientable or non-finite; for --loops handle-tunnel and\n"
    "--remove-handles also bounded or self-intersecting; the others were processed). With\n"
    "--json, stdout is a JSON object in every case, with \"error\" when the run failed.\n";
}

namespace
{

/** After the flags: the sets --merge and --partners ask for, and what cannot combine. */
bool Finish(Options& o, std::string& error)
{
  if (o.Help || o.Version)
  {
    return true;
  }
  if (o.Input.empty())
  {
    return Refuse(error, "no input file given (see --help)");
  }
  const bool field = o.Chain.Weighting != ChainOptions::Field::None;
  if (o.ShortestPartners && (o.Merge || !field))
  {
    return Refuse(error, "--partners needs --weights min or max (and no --merge)");
  }
  if (o.Curvature)
  {
    if (o.Merge || o.ShortestPartners ||
      (o.Chain.Weighting != ChainOptions::Field::None &&
        o.Chain.Weighting != ChainOptions::Field::Nearer) ||
      o.Chain.Basis.Method != BasisMethod::TreeCotree)
    {
      return Refuse(error,
        "--curvature is the combined selection over the Euclidean and the nearer-metric "
        "shortest bases: it does not combine with --merge, "
        "--partners, --basis or another --weights");
    }
    WeightsWord w{ o.Chain.Weighting, o.Chain.Cycles.Weights };
    SetWord(WeightWords, "nearer", w);
    o.Chain.Weighting = w.Field;
    o.Chain.Cycles.Weights = w.Mode;
    o.Chain.Basis.Method = BasisMethod::Shortest;
    o.Chain.CombinedSelection = true;
  }
  // The decomposition is as big as the surface: made only when it is written.
  o.Chain.Decomposition = !o.Edges.empty();
  if (o.Merge)
  {
    // Sec. 4.2 as the paper runs it: the min set merged with the max set.
    o.Chain.Weighting = ChainOptions::Field::Minimum;
    o.Chain.SecondSet = ChainOptions::Second::OtherField;
  }
  else if (o.ShortestPartners)
  {
    o.Chain.SecondSet = ChainOptions::Second::ShortestPaths;
  }
  return true;
}

} // namespace

bool ParseOptions(int argc, char* argv[], Options& o, std::string& error)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const Flag* flag = FindFlag(arg);
    if (flag == nullptr && !arg.empty() && arg[0] == '-')
    {
      return Refuse(error, "unknown option " + arg);
    }
    if (flag == nullptr)
    {
      if (!o.Input.empty())
      {
        return Refuse(error, "more than one input file given ('" + o.Input + "', '" + arg + "')");
      }
      o.Input = arg;
      continue;
    }
    const char* value = nullptr;
    if (flag->OptionalValue)
    {
      // An optional value is the next word when it is a number (not an option, nor a file).
      double number = 0.0;
      if (i + 1 < argc && argv[i + 1][0] != '-' && ParseNumber(argv[i + 1], number))
      {
        value = argv[++i];
      }
    }
    else if (*flag->Value)
    {
      if (i + 1 >= argc)
      {
        return Refuse(error, "option " + arg + " needs a value");
      }
      value = argv[++i];
    }
    std::string why;
    if (!flag->Apply(o, value, why))
    {
      return Refuse(error,
        why.empty() ? "bad value '" + std::string(value ? value : "") + "' for " + arg : why);
    }
  }
  return Finish(o, error);
}

} // namespace cli
} // namespace curvaturecycles
