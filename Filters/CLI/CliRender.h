// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CliRender.h
 * @brief curvature-cycles --png: the surface with its cycles as tubes, rendered offscreen.
 *
 * The scene is also what the image regression test TestCyclesPicture compares with its
 * baseline (Testing/Data/Baseline), so the CLI's pictures are under test.
 */
#ifndef curvaturecycles_CliRender_h
#define curvaturecycles_CliRender_h

#include <string>

class vtkPolyData;
class vtkRenderer;

namespace curvaturecycles
{
namespace cli
{

/** Size of the pictures of curvature-cycles --png. */
constexpr int PictureWidth = 800;
constexpr int PictureHeight = 600;

/**
 * Category k of a categorical palette (pairs, cycles, edge roles): nine well separated
 * hues (Tableau 10 without its grey), repeated for k >= 9; k < 0 (unpaired) is dark grey.
 */
void CategoryColor(long long k, double rgb[3]);

/**
 * Adds the surface (light grey, smooth shading) and the cycles as tubes to `renderer`, one
 * colour per pair (cell array PairId) or, without it, per cycle (CycleId), a light kit and
 * a camera that looks at the surface from above its thinnest extent, tilted by 35 degrees,
 * so that the handles of a plate-like surface (genus3.off) show as holes; `aspect` is the
 * width / height of the picture the camera frames.
 */
void AddCyclesScene(
  vtkRenderer* renderer, vtkPolyData* surface, vtkPolyData* cycles, double aspect = 4.0 / 3.0);

/**
 * Points the renderer's camera at the box `bounds` from above its thinnest extent, tilted
 * by `tiltDegrees` towards the middle one (negative: from the other side; the longest extent
 * stays horizontal), at the distance that fits every corner of the box into a picture of
 * width / height `aspect`.
 */
void FrameBounds(
  vtkRenderer* renderer, const double bounds[6], double aspect, double tiltDegrees = 35.0);

/**
 * Whether a render window can be made here. On X (VTK's only window on Debian) it opens
 * the display first: VTK itself aborts the process when it cannot. False with a reason
 * ("DISPLAY is not set: run under xvfb-run -a ...") otherwise.
 */
bool CanRender(std::string& error);

/**
 * Renders AddCyclesScene offscreen into a PictureWidth x PictureHeight PNG, without
 * anti-aliasing (the same pixels on every run). Returns false with a reason when no render
 * window can be made (no display: run under xvfb-run) or the file cannot be written.
 */
bool RenderPicture(
  vtkPolyData* surface, vtkPolyData* cycles, const std::string& path, std::string& error);

} // namespace cli
} // namespace curvaturecycles

#endif
