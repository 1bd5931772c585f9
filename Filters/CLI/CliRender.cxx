// SPDX-License-Identifier: BSD-3-Clause
#include "CliRender.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdlib>

namespace curvaturecycles
{
namespace cli
{

bool RenderPicture(vtkPolyData* surface, vtkPolyData* cycles, const std::string& path, std::string& error)
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(surface);
  normals->SplittingOff();
  vtkNew<vtkPolyDataMapper> surfaceMapper;
  surfaceMapper->SetInputConnection(normals->GetOutputPort());
  surfaceMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> surfaceActor;
  surfaceActor->SetMapper(surfaceMapper);
  surfaceActor->GetProperty()->SetColor(0.85, 0.85, 0.82);

  // Tubes a fraction of the model size thick, coloured by pair (or by cycle).
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(cycles);
  tubes->SetRadius(0.004 * surface->GetLength());
  tubes->SetNumberOfSides(10);
  vtkNew<vtkPolyDataMapper> tubeMapper;
  tubeMapper->SetInputConnection(tubes->GetOutputPort());
  const char* colorBy = cycles->GetCellData()->GetArray("PairId") ? "PairId" : "CycleId";
  vtkDataArray* ids = cycles->GetCellData()->GetArray(colorBy);
  const double top = ids && ids->GetNumberOfTuples() > 0 ? std::max(1.0, ids->GetRange()[1]) : 1.0;
  vtkNew<vtkLookupTable> colors;
  colors->SetNumberOfTableValues(static_cast<vtkIdType>(top) + 1);
  colors->SetHueRange(0.0, 0.8);
  colors->Build();
  tubeMapper->SetLookupTable(colors);
  tubeMapper->SetScalarModeToUseCellFieldData();
  tubeMapper->SelectColorArray(colorBy);
  tubeMapper->SetScalarRange(0, top);
  vtkNew<vtkActor> tubeActor;
  tubeActor->SetMapper(tubeMapper);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(surfaceActor);
  renderer->AddActor(tubeActor);
  renderer->SetBackground(1, 1, 1);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(35);
  renderer->GetActiveCamera()->Azimuth(20);
  renderer->ResetCamera();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  window->SetSize(800, 600);
  window->SetMultiSamples(0);
  if (!window->SupportsOpenGL())
  {
    error = "no OpenGL render window (no display? run under xvfb-run -a)";
    return false;
  }
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  png->SetFileName(path.c_str());
  png->Write();
  if (png->GetErrorCode() != 0)
  {
    error = "cannot write the PNG file";
    return false;
  }
  return true;
}

} // namespace cli
} // namespace curvaturecycles
