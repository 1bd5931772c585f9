// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: ParseObj (Filters/Core/MeshFileParsing.h) on arbitrary bytes, against
// VTK's vtkOBJReader.
//
// - A refused input leaves the soup empty and names a line of the input (1..lines).
// - An accepted one is well formed (ids in range, faces of 3 or more corners), and
//   vtkOBJReader reads it too, with the same polygon sizes and, corner by corner, the same
//   coordinates (VTK rounds to float; VTK splits points at texture seams, so corners are
//   compared, not ids). Exceptions, where vtkOBJReader is the one that refuses or differs:
//   statements this parser skips but VTK parses ("l", "p", "usemtl", "mtllib": VTK errors
//   there), faces VTK drops with a "Skipping poly" warning, coordinates beyond float range
//   (VTK's float stream fails), comments after a statement or on a line that continues one
//   (VTK reads '#' as a value), CRLF continuation lines (VTK knows "\\\n" only). Inputs
//   with "usemtl" are not given to VTK: it copies the name into a 100-byte stack buffer.
//   Nor are inputs with NUL bytes (VTK's C strings end there): for a line that starts
//   with one, VTK 9.1 tests the byte before its line buffer for '\n' (its "Line longer"
//   check reads rawLine[-1]), so what it does next depends on stack garbage. When that byte
//   is '\n', "l 1 2 \\" + "\0 \\" + "f 1/1/1 2/1/1 3/1/1" ends the 'l' for VTK but
//   continues it for this parser (which never sees the face), and VTK indexes its empty
//   texture-coordinate list: the SEGV CI's fuzz run met on 2026-12-18 (reproduced under gdb
//   by setting that byte; seed nul-line-after-continuation.obj). Every case decidable from the
//   text (usemtl, NUL, a comment after a statement or on a continued line, a CRLF
//   continuation) is kept from VTK, not only skipped after it ran: a longer run found a second
//   SEGV of the same kind from a face "f 1 2 -1#' 0.10e-973333 6e-9 -0/1", whose tokens after
//   the '#' VTK reads as corners, "-0/1" with a texture index into its empty list (seed
//   comment-then-texture-corner.obj).
// - The soup written back as OBJ (17 digits) reads back identical.
// Built by Utilities/fuzz.sh.
#include "FuzzReaderSupport.h"
#include "MeshFileParsing.h"
#include "TextScanner.h"

#include <vtkCellArray.h>
#include <vtkExecutive.h>
#include <vtkIdList.h>
#include <vtkOBJReader.h>
#include <vtkPolyData.h>

#include <cfloat>
#include <cmath>
#include <cstring>

using namespace curvaturecycles;
using namespace curvaturecycles::fuzzing;

namespace
{

const char* Target = "FuzzOBJParser";

/**
 * True where the text alone says vtkOBJReader reads it differently (see the file comment):
 * such inputs are never given to VTK. VTK 9.1 indexes its texture-coordinate list with any
 * "a/b" token it meets in a face without a range check, so once it reads a face differently
 * (a '#' taken as a corner, a NUL line, a CRLF continuation) it may read outside that list.
 */
bool VtkReadsDifferently(std::string_view text)
{
  if (text.find("usemtl") != std::string_view::npos || text.find('\0') != std::string_view::npos ||
    text.find("\\\r") != std::string_view::npos)
  {
    return true;
  }
  // A comment after a statement, or at the start of a line continued from the one before
  // ("f 1 2 3 \\" then "# c"): VTK reads '#' as a corner or coordinate.
  for (std::size_t at = text.find('#'); at != std::string_view::npos; at = text.find('#', at + 1))
  {
    std::size_t b = at;
    while (b > 0 && text[b - 1] != '\n' && text::IsBlank(text[b - 1]))
    {
      --b;
    }
    if ((b > 0 && text[b - 1] != '\n') || (b > 1 && text[b - 2] == '\\'))
    {
      return true;
    }
  }
  return false;
}

/** True where vtkOBJReader, having run, is known to refuse or differ (see the file comment). */
bool VtkDiffered(const PolygonSoup& soup, const Messages& vtk)
{
  for (double x : soup.Points)
  {
    if (!(std::fabs(x) <= FLT_MAX))
    {
      return true;
    }
  }
  if (vtk.Warnings > 0)
  {
    return true;
  }
  const std::string& e = vtk.LastError;
  return vtk.Errors > 0 &&
    (e.find("'l'") != std::string::npos || e.find("'p'") != std::string::npos ||
      e.find("'usemtl'") != std::string::npos || e.find("'mtllib'") != std::string::npos ||
      e.find("'l' command") != std::string::npos || e.find("'p' command") != std::string::npos ||
      e.find("continuation") != std::string::npos);
}

void CompareWithVtk(std::string_view text, const PolygonSoup& soup, const std::string& path)
{
  if (VtkReadsDifferently(text))
  {
    return;
  }
  vtkNew<vtkOBJReader> reader;
  Messages vtk;
  vtk.Watch(reader);
  reader->SetFileName(path.c_str());
  reader->GetExecutive()->Update();
  vtkPolyData* out = reader->GetOutput();
  if (VtkDiffered(soup, vtk))
  {
    return;
  }
  Require(vtk.Errors == 0, Target, "vtkOBJReader reads what ParseObj accepts");
  Require(out->GetNumberOfPolys() == soup.NumberOfFaces(), Target, "same number of faces");
  vtkNew<vtkIdList> ids;
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    out->GetPolys()->GetCellAtId(f, ids);
    Require(
      ids->GetNumberOfIds() == soup.Offsets[f + 1] - soup.Offsets[f], Target, "same face sizes");
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      double q[3];
      out->GetPoint(ids->GetId(c - soup.Offsets[f]), q);
      for (int k = 0; k < 3; ++k)
      {
        // VTK's stream parses straight to float; ours to double then float: at most one
        // float ulp apart (double rounding).
        const float a = static_cast<float>(soup.Points[3 * soup.Connectivity[c] + k]);
        const float b = static_cast<float>(q[k]);
        Require(a == b || std::nextafter(a, b) == b, Target, "same corner coordinates");
      }
    }
  }
}

/** The soup as OBJ text, coordinates with 17 digits. */
std::string WriteObj(const PolygonSoup& soup)
{
  std::string text;
  char buffer[96];
  for (Id i = 0; i < soup.NumberOfPoints(); ++i)
  {
    std::snprintf(buffer, sizeof(buffer), "v %.17g %.17g %.17g\n", soup.Points[3 * i],
      soup.Points[3 * i + 1], soup.Points[3 * i + 2]);
    text += buffer;
  }
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    text += "f";
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      text += " " + std::to_string(soup.Connectivity[c] + 1);
    }
    text += "\n";
  }
  return text;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  PolygonSoup soup;
  if (!ParsedWellFormed(text, ParseObj, soup, Target, false))
  {
    return 0;
  }
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    Require(soup.Offsets[f + 1] - soup.Offsets[f] >= 3, Target, "faces have 3 corners or more");
  }
  PolygonSoup back;
  ParseError error;
  Require(ParseObj(WriteObj(soup), back, error) && back.Points == soup.Points &&
      back.Offsets == soup.Offsets && back.Connectivity == soup.Connectivity,
    Target, "written back, read back identical");
  CompareWithVtk(text, soup, MemoryFile(data, size));
  return 0;
}
