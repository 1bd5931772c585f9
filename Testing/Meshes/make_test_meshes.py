#!/usr/bin/env python3
"""Regenerates the bundled test meshes of Testing/Data (run with Debian's /usr/bin/python3).

Each mesh is an isosurface of a smooth implicit function (so its topology is known), made
with VTK's flying edges, and written in one of the formats the command line reads:

  genus3.off   three blended tori in a row (genus 3, closed)      ~15k triangles
  torus.off    a torus R=2, r=0.7 (genus 1, closed)               ~5k triangles
  eight.obj    two blended tori (genus 2, closed)                 ~8k triangles
  bounded.ply  eight.obj cut by a plane: genus 1 with boundaries  (bounded surface)
  sphere.stl   a sphere (genus 0)
  quads.vtp    a quad-mesh torus (genus 1)
  multi.vtp    torus, sphere and genus-2 surface side by side (3 components: 1, 0, 2)

    /usr/bin/python3 Testing/Meshes/make_test_meshes.py Testing/Data
"""
import math
import os
import sys

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPlane, vtkPolyData
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D, vtkCleanPolyData, vtkPolyDataConnectivityFilter
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkClipPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def torus_sdf(x, y, z, cx, R, r):
    q = math.hypot(x - cx, y) - R
    return math.hypot(q, z) - r


def smooth_min(a, b, k):
    h = max(k - abs(a - b), 0.0) / k
    return min(a, b) - h * h * k * 0.25


def isosurface(f, bounds, spacing):
    (x0, x1), (y0, y1), (z0, z1) = bounds
    dims = [int(math.ceil((hi - lo) / spacing)) + 1 for lo, hi in bounds]
    image = vtkImageData()
    image.SetDimensions(dims)
    image.SetOrigin(x0, y0, z0)
    image.SetSpacing(spacing, spacing, spacing)
    values = vtkFloatArray()
    values.SetNumberOfTuples(dims[0] * dims[1] * dims[2])
    i = 0
    for k in range(dims[2]):
        for j in range(dims[1]):
            for ii in range(dims[0]):
                values.SetValue(i, f(x0 + ii * spacing, y0 + j * spacing, z0 + k * spacing))
                i += 1
    image.GetPointData().SetScalars(values)
    contour = vtkFlyingEdges3D()
    contour.SetInputData(image)
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    contour.ComputeGradientsOff()
    contour.ComputeScalarsOff()
    largest = vtkPolyDataConnectivityFilter()
    largest.SetInputConnection(contour.GetOutputPort())
    largest.SetExtractionModeToLargestRegion()
    clean = vtkCleanPolyData()
    clean.SetInputConnection(largest.GetOutputPort())
    clean.Update()
    out = vtkPolyData()
    out.DeepCopy(clean.GetOutput())
    return out


def write_off(poly, path):
    with open(path, "w") as f:
        f.write("OFF\n# %s, made by make_test_meshes.py\n" % os.path.basename(path))
        f.write("%d %d 0\n" % (poly.GetNumberOfPoints(), poly.GetNumberOfPolys()))
        for i in range(poly.GetNumberOfPoints()):
            f.write("%.6g %.6g %.6g\n" % poly.GetPoint(i))
        ids = poly.GetPolys()
        ids.InitTraversal()
        from vtkmodules.vtkCommonCore import vtkIdList
        cell = vtkIdList()
        while ids.GetNextCell(cell):
            f.write("%d %s\n" % (cell.GetNumberOfIds(), " ".join(str(cell.GetId(k)) for k in range(cell.GetNumberOfIds()))))


def quad_torus(n, m, R=2.0, r=0.7):
    pts = vtkPoints()
    for i in range(n):
        for j in range(m):
            u, v = 2 * math.pi * i / n, 2 * math.pi * j / m
            pts.InsertNextPoint((R + r * math.cos(v)) * math.cos(u), (R + r * math.cos(v)) * math.sin(u), r * math.sin(v))
    quads = vtkCellArray()
    for i in range(n):
        for j in range(m):
            quads.InsertNextCell(4, [i * m + j, ((i + 1) % n) * m + j, ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m])
    poly = vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(quads)
    return poly


def write(writer, poly, path):
    writer.SetInputData(poly)
    writer.SetFileName(path)
    writer.Write()


def main(folder):
    g3 = isosurface(lambda x, y, z: smooth_min(smooth_min(torus_sdf(x, y, z, -2.6, 1.4, 0.45),
                                                           torus_sdf(x, y, z, 0.0, 1.4, 0.45), 0.5),
                                                torus_sdf(x, y, z, 2.6, 1.4, 0.45), 0.5),
                    ((-4.6, 4.6), (-2.1, 2.1), (-0.7, 0.7)), 0.085)
    write_off(g3, os.path.join(folder, "genus3.off"))
    write_off(isosurface(lambda x, y, z: torus_sdf(x, y, z, 0.0, 2.0, 0.7),
                         ((-2.9, 2.9), (-2.9, 2.9), (-0.9, 0.9)), 0.12), os.path.join(folder, "torus.off"))
    eight = isosurface(lambda x, y, z: smooth_min(torus_sdf(x, y, z, -1.3, 1.4, 0.45),
                                                  torus_sdf(x, y, z, 1.3, 1.4, 0.45), 0.5),
                       ((-3.3, 3.3), (-2.1, 2.1), (-0.7, 0.7)), 0.09)
    write(vtkOBJWriter(), eight, os.path.join(folder, "eight.obj"))
    plane = vtkPlane()
    plane.SetOrigin(1.9, 0, 0)
    plane.SetNormal(1, 0.2, 0.1)
    clip = vtkClipPolyData()
    clip.SetInputData(eight)
    clip.SetClipFunction(plane)
    clip.InsideOutOn()
    clip.Update()
    ply = vtkPLYWriter()
    ply.SetFileTypeToASCII()
    write(ply, clip.GetOutput(), os.path.join(folder, "bounded.ply"))
    sphere = isosurface(lambda x, y, z: math.sqrt(x * x + y * y + z * z) - 1.0, ((-1.2, 1.2),) * 3, 0.1)
    stl = vtkSTLWriter()
    stl.SetFileTypeToBinary()
    write(stl, sphere, os.path.join(folder, "sphere.stl"))
    vtp = vtkXMLPolyDataWriter()
    vtp.SetDataModeToAscii()
    write(vtp, quad_torus(30, 12), os.path.join(folder, "quads.vtp"))
    append = vtkAppendPolyData()
    for poly, shift in ((quad_torus(20, 10), (0, 0, 0)), (sphere, (0, 0, 3)), (eight, (0, 0, -3))):
        move = vtkTransform()
        move.Translate(shift)
        moved = vtkTransformPolyDataFilter()
        moved.SetInputData(poly)
        moved.SetTransform(move)
        append.AddInputConnection(moved.GetOutputPort())
    vtp.SetDataModeToBinary()
    append.Update()
    write(vtp, append.GetOutput(), os.path.join(folder, "multi.vtp"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1
         else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data"))
