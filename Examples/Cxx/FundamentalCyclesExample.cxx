// SPDX-License-Identifier: BSD-3-Clause
// Reads an OFF mesh, computes its fundamental cycles and writes them as polylines.
//   FundamentalCyclesExample mesh.off [cycles.vtp]
#include "ExampleIO.h" // MeshReader, WriteCycles

#include <vtkFundamentalCycles.h>
#include <vtkNew.h>

int main(int argc, char* argv[])
{
  auto reader = MeshReader(argc, argv);
  if (reader == nullptr)
  {
    return 1;
  }
  vtkNew<vtkFundamentalCycles> cycles;
  cycles->SetInputConnection(reader->GetOutputPort());
  cycles->SetTreeTypeToBreadthFirst(); // paper Fig. 1
  cycles->Update();
  return WriteCycles(cycles->GetOutput(), cycles->GetOutput(), argc, argv);
}
