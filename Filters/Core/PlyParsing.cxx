// SPDX-License-Identifier: BSD-3-Clause
// PLY: header, ASCII body, binary body (MeshFileParsing.h). Replaces both VTK 9.1's
// vtkPLYReader, which crashes on truncated or malformed files, and the walk the command line
// made before calling it: every count, list length and index is checked here once.
#include "HugePages.h"
#include "MeshFileParsing.h"
#include "TextScanner.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

namespace curvaturecycles
{

using namespace text;

namespace
{

constexpr char NoComment = '\n'; // PLY bodies have no comments
constexpr long long MaxId = std::numeric_limits<Id>::max();
constexpr const char* TooManyCorners = "more than 2^31 - 1 face corners";

/** Ends the face just read; false, the soup unchanged, when its corners overflow an Id. */
bool CloseFace(PolygonSoup& soup)
{
  if (static_cast<long long>(soup.Connectivity.size()) > MaxId)
  {
    return false;
  }
  soup.Offsets.push_back(static_cast<Id>(soup.Connectivity.size()));
  return true;
}

struct TypeName
{
  const char* Name;
  PlyType Type;
};

constexpr TypeName TypeNames[] = { { "char", PlyType::Int8 }, { "int8", PlyType::Int8 },
  { "uchar", PlyType::UInt8 }, { "uint8", PlyType::UInt8 }, { "short", PlyType::Int16 },
  { "int16", PlyType::Int16 }, { "ushort", PlyType::UInt16 }, { "uint16", PlyType::UInt16 },
  { "int", PlyType::Int32 }, { "int32", PlyType::Int32 }, { "uint", PlyType::UInt32 },
  { "uint32", PlyType::UInt32 }, { "float", PlyType::Float32 }, { "float32", PlyType::Float32 },
  { "double", PlyType::Float64 }, { "float64", PlyType::Float64 } };

bool TypeOf(std::string_view name, PlyType& type)
{
  for (const TypeName& t : TypeNames)
  {
    if (name == t.Name)
    {
      type = t.Type;
      return true;
    }
  }
  return false;
}

int SizeOf(PlyType t)
{
  static constexpr int sizes[] = { 1, 1, 2, 2, 4, 4, 4, 8 };
  return sizes[static_cast<int>(t)];
}

bool IsInteger(PlyType t)
{
  return t != PlyType::Float32 && t != PlyType::Float64;
}

/** The range of an integer type. */
void RangeOf(PlyType t, long long& lo, long long& hi)
{
  static constexpr long long bounds[][2] = { { -128, 127 }, { 0, 255 }, { -32768, 32767 },
    { 0, 65535 }, { INT32_MIN, INT32_MAX }, { 0, UINT32_MAX } };
  lo = bounds[static_cast<int>(t)][0];
  hi = bounds[static_cast<int>(t)][1];
}

bool Fail(ParseError& error, long long line, std::string message)
{
  error.Line = line;
  error.Message = std::move(message);
  return false;
}

// --- header ----------------------------------------------------------------------------

/** The words of a header line (blank-separated). */
std::vector<std::string_view> Words(std::string_view line)
{
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && IsBlank(line[i]))
    {
      ++i;
    }
    std::size_t j = i;
    while (j < line.size() && !IsBlank(line[j]))
    {
      ++j;
    }
    if (j > i)
    {
      words.push_back(line.substr(i, j - i));
    }
    i = j;
  }
  return words;
}

/** "property TYPE NAME" or "property list COUNT_TYPE ITEM_TYPE NAME". */
bool ReadPropertyLine(const std::vector<std::string_view>& w, PlyProperty& property)
{
  if (w.size() == 3 && TypeOf(w[1], property.Type))
  {
    property.Name = std::string(w[2]);
    return true;
  }
  property.IsList = true;
  property.Name = w.size() == 5 ? std::string(w[4]) : "";
  return w.size() == 5 && w[1] == "list" && TypeOf(w[2], property.CountType) &&
    IsInteger(property.CountType) && TypeOf(w[3], property.Type);
}

/** One header line; done is set by end_header. */
bool ReadHeaderLine(std::string_view line, long long number, PlyHeader& header, bool& haveFormat,
  bool& done, ParseError& error)
{
  const std::vector<std::string_view> w = Words(line);
  const std::string quoted = "'" + std::string(line.substr(0, 60)) + "'";
  if (w.empty() || w[0] == "comment" || w[0] == "obj_info")
  {
    return true;
  }
  if (w[0] == "format")
  {
    haveFormat = w.size() >= 2;
    const std::string_view f = haveFormat ? w[1] : "";
    header.Format = f == "binary_little_endian" ? PlyFormat::BinaryLittleEndian
      : f == "binary_big_endian"                ? PlyFormat::BinaryBigEndian
                                                : PlyFormat::Ascii;
    return f == "ascii" || header.Format != PlyFormat::Ascii ||
      Fail(error, number, "unknown PLY format line " + quoted);
  }
  if (w[0] == "element")
  {
    PlyElement e;
    const char* end = w.size() == 3 ? w[2].data() + w[2].size() : nullptr;
    if (!end || !ParseInteger(w[2].data(), end, NoComment, e.Count) || e.Count < 0)
    {
      return Fail(error, number, "bad PLY element line " + quoted);
    }
    e.Name = std::string(w[1]);
    header.Elements.push_back(std::move(e));
    return true;
  }
  if (w[0] == "property")
  {
    PlyProperty property;
    if (header.Elements.empty() || !ReadPropertyLine(w, property))
    {
      return Fail(error, number,
        header.Elements.empty() ? "PLY property before any element: " + quoted
                                : "bad PLY property line " + quoted);
    }
    header.Elements.back().Properties.push_back(std::move(property));
    return true;
  }
  done = w[0] == "end_header";
  return done || Fail(error, number, "unknown PLY header line " + quoted);
}

/** Index of the property called name (a scalar unless list), or -1. */
int FindProperty(const PlyElement& e, std::string_view name, bool list)
{
  for (int k = 0; k < static_cast<int>(e.Properties.size()); ++k)
  {
    if (e.Properties[k].Name == name && e.Properties[k].IsList == list)
    {
      return k;
    }
  }
  return -1;
}

/** The vertex element's x, y, z and the face element's index list. */
bool FindGeometry(PlyHeader& header, long long line, ParseError& error)
{
  for (int e = 0; e < static_cast<int>(header.Elements.size()); ++e)
  {
    const std::string& name = header.Elements[e].Name;
    if (name != "vertex" && name != "face")
    {
      continue;
    }
    int& slot = name == "vertex" ? header.Vertex : header.Face;
    if (slot >= 0)
    {
      return Fail(error, line, "PLY header has two '" + name + "' elements");
    }
    slot = e;
  }
  if (header.Vertex < 0)
  {
    return Fail(error, line, "PLY header has no vertex element");
  }
  const PlyElement& vertex = header.Elements[header.Vertex];
  header.X = FindProperty(vertex, "x", false);
  header.Y = FindProperty(vertex, "y", false);
  header.Z = FindProperty(vertex, "z", false);
  if (header.X < 0 || header.Y < 0 || header.Z < 0)
  {
    return Fail(error, line, "PLY vertex element has no x, y and z properties");
  }
  if (header.Face >= 0)
  {
    const PlyElement& face = header.Elements[header.Face];
    header.Indices = FindProperty(face, "vertex_indices", true);
    header.Indices =
      header.Indices >= 0 ? header.Indices : FindProperty(face, "vertex_index", true);
    if (header.Indices < 0 || !IsInteger(face.Properties[header.Indices].Type))
    {
      return Fail(error, line, "PLY face element has no vertex_indices list of integers");
    }
  }
  return true;
}

/** Which coordinate property k of the vertex element holds: 0, 1, 2, or 3 for none. */
int AxisOf(const PlyHeader& header, int k)
{
  return k == header.X ? 0 : k == header.Y ? 1 : k == header.Z ? 2 : 3;
}

/** What both body parsers read from and write to. */
struct Body
{
  const char* Begin;
  const char* End;
  const PlyHeader& Header;
  PolygonSoup& Soup;
  ParseError& Error;
};

// --- ASCII body ------------------------------------------------------------------------

struct AsciiBody : Body
{

  /** Fails on the line of at; at the end of the text, on its last line. */
  bool Fail(const char* at, const std::string& what)
  {
    this->Error.Line =
      at == this->End ? LineCount(this->Begin, this->End) : LineNumberAt(this->Begin, at);
    this->Error.Message = what;
    return false;
  }

  std::string Where(const PlyElement& e, long long i) const
  {
    return e.Name + " " + std::to_string(i) + " of " + std::to_string(e.Count);
  }

  /** A value of type t at p (integer types need an integer). */
  bool Value(const char*& p, PlyType t, double& value, long long& integer)
  {
    p = SkipBlanks(p, this->End);
    const char* q = IsInteger(t) ? ParseInteger(p, this->End, NoComment, integer)
                                 : ParseReal(p, this->End, NoComment, value);
    if (q && IsInteger(t))
    {
      long long lo, hi;
      RangeOf(t, lo, hi);
      value = static_cast<double>(integer);
      q = integer >= lo && integer <= hi ? q : nullptr;
    }
    if (q && t == PlyType::Float32)
    {
      value = static_cast<double>(static_cast<float>(value)); // as VTK stores it
    }
    if (!q)
    {
      return false;
    }
    p = q;
    return true;
  }

  bool BadValue(const char* p, const PlyElement& e, long long i, const PlyProperty& property)
  {
    const char* at = SkipBlanks(p, this->End);
    if (at == this->End)
    {
      return this->Fail(at, "PLY file ends in " + this->Where(e, i));
    }
    return this->Fail(at,
      "PLY " + this->Where(e, i) + ": expected a value of property '" + property.Name +
        "', found " + Quote(TokenAt(at, this->End)));
  }

  /** A list property: its count, then its items; the face's index list goes to the soup. */
  bool List(
    const char*& p, const PlyElement& e, long long i, const PlyProperty& property, bool indices)
  {
    double ignored = 0;
    long long n = 0;
    if (!this->Value(p, property.CountType, ignored, n) || n < 0)
    {
      return this->BadValue(p, e, i, property);
    }
    const long long vertices = this->Header.Elements[this->Header.Vertex].Count;
    for (long long k = 0; k < n; ++k)
    {
      long long id = 0;
      if (!this->Value(p, property.Type, ignored, id))
      {
        return this->BadValue(p, e, i, property);
      }
      if (indices && (id < 0 || id >= vertices))
      {
        return this->Fail(p,
          "PLY face " + std::to_string(i) + " uses vertex " + std::to_string(id) + ", outside 0.." +
            std::to_string(vertices - 1));
      }
      if (indices)
      {
        this->Soup.Connectivity.push_back(static_cast<Id>(id));
      }
    }
    return true;
  }

  /** One element instance: one line with exactly its properties' values. */
  bool Instance(const char*& p, int element, long long i)
  {
    const PlyElement& e = this->Header.Elements[element];
    const bool isVertex = element == this->Header.Vertex, isFace = element == this->Header.Face;
    double xyz[3] = { 0, 0, 0 };
    for (int k = 0; k < static_cast<int>(e.Properties.size()); ++k)
    {
      const PlyProperty& property = e.Properties[k];
      double value = 0;
      long long integer = 0;
      if (property.IsList ? !this->List(p, e, i, property, isFace && k == this->Header.Indices)
                          : !this->Value(p, property.Type, value, integer))
      {
        return property.IsList ? false : this->BadValue(p, e, i, property);
      }
      const int axis = AxisOf(this->Header, k);
      if (isVertex && axis < 3)
      {
        xyz[axis] = value;
      }
    }
    p = SkipBlanks(p, this->End);
    if (p != this->End && *p != '\n')
    {
      return this->Fail(p,
        "PLY " + this->Where(e, i) + " has more values than its " +
          std::to_string(e.Properties.size()) + " properties, found " +
          Quote(TokenAt(p, this->End)));
    }
    if (isVertex)
    {
      this->Soup.Points.push_back(xyz[0]);
      this->Soup.Points.push_back(xyz[1]);
      this->Soup.Points.push_back(xyz[2]);
    }
    if (isFace && !CloseFace(this->Soup))
    {
      return this->Fail(p, TooManyCorners);
    }
    return true;
  }

  bool Parse()
  {
    const char* p = this->Begin + this->Header.BodyOffset;
    for (int element = 0; element < static_cast<int>(this->Header.Elements.size()); ++element)
    {
      const PlyElement& e = this->Header.Elements[element];
      for (long long i = 0; i < e.Count && !e.Properties.empty(); ++i)
      {
        // The next line with content (blank lines are skipped).
        while (p != this->End && (IsBlank(*p) || *p == '\n'))
        {
          ++p;
        }
        if (p == this->End)
        {
          return this->Fail(p, "PLY file ends in " + this->Where(e, i));
        }
        if (!this->Instance(p, element, i))
        {
          return false;
        }
      }
    }
    return true;
  }
};

// --- binary body -----------------------------------------------------------------------

/** The value of type T in the first sizeof(T) bytes of b (host order). */
template<typename T>
double Load(const unsigned char* b)
{
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

/** A binary value of type t at p, its bytes reversed if swap (file and host differ). */
double BinaryValue(const char* p, PlyType t, bool swap)
{
  unsigned char b[8];
  const int n = SizeOf(t);
  for (int k = 0; k < n; ++k)
  {
    b[k] = static_cast<unsigned char>(p[swap ? n - 1 - k : k]);
  }
  switch (t)
  {
    case PlyType::Int8:
      return static_cast<signed char>(b[0]);
    case PlyType::UInt8:
      return b[0];
    case PlyType::Int16:
      return Load<std::int16_t>(b);
    case PlyType::UInt16:
      return Load<std::uint16_t>(b);
    case PlyType::Int32:
      return Load<std::int32_t>(b);
    case PlyType::UInt32:
      return Load<std::uint32_t>(b);
    case PlyType::Float32:
      return Load<float>(b);
    case PlyType::Float64:
    default:
      return Load<double>(b);
  }
}

struct BinaryBody : Body
{
  bool Swap;

  bool Ends(const char* p, const PlyElement& e, long long i)
  {
    this->Error.Line = -1;
    this->Error.Message = "PLY file ends in " + e.Name + " " + std::to_string(i) + " of " +
      std::to_string(e.Count) + " (byte " + std::to_string(p - this->Begin) + ")";
    return false;
  }

  /** Bytes of one instance if the element has no list, else 0. */
  static long long FixedSize(const PlyElement& e)
  {
    long long size = 0;
    for (const PlyProperty& property : e.Properties)
    {
      if (property.IsList)
      {
        return 0;
      }
      size += SizeOf(property.Type);
    }
    return size;
  }

  /** An element without lists: size checked once, then read in a tight loop. */
  bool FixedElement(const char*& p, int element, long long size)
  {
    const PlyElement& e = this->Header.Elements[element];
    const long long available = (this->End - p) / size;
    if (available < e.Count)
    {
      return this->Ends(p + available * size, e, available);
    }
    if (element == this->Header.Vertex)
    {
      const auto& props = e.Properties;
      long long offset[3] = { 0, 0, 0 }, at = 0;
      for (int k = 0; k < static_cast<int>(props.size()); ++k)
      {
        const int axis = AxisOf(this->Header, k);
        if (axis < 3)
        {
          offset[axis] = at;
        }
        at += SizeOf(props[k].Type);
      }
      const PlyType types[3] = { props[this->Header.X].Type, props[this->Header.Y].Type,
        props[this->Header.Z].Type };
      for (long long i = 0; i < e.Count; ++i, p += size)
      {
        for (int a = 0; a < 3; ++a)
        {
          this->Soup.Points.push_back(BinaryValue(p + offset[a], types[a], this->Swap));
        }
      }
      return true;
    }
    p += e.Count * size;
    return true;
  }

  /** One list: count and items within the file; the face's index list goes to the soup. */
  bool List(
    const char*& p, const PlyElement& e, long long i, const PlyProperty& property, bool indices)
  {
    const int countSize = SizeOf(property.CountType), itemSize = SizeOf(property.Type);
    if (this->End - p < countSize)
    {
      return this->Ends(p, e, i);
    }
    const double count = BinaryValue(p, property.CountType, this->Swap);
    p += countSize;
    if (count < 0 || (this->End - p) / itemSize < count)
    {
      if (count < 0)
      {
        this->Error.Line = -1;
        this->Error.Message = "PLY " + e.Name + " " + std::to_string(i) + " has a list of " +
          std::to_string(static_cast<long long>(count)) + " items";
        return false;
      }
      return this->Ends(p, e, i);
    }
    const long long n = static_cast<long long>(count);
    const long long vertices = this->Header.Elements[this->Header.Vertex].Count;
    for (long long k = 0; indices && k < n; ++k)
    {
      const double id = BinaryValue(p + k * itemSize, property.Type, this->Swap);
      if (id < 0 || id >= static_cast<double>(vertices))
      {
        this->Error.Line = -1;
        this->Error.Message = "PLY face " + std::to_string(i) + " uses vertex " +
          std::to_string(static_cast<long long>(id)) + ", outside 0.." +
          std::to_string(vertices - 1);
        return false;
      }
      this->Soup.Connectivity.push_back(static_cast<Id>(id));
    }
    p += n * itemSize;
    return true;
  }

  /** An element with lists, one instance after the other (the points too, if it is the
   * vertex element). */
  bool ListElement(const char*& p, int element)
  {
    const PlyElement& e = this->Header.Elements[element];
    const bool isVertex = element == this->Header.Vertex, isFace = element == this->Header.Face;
    for (long long i = 0; i < e.Count; ++i)
    {
      double xyz[3] = { 0, 0, 0 };
      for (int k = 0; k < static_cast<int>(e.Properties.size()); ++k)
      {
        const PlyProperty& property = e.Properties[k];
        if (property.IsList)
        {
          if (!this->List(p, e, i, property, isFace && k == this->Header.Indices))
          {
            return false;
          }
          continue;
        }
        if (this->End - p < SizeOf(property.Type))
        {
          return this->Ends(p, e, i);
        }
        const int axis = AxisOf(this->Header, k);
        if (isVertex && axis < 3)
        {
          xyz[axis] = BinaryValue(p, property.Type, this->Swap);
        }
        p += SizeOf(property.Type);
      }
      if (isVertex)
      {
        this->Soup.Points.insert(this->Soup.Points.end(), xyz, xyz + 3);
      }
      if (isFace && !this->EndFace())
      {
        return false;
      }
    }
    return true;
  }

  bool EndFace()
  {
    if (!CloseFace(this->Soup))
    {
      this->Error.Line = -1;
      this->Error.Message = TooManyCorners;
      return false;
    }
    return true;
  }

  bool Parse()
  {
    const char* p = this->Begin + this->Header.BodyOffset;
    for (int element = 0; element < static_cast<int>(this->Header.Elements.size()); ++element)
    {
      const PlyElement& e = this->Header.Elements[element];
      const long long size = FixedSize(e);
      if (e.Properties.empty())
      {
        continue; // no values: its instances take no bytes
      }
      if (size > 0 ? !this->FixedElement(p, element, size) : !this->ListElement(p, element))
      {
        return false;
      }
    }
    return true;
  }
};

} // namespace

bool PlyHeader::SinglePrecisionPoints() const
{
  if (this->Vertex < 0 || this->X < 0 || this->Y < 0 || this->Z < 0)
  {
    return false;
  }
  const auto& p = this->Elements[this->Vertex].Properties;
  return p[this->X].Type == PlyType::Float32 && p[this->Y].Type == PlyType::Float32 &&
    p[this->Z].Type == PlyType::Float32;
}

bool ParsePlyHeader(std::string_view text, PlyHeader& header, ParseError& error)
{
  header = PlyHeader();
  const char* begin = text.data();
  const char* end = begin + text.size();
  const char* eol = LineEnd(begin, end);
  std::string_view magic(begin, static_cast<std::size_t>(eol - begin));
  while (!magic.empty() && IsBlank(magic.back()))
  {
    magic.remove_suffix(1);
  }
  if (magic != "ply")
  {
    return Fail(error, 1, "not a PLY file (no 'ply' magic line)");
  }
  bool haveFormat = false, done = false;
  long long number = 1;
  for (const char* p = eol; p != end && p + 1 != end && !done;)
  {
    ++p; // past '\n'
    ++number;
    eol = LineEnd(p, end);
    if (!ReadHeaderLine(std::string_view(p, static_cast<std::size_t>(eol - p)), number, header,
          haveFormat, done, error))
    {
      return false;
    }
    header.BodyOffset = static_cast<std::size_t>((eol == end ? eol : eol + 1) - begin);
    p = eol;
  }
  if (!done)
  {
    return Fail(error, number, "PLY header has no end_header");
  }
  if (!haveFormat)
  {
    return Fail(error, number, "PLY header without a format line");
  }
  return FindGeometry(header, number, error);
}

bool ParsePlyBody(
  std::string_view text, const PlyHeader& header, PolygonSoup& soup, ParseError& error)
{
  const long long bytes = static_cast<long long>(text.size() - header.BodyOffset);
  // Reserve from the counts only what the body can hold (a binary vertex has at least 3
  // bytes, an ASCII one 6; a face at least 1 and 4), so that a corrupt count is reported as a
  // truncated file.
  const long long nv = header.Elements[header.Vertex].Count;
  const long long nf = header.Face >= 0 ? header.Elements[header.Face].Count : 0;
  if (nv > MaxId || nf > MaxId)
  {
    return Fail(error, -1, "more than 2^31 - 1 PLY vertices or faces");
  }
  ReserveWithHugePages(soup.Points, 3 * static_cast<std::size_t>(std::min(nv, bytes / 3 + 1)));
  ReserveWithHugePages(soup.Offsets, static_cast<std::size_t>(std::min(nf, bytes) + 1));
  ReserveWithHugePages(
    soup.Connectivity, 3 * static_cast<std::size_t>(std::min(nf, bytes / 4 + 1)));
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (header.Format == PlyFormat::Ascii)
  {
    return AsciiBody{ { begin, end, header, soup, error } }.Parse();
  }
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  const bool swap = header.Format == PlyFormat::BinaryLittleEndian;
#else
  const bool swap = header.Format == PlyFormat::BinaryBigEndian;
#endif
  return BinaryBody{ { begin, end, header, soup, error }, swap }.Parse();
}

bool ParsePly(std::string_view text, PolygonSoup& soup, ParseError& error, PlyHeader* header)
{
  soup = PolygonSoup();
  PlyHeader h;
  if (!ParsePlyHeader(text, h, error) || !ParsePlyBody(text, h, soup, error))
  {
    soup = PolygonSoup();
    return false;
  }
  if (header)
  {
    *header = std::move(h);
  }
  return true;
}

} // namespace curvaturecycles
