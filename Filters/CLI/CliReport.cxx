// SPDX-License-Identifier: BSD-3-Clause
#include "CliReport.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <iomanip>
#include <sstream>

namespace curvaturecycles
{
namespace cli
{

namespace
{

struct Tables
{
  vtkDataArray* Genus;
  vtkDataArray* Loops;
  vtkDataArray* Chi;
  vtkDataArray* Valid;
  vtkDataArray* Component;
  vtkDataArray* EdgeCount;
  vtkDataArray* Length;
  vtkDataArray* Generator;
  vtkDataArray* Boundary;
};

Tables GetTables(vtkPolyData* c)
{
  vtkFieldData* fd = c->GetFieldData();
  vtkCellData* cd = c->GetCellData();
  return { fd->GetArray("Genus"), fd->GetArray("BoundaryLoops"), fd->GetArray("EulerCharacteristic"),
    fd->GetArray("ComponentValid"), cd->GetArray("Component"), cd->GetArray("EdgeCount"),
    cd->GetArray("Length"), cd->GetArray("GeneratorEdge"), cd->GetArray("BoundaryLoop") };
}

std::string JsonString(const std::string& s)
{
  std::ostringstream o;
  o << '"';
  for (char ch : s)
  {
    switch (ch)
    {
      case '"':
        o << "\\\"";
        break;
      case '\\':
        o << "\\\\";
        break;
      case '\n':
        o << "\\n";
        break;
      case '\t':
        o << "\\t";
        break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20)
        {
          o << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(ch)
            << std::dec;
        }
        else
        {
          o << ch;
        }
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
    n += static_cast<vtkIdType>(t.Component->GetTuple1(i)) == comp ? 1 : 0;
  }
  return n;
}

} // namespace

void PrintText(std::ostream& os, const Report& r, vtkPolyData* cycles)
{
  const Tables t = GetTables(cycles);
  const vtkIdType ncomp = t.Genus ? t.Genus->GetNumberOfTuples() : 0;
  const vtkIdType ncells = cycles->GetNumberOfCells();
  os << r.Input << ": " << r.Points << " points, " << r.Faces << " faces, " << ncomp
     << (ncomp == 1 ? " component\n" : " components\n");
  for (vtkIdType c = 0; c < ncomp; ++c)
  {
    os << "component " << c << ": ";
    if (t.Valid->GetTuple1(c) == 0)
    {
      os << "skipped (not a valid surface, see the errors above)\n";
      continue;
    }
    os << "genus " << t.Genus->GetTuple1(c) << ", " << t.Loops->GetTuple1(c)
       << " boundary loops, Euler characteristic " << t.Chi->GetTuple1(c) << ", "
       << CyclesOf(t, c, ncells) << " cycles\n";
    for (vtkIdType i = 0; i < ncells; ++i)
    {
      if (static_cast<vtkIdType>(t.Component->GetTuple1(i)) != c)
      {
        continue;
      }
      os << "  cycle " << i << ": " << t.EdgeCount->GetTuple1(i) << " edges, length "
         << std::setprecision(6) << t.Length->GetTuple1(i);
      if (t.Boundary->GetTuple1(i) != 0)
      {
        os << " (boundary loop)";
      }
      else
      {
        const double* g = t.Generator->GetTuple2(i);
        os << ", generator edge " << static_cast<long long>(g[0]) << "-" << static_cast<long long>(g[1]);
      }
      os << "\n";
    }
  }
  if (auto* repairs = vtkStringArray::SafeDownCast(cycles->GetFieldData()->GetAbstractArray("Repairs")))
  {
    for (vtkIdType i = 0; i < repairs->GetNumberOfValues(); ++i)
    {
      os << "repaired: " << repairs->GetValue(i) << "\n";
    }
  }
  if (!r.Seconds.empty())
  {
    os << "time:";
    for (const auto& [stage, s] : r.Seconds)
    {
      os << " " << stage << " " << std::fixed << std::setprecision(3) << s << " s";
    }
    os << std::defaultfloat << "\n";
  }
}

void PrintJson(std::ostream& os, const Report& r, vtkPolyData* cycles)
{
  const Tables t = GetTables(cycles);
  const vtkIdType ncomp = t.Genus ? t.Genus->GetNumberOfTuples() : 0;
  const vtkIdType ncells = cycles->GetNumberOfCells();
  os << std::setprecision(10);
  os << "{\n  \"input\": " << JsonString(r.Input) << ",\n  \"points\": " << r.Points
     << ",\n  \"faces\": " << r.Faces << ",\n  \"components\": [";
  for (vtkIdType c = 0; c < ncomp; ++c)
  {
    os << (c ? ",\n" : "\n") << "    {\"id\": " << c
       << ", \"valid\": " << (t.Valid->GetTuple1(c) != 0 ? "true" : "false")
       << ", \"genus\": " << t.Genus->GetTuple1(c) << ", \"boundary_loops\": " << t.Loops->GetTuple1(c)
       << ", \"euler_characteristic\": " << t.Chi->GetTuple1(c)
       << ", \"cycles\": " << CyclesOf(t, c, ncells) << "}";
  }
  os << (ncomp ? "\n  ],\n" : "],\n") << "  \"cycles\": [";
  for (vtkIdType i = 0; i < ncells; ++i)
  {
    const double* g = t.Generator->GetTuple2(i);
    os << (i ? ",\n" : "\n") << "    {\"id\": " << i << ", \"component\": " << t.Component->GetTuple1(i)
       << ", \"edges\": " << t.EdgeCount->GetTuple1(i) << ", \"length\": " << t.Length->GetTuple1(i)
       << ", \"boundary_loop\": " << (t.Boundary->GetTuple1(i) != 0 ? "true" : "false")
       << ", \"generator_edge\": [" << static_cast<long long>(g[0]) << ", "
       << static_cast<long long>(g[1]) << "]}";
  }
  os << (ncells ? "\n  ],\n" : "],\n") << "  \"problems\": [";
  for (size_t i = 0; i < r.Problems.size(); ++i)
  {
    os << (i ? ", " : "") << JsonString(r.Problems[i]);
  }
  os << "],\n  \"repairs\": [";
  if (auto* repairs = vtkStringArray::SafeDownCast(cycles->GetFieldData()->GetAbstractArray("Repairs")))
  {
    for (vtkIdType i = 0; i < repairs->GetNumberOfValues(); ++i)
    {
      os << (i ? ", " : "") << JsonString(repairs->GetValue(i));
    }
  }
  os << "],\n  \"seconds\": {";
  for (size_t i = 0; i < r.Seconds.size(); ++i)
  {
    os << (i ? ", " : "") << JsonString(r.Seconds[i].first) << ": " << r.Seconds[i].second;
  }
  os << "}\n}\n";
}

} // namespace cli
} // namespace curvaturecycles
