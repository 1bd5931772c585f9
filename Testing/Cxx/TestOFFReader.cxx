// SPDX-License-Identifier: BSD-3-Clause
// vtkOFFReader on OFF variants (comments, COFF colours, counts on the header line, no
// header, quads and n-gons) and on malformed files, each of which must fail with an error
// that names the line, never half-read. The reader must give exactly the points and
// polygons of the former stream-based reader (LegacyOFFReader.h) on every bundled OFF file
// and on the same meshes rewritten with CRLF line ends, tabs, extra white space, exponent
// notation, signs and comments; and on malformed files the same line and message.
#include "CurvatureCyclesTestUtilities.h"
#include "LegacyOFFReader.h"
#include "ReaderTestUtilities.h"
#include "TestChecker.h"
#include "vtkOFFReader.h"

#include <vtkExecutive.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>

using namespace curvaturecycles;
using namespace curvaturecycles::vtktesting;

namespace
{

std::string WriteFile(const std::string& name, const std::string& text)
{
  return WriteTestFile(name, text);
}

struct ReadResult
{
  int Status;
  int Errors;
  std::string Message;
  vtkIdType Points, Polys, MaxSize;
  vtkSmartPointer<vtkPolyData> Output;
};

ReadResult Read(const std::string& path)
{
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(path.c_str());
  const ReaderRun run = RunReader(reader);
  vtkPolyData* out = reader->GetOutput();
  vtkIdType maxSize = 0;
  auto it = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    maxSize = std::max(maxSize, it->GetCurrentCell()->GetNumberOfIds());
  }
  return { run.Status, run.Errors, run.Message, out->GetNumberOfPoints(), out->GetNumberOfPolys(),
    maxSize, out };
}

const char* Cube = "8 6 12\n"
                   "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                   "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

/** One way of writing an OFF file: how numbers, separators and line ends look. */
struct Style
{
  const char* Name;
  const char* Header;      ///< printed before the counts ("" for none)
  const char* LineEnd;     ///< "\n" or "\r\n"
  const char* Separator;   ///< between values
  const char* Indent;      ///< before each line
  const char* Number;      ///< printf format of a coordinate
  const char* VertexExtra; ///< appended to vertex lines (colours, comments)
  const char* FaceExtra;   ///< appended to face lines
  bool CommentLines;       ///< a comment line and a blank line between records
};

const Style Styles[] = {
  { "plain", "OFF", "\n", " ", "", "%.17g", "", "", false },
  { "crlf", "OFF", "\r\n", " ", "", "%.17g", "", "", false },
  { "tabs", "OFF", "\n", "\t \t", "\t  ", "%.17g", " \t", "\t ", false },
  { "exponent", "OFF", "\n", " ", "", "%+.16e", "", "", false },
  { "comments", "# leading comment\nOFF # keyword", "\n", "  ", " ", "%.17g", " # vertex",
    " # face", true },
  { "coff", "COFF", "\n", " ", "", "%.17g", " 0.5 0.25 1 1", " 255 0 0 1", false },
  { "noheader", "", "\n", " ", "", "%.17g", "", "", false },
  { "crlf-comments", "STCNOFF", "\r\n", " \t", "", "%.17E", " 0 1 # st", "#", true },
};

std::string Format(const char* format, double v)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, v);
  return buffer;
}

/** Writes data (points and polygons) as an OFF text in the given style. */
std::string WriteOff(vtkPolyData* data, const Style& s)
{
  std::ostringstream out;
  const std::string end = s.LineEnd;
  if (*s.Header)
  {
    out << s.Header << end;
  }
  out << s.Indent << data->GetNumberOfPoints() << s.Separator << data->GetNumberOfPolys()
      << s.Separator << 0 << end;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    if (s.CommentLines && i % 97 == 0)
    {
      out << "# vertex " << i << end << s.Indent << end;
    }
    double p[3];
    data->GetPoint(i, p);
    out << s.Indent << Format(s.Number, p[0]) << s.Separator << Format(s.Number, p[1])
        << s.Separator << Format(s.Number, p[2]) << s.VertexExtra << end;
  }
  auto it = vtk::TakeSmartPointer(data->GetPolys()->NewIterator());
  vtkIdType f = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++f)
  {
    if (s.CommentLines && f % 89 == 0)
    {
      out << end << "#face" << end;
    }
    vtkIdList* ids = it->GetCurrentCell();
    out << s.Indent << ids->GetNumberOfIds();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      out << s.Separator << ids->GetId(k);
    }
    out << s.FaceExtra << end;
  }
  return out.str();
}

void CheckAgainstLegacy(Checker& check, const std::string& path, const std::string& what)
{
  const ReadResult fast = Read(path);
  vtkNew<vtkPolyData> old;
  std::string oldError;
  const bool oldOk = legacy::ReadOff(path, old, oldError);
  check(oldOk && fast.Status == 1 && fast.Errors == 0,
    what + ": both readers accept (" + oldError + fast.Message + ")");
  const std::string diff = CompareSurfaces(fast.Output, old);
  check(diff.empty(), what + ": same points and polygons as the former reader (" + diff + ")");
}

void CheckVariants(Checker& check)
{
  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> meshes = [&]
  {
    std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> m;
    for (const char* name : { "torus.off", "genus3.off" })
    {
      auto data = vtkSmartPointer<vtkPolyData>::New();
      std::string error;
      check(legacy::ReadOff(DataFile(name), data, error), std::string(name) + ": legacy reads");
      m.emplace_back(name, data);
      CheckAgainstLegacy(check, DataFile(name), name);
    }
    m.emplace_back("mixed", MixedPolygons(1e-30, true));
    return m;
  }();
  for (const auto& [name, data] : meshes)
  {
    for (const Style& s : Styles)
    {
      const std::string what = name + " as " + s.Name;
      const std::string path =
        WriteFile("variant-" + std::string(s.Name) + "-" + name + ".off", WriteOff(data, s));
      CheckAgainstLegacy(check, path, what);
      // The values were printed with 17 significant digits: the file holds them exactly.
      const std::string exact = CompareSurfaces(Read(path).Output, data);
      check(exact.empty(), what + ": points and polygons as written (" + exact + ")");
    }
  }
}

struct Bad
{
  const char* Name;
  const char* Text;
  const char* Expect;
};

/** Malformed files: one error naming the line; the same line and message as before. */
void CheckMalformed(Checker& check)
{
  const Bad bad[] = {
    { "truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n",
      "7: file ends after 1 of 2 faces" },
    { "fewverts.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n", "4: file ends after 2 of 4 vertices" },
    { "range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
      "6: face 0 uses vertex 7, outside 0..2" },
    { "negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
      "6: face 0 uses vertex -1, outside 0..2" },
    { "short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
      "6: face 0 lists fewer than 3 vertices" },
    { "huge-face.off", "OFF 1 1 0\n0 0 0\n99999999999 0\n",
      "3: face 0 lists fewer than 99999999999 vertices" },
    { "coords.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
      "4: expected three coordinates for vertex 1" },
    { "two-coords.off", "OFF\n3 1 0\n0 0 0\n1 0 # z missing\n0 1 0\n3 0 1 2\n",
      "4: expected three coordinates for vertex 1" },
    { "nan.off", "OFF\n1 0 0\nnan 0 0\n", "3: expected three coordinates for vertex 0" },
    { "overflow.off", "OFF\n1 0 0\n1e999 0 0\n", "3: expected three coordinates for vertex 0" },
    { "count.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1 2\n",
      "6: expected a vertex count for face 0" },
    { "header.off", "PLY\n3 1 0\n",
      "1: not an OFF file: expected 'OFF' or the counts, found 'PLY'" },
    { "counts.off", "OFF\n-3 1 0\n", "2: bad counts line, expected 'vertices faces edges'" },
    { "no-counts.off", "OFF\n# nothing else\n", "2: missing vertex/face counts after the header" },
    { "binary.off", "OFF BINARY\n", "1: binary OFF is not supported" },
    { "fourd.off", "4OFF\n1 0 0\n0 0 0 1\n",
      "1: 4D and n-dimensional OFF variants ('4OFF') are not supported" },
    { "empty.off", "# only a comment\n", "1: empty file, expected an OFF header" },
    { "crlf-truncated.off", "OFF\r\n3 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n\r\n",
      "6: file ends after 0 of 1 faces" },
  };
  for (const Bad& b : bad)
  {
    const std::string path = WriteFile(b.Name, b.Text);
    const ReadResult r = Read(path);
    const std::string message = AfterFileName(r.Message, path);
    check(r.Status == 0 && r.Errors == 1, std::string(b.Name) + ": fails with one error");
    check(message.rfind(b.Expect, 0) == 0,
      std::string(b.Name) + ": message '" + message + "' starts with '" + b.Expect + "'");
    check(r.Polys == 0 && r.Points == 0, std::string(b.Name) + ": nothing half-read");
    vtkNew<vtkPolyData> old;
    std::string oldError;
    check(!legacy::ReadOff(path, old, oldError) && message.rfind(oldError, 0) == 0,
      std::string(b.Name) + ": the former reader's message '" + oldError + "' begins it");
  }
  // Stricter than the former reader: a number must be a whole token (it read a prefix).
  const Bad strict[] = {
    { "suffix.off", "OFF\n3 1 0\n0 0 0abc\n1 0 0\n0 1 0\n3 0 1 2\n",
      "3: expected three coordinates for vertex 0, found '0abc'" },
    { "hex.off", "OFF\n3 1 0\n0 0 0\n0x1 0 0\n0 1 0\n3 0 1 2\n",
      "4: expected three coordinates for vertex 1, found '0x1'" },
    { "real-id.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n",
      "6: expected a vertex id for face 0, found '2.5'" },
    { "counts-real.off", "OFF\n3 1.5 0\n", "2: bad counts line" },
  };
  for (const Bad& b : strict)
  {
    const std::string path = WriteFile(b.Name, b.Text);
    const ReadResult r = Read(path);
    const std::string message = AfterFileName(r.Message, path);
    check(r.Status == 0 && r.Errors == 1 && r.Polys == 0, std::string(b.Name) + ": refused");
    check(message.rfind(b.Expect, 0) == 0,
      std::string(b.Name) + ": message '" + message + "' starts with '" + b.Expect + "'");
  }
}

} // namespace

int TestOFFReader(int, char*[])
{
  Checker check;
  const ReadResult plain = Read(WriteFile("cube.off", std::string("OFF\n# a cube\n") + Cube));
  check(
    plain.Status == 1 && plain.Points == 8 && plain.Polys == 6 && plain.MaxSize == 4, "quad cube");

  const ReadResult noHeader = Read(WriteFile("noheader.off", Cube));
  check(noHeader.Status == 1 && noHeader.Polys == 6, "file without the OFF keyword");

  const ReadResult sameLine = Read(WriteFile("sameline.off",
    "OFF 5 2 0 # counts on the header line\n0 0 0\n1 0 0\n1 1 0 # comment\n0 1 0\n0.5 2 0\n"
    "\n# blank and comment lines anywhere\n3 0 1 2\n5 0 2 4 3 1 255 0 0\n"));
  check(
    sameLine.Status == 1 && sameLine.Points == 5 && sameLine.Polys == 2 && sameLine.MaxSize == 5,
    "counts on the header line, an n-gon with a face colour");

  const ReadResult coff = Read(WriteFile("colour.off",
    "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n"));
  check(coff.Status == 1 && coff.Points == 3 && coff.Polys == 1, "COFF with vertex colours");
  check(vtkOFFReader::CanReadFile(WriteFile("c2.off", std::string("OFF\n") + Cube).c_str()) == 1,
    "CanReadFile");
  check(vtkOFFReader::CanReadFile(WriteFile("c3.off", "ply\nformat ascii 1.0\n").c_str()) == 0,
    "CanReadFile refuses a PLY file");

  // Values: signs, exponents, underflow to zero, no trailing newline.
  const ReadResult values =
    Read(WriteFile("values.off", "OFF\n3 1 0\n+1.5 -2.5e-3 .25\n1e-400 -0 1E+2\n7. 0 0\n3 0 1 2"));
  double p0[3], p1[3], p2[3];
  if (values.Status == 1 && values.Points == 3)
  {
    values.Output->GetPoint(0, p0);
    values.Output->GetPoint(1, p1);
    values.Output->GetPoint(2, p2);
  }
  check(values.Status == 1 && values.Points == 3 && p0[0] == 1.5 && p0[1] == -2.5e-3 &&
      p0[2] == 0.25 && p1[0] == 0 && p1[1] == 0 && p1[2] == 100 && p2[0] == 7 && values.Polys == 1,
    "signs, exponents, underflow and a last line without a line feed");

  const QuietPipeline quiet; // expected failures: errors are counted by observers
  CheckVariants(check);
  CheckMalformed(check);
  const ReadResult missing = Read("/nonexistent/file.off");
  check(missing.Status == 0 && missing.Message.find("Cannot open") != std::string::npos,
    "missing file");
  return check.Result("TestOFFReader");
}
