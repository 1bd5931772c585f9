// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ChainTestUtilities.h
 * @brief The filter pipeline that the chain (vtkCurvatureCyclesChain.h) and the all-in-one
 * filter vtkCurvatureCycles replace, and the comparison of their outputs, array for array.
 */
#ifndef ChainTestUtilities_h
#define ChainTestUtilities_h

#include "CurvatureCyclesTestUtilities.h"
#include "vtkCurvatureEdgeWeights.h"
#include "vtkCurvatureFrame.h"
#include "vtkCyclePairing.h"
#include "vtkFundamentalCycles.h"
#include "vtkOFFReader.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <string>

namespace curvaturecycles
{
namespace vtktesting
{

/** Every array of `a` equals `b`'s of the same name, value for value (and no extra one). */
inline std::string CompareAttributes(vtkFieldData* a, vtkFieldData* b, const char* where)
{
  if (a->GetNumberOfArrays() != b->GetNumberOfArrays())
  {
    return std::string(where) + ": " + std::to_string(a->GetNumberOfArrays()) + " arrays vs " +
      std::to_string(b->GetNumberOfArrays());
  }
  for (int i = 0; i < a->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* x = a->GetAbstractArray(i);
    vtkAbstractArray* y = b->GetAbstractArray(x->GetName());
    if (y == nullptr || x->GetDataType() != y->GetDataType() ||
      x->GetNumberOfValues() != y->GetNumberOfValues() ||
      x->GetNumberOfComponents() != y->GetNumberOfComponents())
    {
      return std::string(where) + " array " + x->GetName() + ": missing or of another shape";
    }
    for (vtkIdType k = 0; k < x->GetNumberOfValues(); ++k)
    {
      if (x->GetVariantValue(k) != y->GetVariantValue(k))
      {
        return std::string(where) + " array " + x->GetName() + ": value " + std::to_string(k);
      }
    }
  }
  return "";
}

/** Points, polylines and all point, cell and field data equal; "" or what differs. */
inline std::string Compare(vtkPolyData* a, vtkPolyData* b)
{
  if (a == nullptr || b == nullptr || a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return "point or cell counts";
  }
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    if (x[0] != y[0] || x[1] != y[1] || x[2] != y[2])
    {
      return "point " + std::to_string(p);
    }
  }
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    vtkIdType n = 0, m = 0;
    const vtkIdType *pa = nullptr, *pb = nullptr;
    a->GetCellPoints(c, n, pa);
    b->GetCellPoints(c, m, pb);
    if (n != m || !std::equal(pa, pa + n, pb))
    {
      return "cell " + std::to_string(c);
    }
  }
  std::string why = CompareAttributes(a->GetPointData(), b->GetPointData(), "point");
  why = why.empty() ? CompareAttributes(a->GetCellData(), b->GetCellData(), "cell") : why;
  return why.empty() ? CompareAttributes(a->GetFieldData(), b->GetFieldData(), "field") : why;
}

/** What the command line ran before the chain: the filters, wired as it wired them. */
struct Pipeline
{
  vtkNew<vtkCurvatureFrame> Frame;
  vtkSmartPointer<vtkFundamentalCycles> First, Second;
  vtkNew<vtkCyclePairing> Pairing;
  vtkPolyData* Result = nullptr;

  vtkSmartPointer<vtkFundamentalCycles> Set(vtkPolyData* surface, const char* field, bool spt)
  {
    auto cycles = vtkSmartPointer<vtkFundamentalCycles>::New();
    if (spt)
    {
      cycles->SetTreeTypeToShortestPath();
      cycles->SetWeightModeToUniform();
    }
    if (field != nullptr)
    {
      vtkNew<vtkCurvatureEdgeWeights> weights;
      weights->SetInputConnection(this->Frame->GetOutputPort());
      std::string(field) == "max" ? weights->SetDirectionToMaximum()
                                  : weights->SetDirectionToMinimum();
      cycles->SetInputConnection(weights->GetOutputPort());
    }
    else
    {
      cycles->SetInputData(surface);
    }
    cycles->Update();
    return cycles;
  }

  Pipeline(vtkPolyData* surface, const char* field, const char* second, bool pair)
  {
    this->Frame->SetInputData(surface);
    this->First = this->Set(surface, field, false);
    this->Result = this->First->GetOutput(0);
    if (second != nullptr)
    {
      const bool shortest = std::string(second) == "shortest";
      this->Second = this->Set(surface, shortest ? nullptr : second, shortest);
    }
    if (pair || second != nullptr)
    {
      this->Pairing->SetInputData(0, surface);
      this->Pairing->SetCyclesConnection(this->First->GetOutputPort(0));
      if (this->Second)
      {
        this->Pairing->SetSecondCyclesConnection(this->Second->GetOutputPort(0));
      }
      this->Pairing->Update();
      this->Result = this->Pairing->GetOutput();
    }
  }
};

inline vtkSmartPointer<vtkPolyData> Read(const char* name)
{
  return ReadSurfaceFile(DataFile(name));
}

} // namespace vtktesting
} // namespace curvaturecycles

#endif
