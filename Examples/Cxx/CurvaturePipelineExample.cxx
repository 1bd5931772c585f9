// SPDX-License-Identifier: BSD-3-Clause
// Curvature-aware fundamental cycles, the whole pipeline of the paper:
// surface -> principal directions (Sec. 5) -> edge weights along the minimum and along the
// maximum direction -> one cycle set per weighting (Sec. 3) -> merge of the two sets into
// one basis of complementary pairs, one min cycle and one max cycle each (Sec. 4.2).
//   CurvaturePipelineExample mesh.off [cycles.vtp]
#include "ExampleIO.h" // MeshReader, WriteCycles

#include <vtkCellData.h>
#include <vtkCurvatureEdgeWeights.h>
#include <vtkCurvatureFrame.h>
#include <vtkCyclePairing.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkFundamentalCycles.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <iostream>

int main(int argc, char* argv[])
{
  auto reader = MeshReader(argc, argv);
  if (reader == nullptr)
  {
    return 1;
  }

  // Point data MinCurvatureDirection, MaxCurvatureDirection, Normals, Singular, ...
  vtkNew<vtkCurvatureFrame> frame;
  frame->SetInputConnection(reader->GetOutputPort());
  frame->SetEstimatorToCurvatureTensor(); // or SetEstimatorToNormalCovariance() (the paper's)
  frame->SetSmoothingIterations(3);       // Laplacian smoothing of the line field

  // One cycle set per principal direction: the minimum spanning tree on the edge angles.
  auto cyclesAlong = [&](int direction)
  {
    vtkNew<vtkCurvatureEdgeWeights> weights; // cell array EdgeWeights, read by the cycles
    weights->SetInputConnection(frame->GetOutputPort());
    weights->SetDirection(direction);
    auto cycles = vtkSmartPointer<vtkFundamentalCycles>::New();
    cycles->SetInputConnection(weights->GetOutputPort()); // the pipeline keeps weights alive
    return cycles;
  };
  auto alongMin = cyclesAlong(vtkCurvatureEdgeWeights::MINIMUM);
  auto alongMax = cyclesAlong(vtkCurvatureEdgeWeights::MAXIMUM);

  vtkNew<vtkCyclePairing> merge;
  merge->SetInputConnection(0, frame->GetOutputPort());         // the surface
  merge->SetCyclesConnection(alongMin->GetOutputPort(0));       // set 0
  merge->SetSecondCyclesConnection(alongMax->GetOutputPort(0)); // set 1
  merge->Update();

  vtkPolyData* out = merge->GetOutput();
  vtkDataArray* merged = out->GetFieldData()->GetArray("Merged");
  vtkDataArray* sourceSet = out->GetCellData()->GetArray("SourceSet");
  vtkDataArray* pair = out->GetCellData()->GetArray("PairId");
  vtkDataArray* length = out->GetCellData()->GetArray("Length");
  if (merged == nullptr || sourceSet == nullptr || pair == nullptr || length == nullptr)
  {
    return 1;
  }
  // When no mixed basis exists (paper Sec. 4.2) the output is one whole set, with a warning.
  std::cout << (merged->GetTuple1(0) != 0 ? "merged" : "not merged") << "\n";
  for (vtkIdType i = 0; i < out->GetNumberOfCells(); ++i)
  {
    std::cout << "cycle " << i << ": from the " << (sourceSet->GetTuple1(i) == 0 ? "min" : "max")
              << " set, pair " << pair->GetTuple1(i) << ", length " << length->GetTuple1(i) << "\n";
  }
  return WriteCycles(out, alongMin->GetOutput(), argc, argv);
}
