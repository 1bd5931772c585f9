// SPDX-License-Identifier: BSD-3-Clause
// curvature-cycles --png shows every cycle (issue 14): on each test mesh, the views that
// ChooseViews picks (--views auto, the default) are checked against an oracle of their own:
// for every cycle, in some chosen view, at least MinPoints of its points project into the
// panel in front of the surface (a depth test against the z-buffer of the surface alone,
// rendered with the panel's camera, each point moved towards the camera by the tube radius,
// the tube's near side). The oracle shares no code with the colour-id measurement that
// ChooseViews uses. Then the picture itself: RenderPicture writes a PNG of one panel per
// chosen view (PanelGrid), and --views N gives the first N standard views.
//
// The oracle can fail: it is also asked about the one view the picture had before (from
// above the thinnest extent), which hides cycles of most of these meshes (measured: one of
// torus.off, genus3.off, eight.obj and bounded.ply, five of multi.vtp's six); the test fails
// if it finds none.
#include "CliRender.h"
#include "CurvatureCyclesTestUtilities.h"
#include "GeneratedMeshes.h"
#include "SoupPolyData.h"
#include "TestChecker.h"
#include "vtkCyclePairing.h"
#include "vtkFundamentalCycles.h"

#include "vtkOFFReader.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPNGReader.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdio>
#include <string>
#include <vector>

using namespace curvaturecycles::vtktesting;
namespace cli = curvaturecycles::cli;

namespace
{

constexpr int MinPoints = 3;

/** A generated surface of Testing/Meshes (make-test-mesh CASE). */
vtkSmartPointer<vtkPolyData> GeneratedSurface(const std::string& name)
{
  return ToPolyData(
    curvaturecycles::testing::MakeGeneratedMesh(*curvaturecycles::testing::FindMeshCase(name))
      .Soup);
}

/** Points of every cycle that the camera of `view` sees in front of the surface. */
std::vector<int> PointsInSight(vtkPolyData* surface, vtkPolyData* cycles, const cli::View& view)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(cli::PictureWidth, cli::PictureHeight);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  window->AddRenderer(renderer);
  cli::FrameView(renderer, surface->GetBounds(),
    static_cast<double>(cli::PictureWidth) / cli::PictureHeight, view);
  window->Render();
  std::vector<float> depth(static_cast<size_t>(cli::PictureWidth) * cli::PictureHeight);
  window->GetZbufferData(0, 0, cli::PictureWidth - 1, cli::PictureHeight - 1, depth.data());

  const double radius = 0.006 * surface->GetLength(); // the tubes of the picture
  double eye[3];
  renderer->GetActiveCamera()->GetPosition(eye);
  std::vector<int> seen(static_cast<size_t>(cycles->GetNumberOfCells()), 0);
  for (vtkIdType c = 0; c < cycles->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = cycles->GetCell(c);
    for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
    {
      double p[3], towards[3];
      cycles->GetPoint(cell->GetPointId(k), p);
      vtkMath::Subtract(eye, p, towards);
      vtkMath::Normalize(towards);
      renderer->SetWorldPoint(
        p[0] + radius * towards[0], p[1] + radius * towards[1], p[2] + radius * towards[2], 1.0);
      renderer->WorldToDisplay();
      double d[3];
      renderer->GetDisplayPoint(d);
      const int x = static_cast<int>(d[0]), y = static_cast<int>(d[1]);
      if (x < 0 || y < 0 || x >= cli::PictureWidth || y >= cli::PictureHeight)
      {
        continue;
      }
      if (d[2] <= depth[static_cast<size_t>(y) * cli::PictureWidth + x])
      {
        ++seen[c];
      }
    }
  }
  return seen;
}

/** Cycles that no view of `views` shows by the oracle. */
std::vector<vtkIdType> HiddenByOracle(
  vtkPolyData* surface, vtkPolyData* cycles, const std::vector<cli::View>& views)
{
  std::vector<int> best(static_cast<size_t>(cycles->GetNumberOfCells()), 0);
  for (const cli::View& view : views)
  {
    const std::vector<int> seen = PointsInSight(surface, cycles, view);
    for (size_t c = 0; c < seen.size(); ++c)
    {
      best[c] = std::max(best[c], seen[c]);
    }
  }
  std::vector<vtkIdType> hidden;
  for (size_t c = 0; c < best.size(); ++c)
  {
    if (best[c] < MinPoints)
    {
      hidden.push_back(static_cast<vtkIdType>(c));
    }
  }
  return hidden;
}

std::string Names(const std::vector<cli::View>& views)
{
  std::string names;
  for (const cli::View& view : views)
  {
    names += (names.empty() ? "" : ", ") + view.Name;
  }
  return names;
}

} // namespace

int TestPictureViews(int, char*[])
{
  std::string error;
  if (!cli::CanRender(error))
  {
    std::fprintf(stderr, "FAILED: cannot render: %s\n", error.c_str());
    return EXIT_FAILURE;
  }
  Checker check;
  bool oracleFailedOnce = false;
  // The bundled meshes, then two CAD parts of Testing/Meshes: the bracket (genus 4) of the
  // report (4 of its 8 cycles showed) and a coupling flange (genus 9).
  for (const char* name : { "torus.off", "genus3.off", "multi.vtp", "eight.obj", "bounded.ply",
         "quads.vtp", "bracket", "coupling" })
  {
    vtkSmartPointer<vtkPolyData> surface = std::string(name).find('.') == std::string::npos
      ? GeneratedSurface(name)
      : ReadSurfaceFile(DataFile(name));
    vtkNew<vtkFundamentalCycles> cycles;
    cycles->SetInputData(surface);
    vtkNew<vtkCyclePairing> pairing;
    pairing->SetInputData(0, surface);
    pairing->SetCyclesConnection(cycles->GetOutputPort(0));
    pairing->Update();
    vtkPolyData* paired = pairing->GetOutput();

    std::vector<long long> hidden;
    const std::vector<cli::View> views = cli::ChooseViews(surface, paired, 0, hidden);
    const std::vector<vtkIdType> oracle = HiddenByOracle(surface, paired, views);
    std::printf("%s: %lld cycles, views %s; hidden by the measurement %zu, by the oracle %zu\n",
      name, static_cast<long long>(paired->GetNumberOfCells()), Names(views).c_str(), hidden.size(),
      oracle.size());
    check(hidden.empty(), std::string(name) + ": ChooseViews finds every cycle shown");
    for (vtkIdType c : oracle)
    {
      check(false,
        std::string(name) + ": cycle " + std::to_string(c) +
          " is in front of the surface in no chosen view (" + Names(views) + ")");
    }

    const std::vector<cli::View> before = { cli::StandardViews(surface->GetBounds())[0] };
    const size_t hiddenBefore = HiddenByOracle(surface, paired, before).size();
    std::printf("  the single view from above hides %zu of them\n", hiddenBefore);
    oracleFailedOnce = oracleFailedOnce || hiddenBefore > 0;

    // The picture: one panel per view.
    const std::string png = std::string("TestPictureViews-") + name + ".png"; // test folder
    std::vector<std::string> chosen;
    std::vector<long long> pictureHidden;
    const bool written = cli::RenderPicture(surface, paired, png, 0, chosen, pictureHidden, error);
    check(written, std::string(name) + ": RenderPicture writes " + png + " " + error);
    int columns = 0, rows = 0;
    cli::PanelGrid(static_cast<int>(views.size()), columns, rows);
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(png.c_str());
    reader->Update();
    int* size = reader->GetOutput()->GetDimensions();
    check(written && size[0] == columns * cli::PictureWidth && size[1] == rows * cli::PictureHeight,
      std::string(name) + ": the picture has one panel per view");
    check(chosen.size() == views.size(), std::string(name) + ": RenderPicture names its views");
  }
  check(oracleFailedOnce, "the oracle finds cycles hidden from the single view of before");

  // --views N: the first N standard views, in their order.
  vtkSmartPointer<vtkPolyData> surface = ReadSurfaceFile(DataFile("genus3.off"));
  vtkNew<vtkFundamentalCycles> cycles;
  cycles->SetInputData(surface);
  cycles->Update();
  std::vector<long long> hidden;
  const std::vector<cli::View> three = cli::ChooseViews(surface, cycles->GetOutput(), 3, hidden);
  check(Names(three) == "above, below, front", "--views 3 gives above, below, front");
  return check.Result("TestPictureViews");
}
