// SPDX-License-Identifier: BSD-3-Clause
// OBJ: vertices and polygons (MeshFileParsing.h). What vtkOBJReader (VTK 9.1) accepts for
// "v" and "f", stricter where it reads garbage silently: a "v" line needs three numbers (VTK
// keeps the previous values), a face index must be in range (VTK passes it on), a number
// must be a whole token.
#include "HugePages.h"
#include "MeshFileParsing.h"
#include "TextScanner.h"

#include <algorithm>
#include <limits>

namespace curvaturecycles
{

using namespace text;

namespace
{

constexpr char Hash = '#';
constexpr long long MaxId = std::numeric_limits<Id>::max();

/** An index kind of a face corner: vertex, texture coordinate, normal. */
struct IndexKind
{
  const char* Name;
  const char* Plural;
  long long Count = 0;       ///< statements read so far
  long long MaxPositive = 0; ///< largest positive index used (checked at the end of file)
  const char* MaxAt = nullptr;
};

struct ObjParser
{
  const char* Begin;
  const char* End;
  PolygonSoup& Soup;
  ParseError& Error;
  IndexKind Kinds[3] = { { "vertex", "vertices" }, { "texture coordinate", "texture coordinates" },
    { "normal", "normals" } };

  bool Fail(const char* at, const std::string& what)
  {
    this->Error.Line = LineNumberAt(this->Begin, at);
    this->Error.Message = what;
    return false;
  }

  /** "v x y z [w | r g b]": three coordinates, the rest ignored. */
  bool ReadVertex(const char*& p)
  {
    double xyz[3];
    for (int k = 0; k < 3; ++k)
    {
      p = SkipBlanks(p, this->End);
      const char* q = ParseReal(p, this->End, Hash, xyz[k]);
      if (!q)
      {
        std::string_view t = TokenAt(p, this->End);
        return this->Fail(p,
          "Error reading 'v': expected three coordinates, found " +
            Quote(t.substr(0, t.find(Hash))));
      }
      p = q;
    }
    if (++this->Kinds[0].Count > MaxId)
    {
      return this->Fail(p, "more than 2^31 - 1 vertices");
    }
    this->Soup.Points.push_back(xyz[0]);
    this->Soup.Points.push_back(xyz[1]);
    this->Soup.Points.push_back(xyz[2]);
    return true;
  }

  /**
   * Resolves a 1-based or negative (relative) index of kind k to a 0-based one; positive
   * ones are checked against the file's total at the end (vtkOBJReader allows forward
   * references), negative ones against what was read so far.
   */
  bool Resolve(long long index, int k, const char* at, long long& id)
  {
    IndexKind& kind = this->Kinds[k];
    if (index > 0)
    {
      if (index > kind.MaxPositive)
      {
        kind.MaxPositive = index;
        kind.MaxAt = at;
      }
      id = index - 1;
      return true;
    }
    id = kind.Count + index;
    if (index == 0 || id < 0)
    {
      return this->Fail(at,
        "Error reading 'f': " + std::string(kind.Name) + " index " + std::to_string(index) +
          (index == 0 ? " (OBJ indices start at 1)"
                      : " refers before the first " + std::string(kind.Name) + " (" +
                std::to_string(kind.Count) + " read so far)"));
    }
    return true;
  }

  /** One corner "v", "v/vt", "v/vt/vn" or "v//vn" at p; form gets bit 1 (vt) and 2 (vn). */
  bool ReadCorner(const char*& p, int& form, long long& vertex)
  {
    const char* at = p;
    long long index[3] = { 0, 0, 0 };
    form = 0;
    const char* q = ParseIntegerPrefix(p, this->End, index[0]);
    if (q && q != this->End && *q == '/')
    {
      ++q;
      if (q != this->End && *q == '/')
      {
        q = ParseIntegerPrefix(q + 1, this->End, index[2]);
        form = 2;
      }
      else if ((q = ParseIntegerPrefix(q, this->End, index[1])))
      {
        form = 1;
        if (q != this->End && *q == '/')
        {
          q = ParseIntegerPrefix(q + 1, this->End, index[2]);
          form = 3;
        }
      }
    }
    if (!q || !AtTokenEnd(q, this->End, Hash))
    {
      return this->Fail(at,
        "Error reading 'f': expected a vertex index (v, v/vt, v/vt/vn or v//vn), found " +
          Quote(TokenAt(at, this->End)));
    }
    p = q;
    long long id = 0;
    for (int k = 0; k < 3; ++k)
    {
      const bool present = k == 0 || (form & k);
      if (present && !this->Resolve(index[k], k, at, k == 0 ? vertex : id))
      {
        return false;
      }
    }
    return true;
  }

  /** A '\' ending the line: the face goes on on the next line (as vtkOBJReader reads it). */
  bool AtContinuation(const char*& p)
  {
    if (*p != '\\')
    {
      return false;
    }
    const char* q = p + 1;
    q += (q != this->End && *q == '\r') ? 1 : 0;
    if (q == this->End || *q != '\n')
    {
      return false;
    }
    p = q + 1;
    return true;
  }

  /** "f c0 c1 c2 ...": at least three corners of one form. */
  bool ReadFace(const char*& p)
  {
    const char* start = p;
    int faceForm = -1;
    long long corners = 0;
    for (;;)
    {
      p = SkipBlanks(p, this->End);
      if (p == this->End || *p == '\n' || *p == Hash)
      {
        break;
      }
      if (this->AtContinuation(p))
      {
        if (p == this->End)
        {
          return this->Fail(start, "Error reading 'f': continuation at the end of the file");
        }
        continue;
      }
      int form = 0;
      long long vertex = 0;
      const char* at = p;
      if (!this->ReadCorner(p, form, vertex))
      {
        return false;
      }
      if (faceForm >= 0 && form != faceForm)
      {
        return this->Fail(at, "Error reading 'f': corners mix the forms v, v/vt, v/vt/vn, v//vn");
      }
      faceForm = form;
      if (vertex > MaxId)
      {
        return this->Fail(at, "Error reading 'f': vertex index out of range");
      }
      this->Soup.Connectivity.push_back(static_cast<Id>(vertex));
      ++corners;
    }
    if (corners < 3)
    {
      return this->Fail(start,
        "Error reading 'f': a face needs at least 3 vertices, found " + std::to_string(corners));
    }
    if (static_cast<long long>(this->Soup.Connectivity.size()) > MaxId)
    {
      return this->Fail(start, "more than 2^31 - 1 face corners");
    }
    this->Soup.Offsets.push_back(static_cast<Id>(this->Soup.Connectivity.size()));
    return true;
  }

  /**
   * Lines and points ("l", "p") may continue as faces do; skipped with their continuation.
   * As in vtkOBJReader, only a '\' that is a token of its own continues ("l 1 2 \"); one
   * glued to an index ("l 1 2\") does not, and the next line is a statement.
   */
  void SkipStatement(const char*& p, bool continues)
  {
    for (;;)
    {
      p = LineEnd(p, this->End);
      const char* q = p;
      q -= (q > this->Begin && q[-1] == '\r') ? 1 : 0;
      if (!continues || p == this->End || q - this->Begin < 2 || q[-1] != '\\' || !IsBlank(q[-2]))
      {
        return;
      }
      ++p;
    }
  }

  /** Positive indices may point forward (vtkOBJReader resolves them at the end). */
  bool CheckForwardIndices()
  {
    for (const IndexKind& kind : this->Kinds)
    {
      if (kind.MaxPositive > kind.Count)
      {
        return this->Fail(kind.MaxAt,
          "Error reading 'f': " + std::string(kind.Name) + " index " +
            std::to_string(kind.MaxPositive) + " is beyond the " + std::to_string(kind.Count) +
            " " + (kind.Count == 1 ? kind.Name : kind.Plural) + " of the file");
      }
    }
    return true;
  }

  bool Parse()
  {
    const char* p = this->Begin;
    while (p != this->End)
    {
      p = SkipBlanks(p, this->End);
      if (p == this->End)
      {
        break;
      }
      const char* command = p;
      while (p != this->End && !IsBlank(*p) && *p != '\n')
      {
        ++p;
      }
      const std::string_view c(command, static_cast<std::size_t>(p - command));
      if (c == "v")
      {
        if (!this->ReadVertex(p))
        {
          return false;
        }
      }
      else if (c == "f")
      {
        if (!this->ReadFace(p))
        {
          return false;
        }
      }
      else if (c == "vt" || c == "vn")
      {
        ++this->Kinds[c == "vt" ? 1 : 2].Count;
      }
      this->SkipStatement(p, c == "l" || c == "p");
      p += p != this->End ? 1 : 0;
    }
    return this->CheckForwardIndices();
  }
};

} // namespace

bool ParseObj(std::string_view text, PolygonSoup& soup, ParseError& error)
{
  soup = PolygonSoup();
  // No counts in an OBJ file: reserve for a typical mix (a "v" line of three full doubles
  // is about 60 bytes, two triangles per vertex); the vectors grow beyond if needed.
  const std::size_t bytes = text.size();
  ReserveWithHugePages(soup.Points, 3 * (bytes / 60));
  ReserveWithHugePages(soup.Connectivity, 6 * (bytes / 60));
  ReserveWithHugePages(soup.Offsets, 2 * (bytes / 60) + 1);
  ObjParser parser{ text.data(), text.data() + text.size(), soup, error };
  if (!parser.Parse())
  {
    soup = PolygonSoup();
    return false;
  }
  return true;
}

} // namespace curvaturecycles
