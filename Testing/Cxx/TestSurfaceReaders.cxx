// SPDX-License-Identifier: BSD-3-Clause
// vtkSurfaceOBJReader and vtkSurfacePLYReader against VTK's vtkOBJReader and vtkPLYReader:
// the same points (VTK stores floats: compared after rounding ours to float, and ours equal
// what the file holds) and the same polygons, on the bundled eight.obj and bounded.ply and
// on meshes written in many forms: CRLF, tabs, comments, exponent notation, negative OBJ
// indices, v/vt/vn corner forms, line continuations, quads and n-gons; PLY in ASCII and
// binary of both byte orders (vtkPLYWriter, with normals and colours), and PLY written by
// hand with an int list count, uint indices, double coordinates, extra elements and
// properties. Malformed files (truncated ASCII and binary at every element, bad headers,
// indices out of range, malformed numbers) fail with one error naming the line or element,
// with nothing half-read. The reader classes only ever fail by error, never by crash (VTK's
// PLY reader is not run on them: it crashes).
#include "ArrayNames.h"
#include "CurvatureCyclesTestUtilities.h"
#include "ReaderTestUtilities.h"
#include "TestChecker.h"
#include "vtkOFFReader.h"
#include "vtkSurfaceOBJReader.h"
#include "vtkSurfacePLYReader.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

using namespace curvaturecycles;
using namespace curvaturecycles::vtktesting;

namespace
{

template<typename ReaderT>
ReaderRun Read(const std::string& path)
{
  vtkNew<ReaderT> reader;
  reader->SetFileName(path.c_str());
  return RunReader(reader);
}

std::string ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

vtkSmartPointer<vtkPolyData> ReadOff(const char* name)
{
  vtkNew<vtkOFFReader> reader;
  reader->SetFileName(DataFile(name).c_str());
  reader->Update();
  return reader->GetOutput();
}

std::string Format(const char* format, double v)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, v);
  return buffer;
}

/** How an OBJ file is written. */
struct ObjStyle
{
  const char* Name;
  const char* LineEnd;
  const char* Separator;
  const char* Number;
  int Corners;      ///< 0: v, 1: v/vt, 2: v/vt/vn, 3: v//vn (vt, vn indices = v's)
  bool Negative;    ///< faces after all vertices with negative (relative) indices
  bool Interleaved; ///< each face right after its last vertex (relative indices then too)
  bool Continue;    ///< faces split over two lines with '\'
  bool Comments;
};

const ObjStyle ObjStyles[] = {
  { "plain", "\n", " ", "%.17g", 0, false, false, false, false },
  { "crlf-tabs", "\r\n", "\t ", "%.17g", 0, false, false, false, true },
  { "exponent", "\n", "  ", "%.16e", 1, false, false, false, false },
  { "vt-vn", "\n", " ", "%.17g", 2, false, false, true, true },
  { "v-vn", "\r\n", " ", "%+.17E", 3, true, false, false, false },
  { "negative", "\n", " ", "%.17g", 0, true, false, true, false },
  { "interleaved", "\n", " ", "%.17g", 0, true, true, false, true },
};

std::string Corner(long long index, int form)
{
  const std::string i = std::to_string(index);
  return form == 0 ? i : form == 1 ? i + "/" + i : form == 2 ? i + "/" + i + "/" + i : i + "//" + i;
}

std::string ObjFace(vtkIdList* ids, long long vertices, const ObjStyle& s)
{
  std::string line = "f";
  for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
  {
    const long long id = ids->GetId(k);
    line += s.Separator + Corner(s.Negative ? id - vertices : id + 1, s.Corners);
    if (s.Continue && k == 1)
    {
      line += std::string(" \\") + s.LineEnd;
    }
  }
  return line + s.LineEnd;
}

/** Writes data as OBJ text in style s (vt and vn lines, one per vertex, when used). */
std::string WriteObj(vtkPolyData* data, const ObjStyle& s)
{
  std::ostringstream out;
  const std::string end = s.LineEnd;
  out << "# written by TestSurfaceReaders" << end << "o mesh" << end << "g part" << end;
  std::vector<std::string> faces;
  std::vector<vtkIdType> lastVertex;
  auto it = vtk::TakeSmartPointer(data->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdList* ids = it->GetCurrentCell();
    lastVertex.push_back(*std::max_element(ids->begin(), ids->end()));
  }
  vtkIdType face = 0;
  it->GoToFirstCell();
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    out << "v" << s.Separator << Format(s.Number, p[0]) << s.Separator << Format(s.Number, p[1])
        << s.Separator << Format(s.Number, p[2]) << (s.Comments ? " # v" : "") << end;
    out << (s.Corners == 1 || s.Corners == 2 ? "vt 0.5 0.25" + end : "")
        << (s.Corners >= 2 ? "vn 0 0 1" + end : "");
    // Interleaved: faces as soon as their vertices exist, with relative indices.
    while (
      s.Interleaved && face < static_cast<vtkIdType>(lastVertex.size()) && lastVertex[face] <= i)
    {
      out << ObjFace(it->GetCurrentCell(), i + 1, s);
      it->GoToNextCell();
      ++face;
    }
  }
  out << (s.Comments ? "# faces" + end + end : "") << "s off" << end << "usemtl none" << end;
  for (; !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    out << ObjFace(it->GetCurrentCell(), data->GetNumberOfPoints(), s);
  }
  out << "l 1 2" << end;
  return out.str();
}

void CheckObjAgainstVtk(
  Checker& check, const std::string& path, vtkPolyData* written, const std::string& what)
{
  const ReaderRun fast = Read<vtkSurfaceOBJReader>(path);
  const ReaderRun vtk = Read<vtkOBJReader>(path);
  check(fast.Status == 1 && fast.Errors == 0, what + ": read (" + fast.Message + ")");
  check(vtk.Errors == 0, what + ": vtkOBJReader reads it (" + vtk.Message + ")");
  const std::string diff = CompareSurfaces(fast.Output, vtk.Output, true);
  check(diff.empty(), what + ": points (as float) and polygons of vtkOBJReader (" + diff + ")");
  if (written)
  {
    const std::string exact = CompareSurfaces(fast.Output, written);
    check(exact.empty(), what + ": points and polygons as written (" + exact + ")");
  }
}

void CheckObj(Checker& check)
{
  CheckObjAgainstVtk(check, DataFile("eight.obj"), nullptr, "eight.obj");
  const std::pair<const char*, vtkSmartPointer<vtkPolyData>> meshes[] = {
    { "torus", ReadOff("torus.off") }, { "mixed", MixedPolygons(1e-3, false) }
  };
  for (const auto& [name, data] : meshes)
  {
    for (const ObjStyle& s : ObjStyles)
    {
      const std::string what = std::string(name) + " as OBJ " + s.Name;
      const std::string path =
        WriteTestFile("variant-" + std::string(s.Name) + "-" + name + ".obj", WriteObj(data, s));
      CheckObjAgainstVtk(check, path, data, what);
    }
  }
  // A backslash glued to the last index of an "l" does not continue it (vtkOBJReader skips it
  // with the index): the face on the next line is read (the fuzz target found it).
  const std::string glued =
    WriteTestFile("glued-backslash.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\\\nf 1 2 3\n");
  CheckObjAgainstVtk(check, glued, nullptr, "l with a glued backslash");
  check(Read<vtkSurfaceOBJReader>(glued).Output->GetNumberOfPolys() == 1,
    "l with a glued backslash: the next line's face is read");
  // A texture seam: vt indices differ from v's, so vtkOBJReader splits the points of each
  // corner; the surface itself is the same (per corner coordinates agree), and ours keeps
  // the shared vertices.
  const std::string seam = WriteTestFile("seam.obj",
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
    "f 1/1 2/2 3/3\nf 1/5 3/3 4/4\n");
  const ReaderRun fast = Read<vtkSurfaceOBJReader>(seam);
  const ReaderRun vtk = Read<vtkOBJReader>(seam);
  check(fast.Status == 1 && fast.Output->GetNumberOfPoints() == 4 &&
      fast.Output->GetNumberOfPolys() == 2 && vtk.Output->GetNumberOfPoints() == 6,
    "a texture seam does not split points (vtkOBJReader: 6 points, ours 4)");
}

/** Writes data with vtkPLYWriter: ASCII or binary, with normals and colours. */
std::string WritePly(vtkPolyData* data, const std::string& name, int type, bool bigEndian)
{
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(data);
  vtkNew<vtkFloatArray> normals;
  normals->SetName(ArrayNames::Normals);
  normals->SetNumberOfComponents(3);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    normals->InsertNextTuple3(0, std::sin(i), std::cos(i));
    colors->InsertNextTuple3(i % 256, (7 * i) % 256, 255);
  }
  copy->GetPointData()->SetNormals(normals);
  copy->GetPointData()->AddArray(colors);
  const std::string path = std::string(CURVATURECYCLES_TEST_OUTPUT_DIR) + "/" + name;
  vtkNew<vtkPLYWriter> writer;
  writer->SetInputData(copy);
  writer->SetFileName(path.c_str());
  writer->SetFileType(type);
  writer->SetArrayName("Colors");
  writer->SetColorModeToDefault();
  if (bigEndian)
  {
    writer->SetDataByteOrderToBigEndian();
  }
  else
  {
    writer->SetDataByteOrderToLittleEndian();
  }
  writer->Write();
  return path;
}

void CheckPlyAgainstVtk(Checker& check, const std::string& path, bool asFloat,
  const std::string& what, vtkPolyData* written = nullptr)
{
  const ReaderRun fast = Read<vtkSurfacePLYReader>(path);
  const ReaderRun vtk = Read<vtkPLYReader>(path);
  check(fast.Status == 1 && fast.Errors == 0, what + ": read (" + fast.Message + ")");
  check(vtk.Status == 1 && vtk.Errors == 0, what + ": vtkPLYReader reads it");
  const std::string diff = CompareSurfaces(fast.Output, vtk.Output, asFloat);
  check(diff.empty(), what + ": points and polygons of vtkPLYReader (" + diff + ")");
  if (written)
  {
    const std::string exact = CompareSurfaces(fast.Output, written, true);
    check(exact.empty(), what + ": points (as float) and polygons as written (" + exact + ")");
  }
  check(vtkSurfacePLYReader::CanReadFile(path.c_str()) == 1, what + ": CanReadFile");
}

/** A PLY file written by hand: every header feature a writer may use. */
std::string HandWrittenPly(const char* format, bool doubles)
{
  std::ostringstream h;
  h << "ply\r\nformat " << format << " 1.0\ncomment made by hand\nobj_info none\n"
    << "element vertex 5\nproperty " << (doubles ? "double" : "float32") << " x\n"
    << "property float y\nproperty " << (doubles ? "float64" : "float") << " z\n"
    << "property uchar red\nproperty list uchar float extra\n"
    << "element face 3\nproperty uchar flags\nproperty list int uint vertex_index\n"
    << "property float quality\nelement edge 2\nproperty int vertex1\nproperty int vertex2\n"
    << "end_header\n";
  return h.str();
}

/** The surface of the hand-written PLY body in CheckPly, in doubles (a float file is compared
 * after rounding both to float). */
vtkSmartPointer<vtkPolyData> HandWrittenSurface()
{
  const double third = 0.333333333333333333;
  const double xyz[5][3] = { { 0, 0, 0 }, { 1.5, 0, 0.1 }, { 0, 1, 0 }, { 1, 1, 1 },
    { third, 0.5, -0.25 } };
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : xyz)
  {
    points->InsertNextPoint(p[0], p[1], p[2]);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[] = { 0, 1, 2 }, b[] = { 1, 3, 2, 0 }, c[] = { 2, 3, 4 };
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(4, b);
  polys->InsertNextCell(3, c);
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(polys);
  return surface;
}

void CheckPly(Checker& check)
{
  CheckPlyAgainstVtk(check, DataFile("bounded.ply"), false, "bounded.ply");
  const std::pair<const char*, vtkSmartPointer<vtkPolyData>> meshes[] = {
    { "genus3", ReadOff("genus3.off") }, { "mixed", MixedPolygons(1e-3, false) }
  };
  for (const auto& [name, data] : meshes)
  {
    const std::string n = name;
    CheckPlyAgainstVtk(
      check, WritePly(data, n + "-ascii.ply", VTK_ASCII, false), false, n + " PLY ascii", data);
    CheckPlyAgainstVtk(
      check, WritePly(data, n + "-le.ply", VTK_BINARY, false), false, n + " PLY binary LE", data);
    CheckPlyAgainstVtk(
      check, WritePly(data, n + "-be.ply", VTK_BINARY, true), false, n + " PLY binary BE", data);
  }
  // By hand, ASCII: double coordinates (vtkPLYReader rounds them to float), a skipped list,
  // an int list count with uint items, an edge element; blank lines and tabs.
  const std::string body = "0 0 0 1 2 0.5 0.25\n1.5 0 0.1 2 0\n0 1 0 3 1 9\n"
                           "\t1 1 1 4 0\n0.333333333333333333 0.5 -2.5e-1 5 0\n"
                           "7 3 0 1 2 0.5\n7 4 1 3 2 0 0.5\n7 3 2 3 4 1\n0 1\n1 2\n";
  for (bool doubles : { false, true })
  {
    const std::string path = WriteTestFile(
      doubles ? "hand-double.ply" : "hand-float.ply", HandWrittenPly("ascii", doubles) + body);
    // The oracle is the body above, written out: VTK 9.1's vtkPLYReader reads an
    // uninitialised value on this file (valgrind; a SIGSEGV under ASan), so it is no oracle.
    const ReaderRun r = Read<vtkSurfacePLYReader>(path);
    const std::string diff = CompareSurfaces(r.Output, HandWrittenSurface(), !doubles);
    check(r.Status == 1 && r.Errors == 0 && diff.empty(),
      std::string(doubles ? "hand PLY, double" : "hand PLY, float") + ": " + diff + r.Message);
    double p[3] = { 0, 0, 0 };
    if (r.Status == 1 && r.Output->GetNumberOfPoints() == 5)
    {
      r.Output->GetPoint(4, p);
    }
    const double third = doubles ? 0.333333333333333333 : static_cast<float>(0.333333333333333333);
    check(r.Status == 1 && p[0] == third && p[2] == (doubles ? -0.25 : -0.25f),
      "declared precision kept (double points stay double)");
  }
  // Blank lines between elements (vtkPLYReader stops at them; we skip them).
  const std::string blank = WriteTestFile("hand-blank.ply",
    HandWrittenPly("ascii", false) + "\n" + body.substr(0, 19) + "\r\n\n" + body.substr(19));
  const ReaderRun withBlank = Read<vtkSurfacePLYReader>(blank);
  const ReaderRun without = Read<vtkSurfacePLYReader>(
    WriteTestFile("hand-float.ply", HandWrittenPly("ascii", false) + body));
  check(CompareSurfaces(withBlank.Output, without.Output).empty() &&
      withBlank.Output->GetNumberOfPolys() == 3,
    "blank lines in an ASCII PLY body are skipped");
}

/** Truncations and corruptions: one error, nothing half-read, the expected message. */
void CheckPlyErrors(Checker& check)
{
  vtkSmartPointer<vtkPolyData> torus = ReadOff("torus.off");
  struct Case
  {
    std::string Name, Bytes, Expect;
  };
  std::vector<Case> cases;
  const std::string ascii = ReadBytes(DataFile("bounded.ply"));
  cases.push_back({ "cut-ascii.ply", ascii.substr(0, 300000), "PLY file ends in vertex" });
  cases.push_back({ "cut-ascii-faces.ply", ascii.substr(0, 500000), "PLY file ends in face" });
  const std::string le = ReadBytes(WritePly(torus, "torus-le.ply", VTK_BINARY, false));
  const std::string be = ReadBytes(WritePly(torus, "torus-be.ply", VTK_BINARY, true));
  for (const std::string* file : { &le, &be })
  {
    const std::size_t n = file->size();
    for (std::size_t cut : { std::size_t(400), n / 3, n - 7, n - 1 })
    {
      cases.push_back({ "cut-binary.ply", file->substr(0, cut), "PLY file ends in " });
    }
  }
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n";
  const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";
  cases.push_back({ "range.ply", header + verts + "3 0 1 3\n", "13: PLY face 0 uses vertex 3" });
  cases.push_back(
    { "negative.ply", header + verts + "3 0 -1 2\n", "13: PLY face 0 uses vertex -1" });
  cases.push_back({ "short-face.ply", header + verts + "3 0 1\n",
    "13: PLY face 0 of 1: expected a value of property 'vertex_indices', found the end" });
  cases.push_back({ "cut-face.ply", header + verts + "3 0 1", "13: PLY file ends in face 0 of 1" });
  cases.push_back({ "bad-value.ply", header + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
    "11: PLY vertex 1 of 3: expected a value of property 'y', found 'x'" });
  cases.push_back({ "extra-value.ply", header + "0 0 0\n1 0 0 7\n0 1 0\n3 0 1 2\n",
    "11: PLY vertex 1 of 3 has more values than its 3 properties, found '7'" });
  cases.push_back({ "count-range.ply", header + verts + "300 0 1 2\n",
    "13: PLY face 0 of 1: expected a value of property 'vertex_indices', found '300'" });
  cases.push_back({ "magic.ply", "PLY\n", "1: not a PLY file" });
  cases.push_back({ "format.ply", "ply\nformat text 1.0\n", "2: unknown PLY format line" });
  cases.push_back({ "no-end.ply", "ply\nformat ascii 1.0\nelement vertex 0\n",
    "3: PLY header has no end_header" });
  cases.push_back({ "no-xyz.ply",
    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
    "end_header\n0\n",
    "5: PLY vertex element has no x, y and z properties" });
  cases.push_back({ "float-indices.ply",
    "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
    "property float z\nelement face 0\nproperty list uchar float vertex_indices\nend_header\n",
    "9: PLY face element has no vertex_indices list of integers" });
  cases.push_back(
    { "bad-type.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty real x\nend_header\n",
      "4: bad PLY property line" });
  cases.push_back({ "bad-count.ply", "ply\nformat ascii 1.0\nelement vertex -1\nend_header\n",
    "3: bad PLY element line" });
  for (const Case& c : cases)
  {
    const std::string path = WriteTestFile(c.Name, c.Bytes);
    const ReaderRun r = Read<vtkSurfacePLYReader>(path);
    const std::string message = AfterFileName(r.Message, path);
    check(r.Status == 0 && r.Errors == 1, c.Name + ": fails with one error");
    check(message.find(c.Expect) != std::string::npos,
      c.Name + ": message '" + message + "' names '" + c.Expect + "'");
    check(r.Output->GetNumberOfPoints() == 0 && r.Output->GetNumberOfPolys() == 0,
      c.Name + ": nothing half-read");
  }
}

void CheckObjErrors(Checker& check)
{
  struct Case
  {
    const char* Name;
    const char* Text;
    const char* Expect;
  };
  const Case cases[] = {
    { "v-short.obj", "v 0 0 0\nv 1 0\nf 1 2 1\n",
      "2: Error reading 'v': expected three coordinates, found the end of the line" },
    { "v-token.obj", "v 0 0 0\nv 1 0 0abc\n",
      "2: Error reading 'v': expected three coordinates, found '0abc'" },
    { "f-token.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 2\n",
      "4: Error reading 'f': expected a vertex index" },
    { "f-zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
      "4: Error reading 'f': vertex index 0 (OBJ indices start at 1)" },
    { "f-range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n",
      "5: Error reading 'f': vertex index 4 is beyond the 3 vertices of the file" },
    { "f-relative.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n",
      "3: Error reading 'f': vertex index -3 refers before the first vertex (2 read so far)" },
    { "f-two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n",
      "3: Error reading 'f': a face needs at least 3 vertices, found 2" },
    { "f-mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2 3\n",
      "5: Error reading 'f': corners mix the forms" },
    { "f-vt-range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n",
      "5: Error reading 'f': texture coordinate index 2 is beyond the 1 texture coordinate" },
    { "f-continue-end.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\n",
      "4: Error reading 'f': continuation" },
  };
  for (const Case& c : cases)
  {
    const std::string path = WriteTestFile(c.Name, c.Text);
    const ReaderRun r = Read<vtkSurfaceOBJReader>(path);
    const std::string message = AfterFileName(r.Message, path);
    check(r.Status == 0 && r.Errors == 1, std::string(c.Name) + ": fails with one error");
    check(message.rfind(c.Expect, 0) == 0,
      std::string(c.Name) + ": message '" + message + "' starts with '" + c.Expect + "'");
    check(r.Output->GetNumberOfPoints() == 0 && r.Output->GetNumberOfPolys() == 0,
      std::string(c.Name) + ": nothing half-read");
  }
  const ReaderRun missing = Read<vtkSurfaceOBJReader>("/nonexistent/file.obj");
  check(missing.Status == 0 && missing.Message.find("Cannot open OBJ file") != std::string::npos,
    "missing OBJ file");
}

} // namespace

int TestSurfaceReaders(int, char*[])
{
  Checker check;
  const QuietPipeline quiet; // expected failures: errors are counted by observers
  CheckObj(check);
  CheckPly(check);
  CheckObjErrors(check);
  CheckPlyErrors(check);
  return check.Result("TestSurfaceReaders");
}
