// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: ParsePly (Filters/Core/MeshFileParsing.h) on arbitrary bytes.
//
// - A refused input leaves the soup empty; an ASCII or header error names a line of the
//   input, a binary body error names none.
// - An accepted input is well formed: as many points and faces as the header announces, ids
//   in range; points rounded to float where x, y, z are float.
// - Its soup written back as PLY in ASCII, binary little endian and binary big endian (this
//   target's own writer: double coordinates, "list uint int", so every value is exact) reads
//   back identical from each of the three: the three body parsers agree.
// VTK's vtkPLYReader is not run: it crashes on malformed files (the reason for this parser).
// Built by Utilities/fuzz.sh.
#include "FuzzReaderSupport.h"
#include "MeshFileParsing.h"
#include "TextScanner.h"

#include <cmath>
#include <cstring>

using namespace curvaturecycles;
using namespace curvaturecycles::fuzzing;

namespace
{

const char* Target = "FuzzPLYParser";

void Append(std::string& out, const void* value, int size, bool bigEndian)
{
  const auto* b = static_cast<const unsigned char*>(value);
  for (int k = 0; k < size; ++k)
  {
    out.push_back(static_cast<char>(b[bigEndian ? size - 1 - k : k]));
  }
}

/** The soup as PLY in the given format (0 ASCII, 1 little endian, 2 big endian). */
std::string WritePly(const PolygonSoup& soup, int format)
{
  static const char* names[] = { "ascii", "binary_little_endian", "binary_big_endian" };
  std::string out = std::string("ply\nformat ") + names[format] + " 1.0\nelement vertex " +
    std::to_string(soup.NumberOfPoints()) +
    "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
    std::to_string(soup.NumberOfFaces()) + "\nproperty list uint int vertex_indices\nend_header\n";
  char buffer[96];
  for (Id i = 0; i < soup.NumberOfPoints(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double x = soup.Points[3 * i + k];
      if (format == 0)
      {
        std::snprintf(buffer, sizeof(buffer), k < 2 ? "%.17g " : "%.17g\n", x);
        out += buffer;
      }
      else
      {
        Append(out, &x, 8, format == 2);
      }
    }
  }
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    const std::uint32_t n = static_cast<std::uint32_t>(soup.Offsets[f + 1] - soup.Offsets[f]);
    if (format == 0)
    {
      out += std::to_string(n);
    }
    else
    {
      Append(out, &n, 4, format == 2);
    }
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      const std::int32_t id = soup.Connectivity[c];
      if (format == 0)
      {
        out += " " + std::to_string(id);
      }
      else
      {
        Append(out, &id, 4, format == 2);
      }
    }
    out += format == 0 ? "\n" : "";
  }
  return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  PolygonSoup soup;
  PlyHeader header;
  const auto parse = [&header](std::string_view t, PolygonSoup& s, ParseError& e)
  { return ParsePly(t, s, e, &header); };
  if (!ParsedWellFormed(text, parse, soup, Target, true))
  {
    return 0;
  }
  Require(soup.NumberOfPoints() == header.Elements[header.Vertex].Count, Target,
    "as many points as announced");
  Require(soup.NumberOfFaces() == (header.Face >= 0 ? header.Elements[header.Face].Count : 0),
    Target, "as many faces as announced");
  if (header.SinglePrecisionPoints())
  {
    for (double x : soup.Points)
    {
      Require(x != x || static_cast<double>(static_cast<float>(x)) == x, Target,
        "float points are floats");
    }
  }
  for (int format = 0; format < 3; ++format)
  {
    bool finite = true;
    for (double x : soup.Points)
    {
      finite = finite && std::isfinite(x);
    }
    if (format == 0 && !finite)
    {
      continue; // binary NaN and infinity have no ASCII form this parser accepts
    }
    PolygonSoup back;
    ParseError error;
    Require(ParsePly(WritePly(soup, format), back, error), Target, "written back, read back");
    Require(back.Points.size() == soup.Points.size() &&
        (soup.Points.empty() ||
          std::memcmp(back.Points.data(), soup.Points.data(), 8 * soup.Points.size()) == 0) &&
        back.Offsets == soup.Offsets && back.Connectivity == soup.Connectivity,
      Target, "written back, read back identical");
  }
  return 0;
}
