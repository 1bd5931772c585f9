// SPDX-License-Identifier: BSD-3-Clause
// What the VTK examples share around their pipelines: the mesh file named on the command
// line, and the cycles written at the end, checked against the 2g cycles of a genus-g surface.
#ifndef ExampleIO_h
#define ExampleIO_h

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkOFFReader.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <iostream>

/** A reader of the mesh argv[1]; null, after printing how to call the program, without one. */
inline vtkSmartPointer<vtkOFFReader> MeshReader(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: " << argv[0] << " mesh.off [cycles.vtp]\n";
    return nullptr;
  }
  auto reader = vtkSmartPointer<vtkOFFReader>::New();
  reader->SetFileName(argv[1]);
  return reader;
}

/**
 * Prints the genus of each component and the number of cycles, writes the cycles to argv[2]
 * (default cycles.vtp) and returns the exit status: 0 when there are 2g of them, g the total
 * of the field data Genus of `genusOf` (a vtkFundamentalCycles output).
 */
inline int WriteCycles(vtkPolyData* cycles, vtkPolyData* genusOf, int argc, char* argv[])
{
  vtkDataArray* genus = genusOf->GetFieldData()->GetArray("Genus");
  if (genus == nullptr)
  {
    return 1;
  }
  int expected = 0;
  for (vtkIdType c = 0; c < genus->GetNumberOfTuples(); ++c)
  {
    std::cout << "component " << c << ": genus " << genus->GetTuple1(c) << "\n";
    expected += 2 * static_cast<int>(genus->GetTuple1(c));
  }
  std::cout << cycles->GetNumberOfCells() << " cycles\n";

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(cycles);
  writer->SetFileName(argc > 2 ? argv[2] : "cycles.vtp");
  writer->Write();
  return cycles->GetNumberOfCells() == expected ? 0 : 1;
}

#endif
