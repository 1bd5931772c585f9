// SPDX-License-Identifier: BSD-3-Clause
// Issue 16 item 3: MB/s of the mesh readers on one core, and the command line as a whole.
//
//   BenchMeshReaders [--runs N] [--workdir DIR] [--mesh FILE.off] [--cli PATH]
//                    [--cli-before PATH] [--smoke]
//
// Writes one surface (the 497k-face genus-4 plate of BenchMeshes.h, and the same with every
// coordinate jittered so that each holds 17 significant digits, as a scanned or subdivided
// model does; or --mesh) as OFF, OBJ, PLY ASCII and PLY binary (float coordinates, as PLY
// writers do), then reads each file N times (default 5) with
// - the VTK-free parser alone (MappedFile + ParseOff/ParseObj/ParsePly),
// - the module's reader (vtkOFFReader, vtkSurfaceOBJReader, vtkSurfacePLYReader),
// - VTK's reader (vtkOBJReader, vtkPLYReader) and, for OFF, the former stream-based reader
//   (Testing/Cxx/LegacyOFFReader.h),
// each run in a fresh child process (a first read into fresh memory, as the command line
// makes it), and prints medians: wall and CPU (user + sys) MB/s and minor page faults; the
// OFF parser
// also without the huge-page advice; and PolyDataToSoup, the conversion every filter makes.
// With --cli (and --cli-before, the binary before the new readers) it runs
// `curvature-cycles FILE.off --weights min -o out.vtp` 3 times each: wall, user, sys, peak
// RSS, and the read stage the CLI reports. Single thread (VTK_SMP_MAX_THREADS=1 for the
// readers; the CLI as users run it). --smoke: a tiny mesh, checks that every reader gives the
// same surface, no timing (the CTest run).
#include "BenchMeshes.h"
#include "HugePages.h"
#include "LegacyOFFReader.h"
#include "MappedFile.h"
#include "MeshFileParsing.h"
#include "MeshFiles.h"
#include "SurfaceComparison.h"
#include "vtkCurvatureCyclesConversion.h"
#include "vtkOFFReader.h"
#include "vtkSurfaceOBJReader.h"
#include "vtkSurfacePLYReader.h"

#include <vtkCellArray.h>
#include <vtkExecutive.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace curvaturecycles;

namespace
{

struct Sample
{
  double Wall = 0, Cpu = 0;
  long Faults = 0;
};

double CpuSeconds()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

long MinorFaults()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

/**
 * Runs `run` once in a fresh child process (fork), as the command line reads a file once
 * into fresh memory: the page faults and huge pages are those of a first read, not of
 * memory that an earlier run left to the allocator.
 */
Sample Measure(const std::function<void()>& run)
{
  int fds[2];
  Sample s;
  if (pipe(fds) != 0)
  {
    return s;
  }
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fds[0]);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = CpuSeconds();
    const long f0 = MinorFaults();
    run();
    Sample c;
    c.Wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    c.Cpu = CpuSeconds() - c0;
    c.Faults = MinorFaults() - f0;
    const ssize_t n = write(fds[1], &c, sizeof(c));
    _exit(n == sizeof(c) ? 0 : 1);
  }
  close(fds[1]);
  const ssize_t n = pid > 0 ? read(fds[0], &s, sizeof(s)) : 0;
  close(fds[0]);
  int status = 0;
  if (pid > 0)
  {
    waitpid(pid, &status, 0);
  }
  return n == sizeof(s) ? s : Sample();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

std::size_t FileSize(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0 ? static_cast<std::size_t>(st.st_size) : 0;
}

// --- writers ---------------------------------------------------------------------------

void WriteObj(const PolygonSoup& s, const std::string& path)
{
  FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f, "# BenchMeshReaders\n");
  for (Id p = 0; p < s.NumberOfPoints(); ++p)
  {
    std::fprintf(
      f, "v %.17g %.17g %.17g\n", s.Points[3 * p], s.Points[3 * p + 1], s.Points[3 * p + 2]);
  }
  for (Id c = 0; c < s.NumberOfFaces(); ++c)
  {
    std::fprintf(f, "f");
    for (Id k = s.Offsets[c]; k < s.Offsets[c + 1]; ++k)
    {
      std::fprintf(f, " %d", s.Connectivity[k] + 1);
    }
    std::fprintf(f, "\n");
  }
  std::fclose(f);
}

/** PLY with float x, y, z and "list uchar int vertex_indices", as VTK and most tools write. */
void WritePly(const PolygonSoup& s, const std::string& path, bool binary)
{
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fprintf(f,
    "ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
    "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n",
    binary ? "binary_little_endian" : "ascii", s.NumberOfPoints(), s.NumberOfFaces());
  for (Id p = 0; p < s.NumberOfPoints(); ++p)
  {
    const float x[3] = { static_cast<float>(s.Points[3 * p]),
      static_cast<float>(s.Points[3 * p + 1]), static_cast<float>(s.Points[3 * p + 2]) };
    if (binary)
    {
      std::fwrite(x, 4, 3, f);
    }
    else
    {
      std::fprintf(f, "%.9g %.9g %.9g\n", x[0], x[1], x[2]);
    }
  }
  for (Id c = 0; c < s.NumberOfFaces(); ++c)
  {
    const auto n = static_cast<unsigned char>(s.Offsets[c + 1] - s.Offsets[c]);
    if (binary)
    {
      std::fwrite(&n, 1, 1, f);
      std::fwrite(&s.Connectivity[s.Offsets[c]], 4, n, f);
      continue;
    }
    std::fprintf(f, "%d", n);
    for (Id k = s.Offsets[c]; k < s.Offsets[c + 1]; ++k)
    {
      std::fprintf(f, " %d", s.Connectivity[k]);
    }
    std::fprintf(f, "\n");
  }
  std::fclose(f);
}

// --- readers ---------------------------------------------------------------------------

enum class Format
{
  Off,
  Obj,
  PlyAscii,
  PlyBinary
};

bool ParseOnly(const std::string& path, Format format, PolygonSoup& soup)
{
  MappedFile file;
  std::string why;
  ParseError error;
  if (!file.Open(path, why))
  {
    return false;
  }
  return format == Format::Off ? ParseOff(file.Text(), soup, error)
    : format == Format::Obj    ? ParseObj(file.Text(), soup, error)
                               : ParsePly(file.Text(), soup, error);
}

template<typename ReaderT>
vtkSmartPointer<vtkPolyData> RunVtkReader(const std::string& path)
{
  vtkNew<ReaderT> reader;
  reader->SetFileName(path.c_str());
  reader->GetExecutive()->Update();
  return reader->GetOutput();
}

struct ReaderCase
{
  const char* Name;
  std::function<vtkSmartPointer<vtkPolyData>(const std::string&)> Read;
};

std::vector<ReaderCase> ReadersFor(Format format)
{
  if (format == Format::Off)
  {
    return { { "vtkOFFReader (new)", &RunVtkReader<vtkOFFReader> },
      { "former vtkOFFReader (streams)",
        [](const std::string& path)
        {
          auto out = vtkSmartPointer<vtkPolyData>::New();
          std::string error;
          legacy::ReadOff(path, out, error);
          return out;
        } } };
  }
  if (format == Format::Obj)
  {
    return { { "vtkSurfaceOBJReader (new)", &RunVtkReader<vtkSurfaceOBJReader> },
      { "vtkOBJReader (VTK 9.1)", &RunVtkReader<vtkOBJReader> } };
  }
  return { { "vtkSurfacePLYReader (new)", &RunVtkReader<vtkSurfacePLYReader> },
    { "vtkPLYReader (VTK 9.1)", &RunVtkReader<vtkPLYReader> } };
}

void PrintRow(const char* file, std::size_t bytes, const char* reader, const std::vector<Sample>& s)
{
  std::vector<double> wall, cpu, faults;
  for (const Sample& x : s)
  {
    wall.push_back(x.Wall);
    cpu.push_back(x.Cpu);
    faults.push_back(static_cast<double>(x.Faults));
  }
  const double mb = bytes / 1e6;
  std::printf("| %s | %.1f | %s | %.0f | %.0f | %.0f | %.0f | %.0f |\n", file, mb, reader,
    1e3 * Median(wall), mb / Median(wall), 1e3 * Median(cpu), mb / std::max(Median(cpu), 1e-9),
    Median(faults));
  std::fflush(stdout);
}

/** Reads one file with every reader; false if they disagree. */
bool BenchFile(const std::string& name, const std::string& path, Format format, int runs)
{
  const std::size_t bytes = FileSize(path);
  std::vector<Sample> parse;
  PolygonSoup soup;
  bool ok = true;
  for (int r = 0; r < runs; ++r)
  {
    parse.push_back(Measure([&] { ParseOnly(path, format, soup); }));
  }
  ok = ParseOnly(path, format, soup);
  PrintRow(name.c_str(), bytes, "parser alone (MeshFileParsing.h)", parse);
  if (format == Format::Off)
  {
    SetHugePagesEnabled(false);
    std::vector<Sample> noHuge;
    for (int r = 0; r < runs; ++r)
    {
      noHuge.push_back(Measure([&] { ParseOnly(path, format, soup); }));
    }
    SetHugePagesEnabled(true);
    PrintRow(name.c_str(), bytes, "parser alone, no huge-page advice", noHuge);
  }
  vtkSmartPointer<vtkPolyData> first;
  for (const ReaderCase& reader : ReadersFor(format))
  {
    std::vector<Sample> samples;
    vtkSmartPointer<vtkPolyData> out;
    for (int r = 0; r < runs; ++r)
    {
      samples.push_back(Measure([&] { reader.Read(path); }));
    }
    out = reader.Read(path); // for the comparison, in this process
    PrintRow(name.c_str(), bytes, reader.Name, samples);
    ok = ok && out && out->GetNumberOfPolys() == soup.NumberOfFaces();
    ok = ok && (!first || vtktesting::CompareSurfaces(first, out, true).empty());
    first = first ? first : out;
  }
  if (format == Format::Off)
  {
    std::vector<Sample> conversion;
    for (int r = 0; r < runs; ++r)
    {
      conversion.push_back(Measure([&] { PolyDataToSoup(first); }));
    }
    PrintRow(name.c_str(), bytes, "PolyDataToSoup of the output (per filter)", conversion);
  }
  return ok;
}

// --- the command line ----------------------------------------------------------------

struct CliRun
{
  double Wall = 0, User = 0, Sys = 0, PeakMiB = 0, Read = 0;
  bool Ok = false;
};

CliRun RunCli(const std::string& cli, const std::string& input, const std::string& output)
{
  CliRun r;
  const std::string log = output + ".log";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0)
  {
    // The report and the mesh warnings (19460 unreferenced points on the genus-4 plate) go
    // to the log, the read time is taken from it.
    FILE* out = std::freopen(log.c_str(), "w", stdout);
    FILE* err = std::freopen((log + ".err").c_str(), "w", stderr);
    (void)out;
    (void)err;
    execl(cli.c_str(), cli.c_str(), input.c_str(), "--weights", "min", "-o", output.c_str(),
      static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage;
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid)
  {
    return r;
  }
  r.Wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.User = usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec;
  r.Sys = usage.ru_stime.tv_sec + 1e-6 * usage.ru_stime.tv_usec;
  r.PeakMiB = usage.ru_maxrss / 1024.0;
  r.Ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  FILE* f = std::fopen(log.c_str(), "r");
  char line[512];
  while (f && std::fgets(line, sizeof(line), f))
  {
    const char* at = std::strstr(line, "time: read ");
    r.Read = at ? std::atof(at + 11) : r.Read;
  }
  if (f)
  {
    std::fclose(f);
  }
  return r;
}

void BenchCli(
  const char* label, const std::string& cli, const std::string& input, const std::string& workdir)
{
  std::vector<double> wall, user, sys, peak, read;
  bool ok = true;
  for (int r = 0; r < 3; ++r)
  {
    const CliRun run = RunCli(cli, input, workdir + "/cli-out.vtp");
    ok = ok && run.Ok;
    wall.push_back(run.Wall);
    user.push_back(run.User);
    sys.push_back(run.Sys);
    peak.push_back(run.PeakMiB);
    read.push_back(run.Read);
  }
  std::printf("| %s | %.2f | %.2f | %.2f | %.0f | %.3f |%s\n", label, Median(wall), Median(user),
    Median(sys), Median(peak), Median(read), ok ? "" : " (a run failed)");
  std::fflush(stdout);
}

PolygonSoup Jittered(PolygonSoup s)
{
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> d(-1e-3, 1e-3);
  for (double& x : s.Points)
  {
    x += d(rng);
  }
  return s;
}

} // namespace

int main(int argc, char* argv[])
{
  int runs = 5;
  bool smoke = false;
  std::string workdir = "/tmp", mesh, cli, cliBefore;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool value = i + 1 < argc;
    runs = a == "--runs" && value ? std::atoi(argv[++i]) : runs;
    workdir = a == "--workdir" && value ? argv[++i] : workdir;
    mesh = a == "--mesh" && value ? argv[++i] : mesh;
    cli = a == "--cli" && value ? argv[++i] : cli;
    cliBefore = a == "--cli-before" && value ? argv[++i] : cliBefore;
    smoke = smoke || a == "--smoke";
  }
  std::vector<std::pair<std::string, PolygonSoup>> surfaces;
  if (smoke)
  {
    runs = 1;
    surfaces.emplace_back("tiny", bench::MakeBenchMesh("tiny").Soup);
  }
  else if (!mesh.empty())
  {
    MappedFile file;
    std::string why;
    PolygonSoup soup;
    ParseError error;
    if (!file.Open(mesh, why) || !ParseOff(file.Text(), soup, error))
    {
      std::fprintf(
        stderr, "cannot read %s: %s%s\n", mesh.c_str(), why.c_str(), error.Describe().c_str());
      return 1;
    }
    surfaces.emplace_back("mesh", std::move(soup));
  }
  else
  {
    PolygonSoup genus4 = bench::MakeBenchMesh("genus4").Soup;
    surfaces.emplace_back("genus4-jittered", Jittered(genus4));
    surfaces.emplace_back("genus4", std::move(genus4));
  }
  std::printf("| file | MB | reader | wall ms | wall MB/s | CPU ms | CPU MB/s | minor faults |\n"
              "|---|---:|---|---:|---:|---:|---:|---:|\n");
  bool ok = true;
  std::vector<std::string> offFiles;
  for (const auto& [name, soup] : surfaces)
  {
    const std::string base = workdir + "/bench-readers-" + name;
    testing::WriteOffFile(soup, base + ".off");
    WriteObj(soup, base + ".obj");
    WritePly(soup, base + "-ascii.ply", false);
    WritePly(soup, base + "-binary.ply", true);
    offFiles.push_back(base + ".off");
    ok = BenchFile(name + ".off", base + ".off", Format::Off, runs) && ok;
    ok = BenchFile(name + ".obj", base + ".obj", Format::Obj, runs) && ok;
    ok = BenchFile(name + "-ascii.ply", base + "-ascii.ply", Format::PlyAscii, runs) && ok;
    ok = BenchFile(name + "-binary.ply", base + "-binary.ply", Format::PlyBinary, runs) && ok;
  }
  if (!cli.empty())
  {
    std::printf("\n| curvature-cycles FILE.off --weights min | wall s | user s | sys s | "
                "peak MiB | read stage s |\n|---|---:|---:|---:|---:|---:|\n");
    for (const std::string& off : offFiles)
    {
      const std::string n = off.substr(off.find_last_of('/') + 1);
      if (!cliBefore.empty())
      {
        BenchCli(("before: " + n).c_str(), cliBefore, off, workdir);
      }
      BenchCli(("after: " + n).c_str(), cli, off, workdir);
    }
  }
  std::printf("\nreaders agree: %s\n", ok ? "yes" : "NO");
  return ok ? 0 : 1;
}
