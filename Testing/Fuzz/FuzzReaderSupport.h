// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FuzzReaderSupport.h
 * @brief What the reader fuzz targets share: abort on a violated invariant, an in-memory
 * file for the VTK readers (which take a file name), VTK messages counted but not printed,
 * the checks of a parser's refusal and of an accepted soup.
 */
#ifndef FuzzReaderSupport_h
#define FuzzReaderSupport_h

#include "CoreTypes.h"
#include "MeshFileParsing.h"
#include "TextScanner.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace curvaturecycles
{
namespace fuzzing
{

inline void Require(bool ok, const char* target, const char* what)
{
  if (!ok)
  {
    std::fprintf(stderr, "%s: invariant violated: %s\n", target, what);
    std::abort();
  }
}

/** An in-memory file (memfd) rewritten for every input; its /proc/self/fd path. */
inline const std::string& MemoryFile(const uint8_t* data, size_t size)
{
  static int fd = -1;
  static std::string path;
  if (fd < 0)
  {
    fd = memfd_create("fuzz.input", 0);
    Require(fd >= 0, "fuzz", "memfd_create");
    path = "/proc/self/fd/" + std::to_string(fd);
    // Errors on bad input are expected: observers count them, nothing is printed
    // (GlobalWarningDisplayOff would also silence the observers).
    vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  Require(ftruncate(fd, 0) == 0, "fuzz", "ftruncate");
  Require(pwrite(fd, data, size, 0) == static_cast<ssize_t>(size), "fuzz", "pwrite");
  return path;
}

/** Error and warning events of one algorithm, with the last error's text. */
struct Messages
{
  int Errors = 0, Warnings = 0;
  std::string LastError, LastWarning;
  static void Record(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<Messages*>(clientData);
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    if (event == vtkCommand::ErrorEvent)
    {
      ++self->Errors;
      self->LastError = text;
    }
    else
    {
      ++self->Warnings;
      self->LastWarning = text;
    }
  }
  void Watch(vtkAlgorithm* a)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&Messages::Record);
    cb->SetClientData(this);
    a->AddObserver(vtkCommand::ErrorEvent, cb);
    a->AddObserver(vtkCommand::WarningEvent, cb);
  }
};

/** Every face has ids in range, offsets grow, the connectivity is what the offsets say. */
inline bool WellFormed(const PolygonSoup& soup)
{
  if (soup.Offsets.empty() || soup.Offsets.front() != 0 ||
    soup.Offsets.back() != static_cast<Id>(soup.Connectivity.size()) || soup.Points.size() % 3)
  {
    return false;
  }
  for (std::size_t f = 0; f + 1 < soup.Offsets.size(); ++f)
  {
    if (soup.Offsets[f + 1] < soup.Offsets[f])
    {
      return false;
    }
  }
  for (Id id : soup.Connectivity)
  {
    if (id < 0 || id >= soup.NumberOfPoints())
    {
      return false;
    }
  }
  return true;
}

/**
 * A parser's refusal of text is clean: nothing half-read, a message, and an error line of
 * the input (or -1, no line, where lineless: a binary body has none).
 */
inline void RequireCleanRefusal(std::string_view text, const PolygonSoup& soup,
  const ParseError& error, const char* target, bool lineless)
{
  Require(soup.Points.empty() && soup.NumberOfFaces() == 0, target, "nothing half-read");
  const long long lines = text::LineCount(text.data(), text.data() + text.size());
  const bool inInput = error.Line >= 1 && error.Line <= std::max(1LL, lines);
  Require(inInput || (lineless && error.Line == -1), target,
    lineless ? "error names a line of the input, or none (binary)" : "error names a line");
  Require(!error.Message.empty(), target, "error has a message");
}

/**
 * The parser targets' common start: `parse(text, soup, error)` (ParseObj, ParsePly, ...)
 * either refuses cleanly (RequireCleanRefusal: false) or accepts a well-formed soup (true).
 */
template<typename Parse>
bool ParsedWellFormed(
  std::string_view text, Parse&& parse, PolygonSoup& soup, const char* target, bool lineless)
{
  ParseError error;
  if (!parse(text, soup, error))
  {
    RequireCleanRefusal(text, soup, error, target, lineless);
    return false;
  }
  Require(WellFormed(soup), target, "accepted soup well formed");
  return true;
}

} // namespace fuzzing
} // namespace curvaturecycles

#endif
