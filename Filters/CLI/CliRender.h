// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CliRender.h
 * @brief curvature-cycles --png: the surface with its cycles as tubes, rendered offscreen.
 */
#ifndef curvaturecycles_CliRender_h
#define curvaturecycles_CliRender_h

#include <string>

class vtkPolyData;

namespace curvaturecycles
{
namespace cli
{

/**
 * Renders the surface (light grey) and the cycles as tubes, one colour per pair (cell
 * array PairId) or per cycle, into a PNG. Returns false with a reason when no render
 * window can be made (no display: run under xvfb-run).
 */
bool RenderPicture(vtkPolyData* surface, vtkPolyData* cycles, const std::string& path, std::string& error);

} // namespace cli
} // namespace curvaturecycles

#endif
