# SPDX-License-Identifier: BSD-3-Clause
"""vtkCurvatureFrame -> vtkCurvatureEdgeWeights -> vtkFundamentalCycles from Python (Sec. 5).

On a triangulated torus (R=2, r=0.7) whose principal directions are the parallels and the
meridians: the frame arrays are unit, tangent and orthogonal with the minimum direction along
the parallels; the weights follow the EdgeWeights contract; and the cycles
weighted by the minimum (maximum) field contain a cycle along the parallels (meridians).
Run: PYTHONPATH=<build>/lib/python3/dist-packages:Testing/Meshes /usr/bin/python3 TestCurvatureFramePython.py
"""
import math
import sys

from checker import Checker
from mesh_makers import jittered_torus, lat_long_ellipsoid

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from curvaturecycles import vtkCurvatureEdgeWeights, vtkCurvatureFrame, vtkFundamentalCycles

check = Checker("TestCurvatureFramePython.py")


def line_angle(a, b):
    """Sign-free angle between rows of a and b."""
    c = np.abs(np.sum(a * b, axis=-1)) / (np.linalg.norm(a, axis=-1) * np.linalg.norm(b, axis=-1))
    return np.arccos(np.clip(c, 0.0, 1.0))


def cycle_angles(cycles, xyz, field):
    """Per cycle, the mean over its edges of the edge's Sec. 5 weight against field
    (mean of the sign-free angles at the two ends), in degrees."""
    ids = vtk_to_numpy(cycles.GetPointData().GetArray("vtkOriginalPointIds"))
    means = []
    for c in range(cycles.GetNumberOfCells()):
        cell = cycles.GetCell(c)
        walk = np.array([ids[cell.GetPointId(k)] for k in range(cell.GetNumberOfPoints())])
        a, b = walk[:-1], walk[1:]
        e = xyz[b] - xyz[a]
        means.append(math.degrees(np.mean(0.5 * (line_angle(e, field[a]) + line_angle(e, field[b])))))
    return means


def euler_characteristic(xyz, tris):
    """V - E + F counted from the triangles."""
    sides = np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]]), axis=1)
    return len(np.unique(tris)) - len(np.unique(sides, axis=0)) + len(tris)


def check_globally_optimal(torus, xyz, tris, parallels):
    """FieldSmoothing GloballyOptimal (issue 12): the cell data SingularityIndex sums to
    4 chi (Poincare-Hopf: 0 on the torus, 8 on the ellipsoid), Singular marks exactly the
    corners of the polygons of non-zero index, and on the torus the default-aligned field
    follows the parallels without singularities (the smoothest field, a = 0, may trade
    pairs of them for less turning, and a = 1 follows the jittered tensor's noise)."""
    frame = vtkCurvatureFrame()
    check(frame.GetFieldSmoothingAsString() == "Laplacian", "Laplacian is the default")
    frame.SetFieldSmoothingToGloballyOptimal()
    frame.SetFieldAlignment(2.0)
    check(frame.GetFieldAlignment() == 1.0, "FieldAlignment clamped to [0, 1]")
    check("FieldSmoothing: GloballyOptimal" in str(frame), "PrintSelf shows FieldSmoothing")
    for alignment in (0.0, 0.3, 1.0):
        frame.SetFieldAlignment(alignment)
        for name, (mesh, points, faces) in (("torus", (torus, xyz, tris)),
                                            ("ellipsoid", lat_long_ellipsoid())):
            frame.SetInputData(mesh)
            frame.Update()
            out = frame.GetOutput()
            index = vtk_to_numpy(out.GetCellData().GetArray("SingularityIndex"))
            chi = euler_characteristic(points, faces)
            check(int(index.sum()) == 4 * chi, "%s, a = %g: indices sum to 4 chi = %d, not %d"
                  % (name, alignment, 4 * chi, int(index.sum())))
            corners = np.zeros(len(points), dtype=bool)
            corners[faces[index != 0].ravel()] = True
            singular = vtk_to_numpy(out.GetPointData().GetArray("Singular")) != 0
            check(np.array_equal(singular, corners), "%s: Singular = corners of singular faces"
                  % name)
            if name == "torus":
                mn = vtk_to_numpy(out.GetPointData().GetArray("MinCurvatureDirection"))
                error = np.degrees(np.median(line_angle(mn, parallels)))
                check(alignment == 0.0 or error < 2.0,
                      "optimal min direction along the parallels (%.3f deg)" % error)
                check(alignment != 0.3 or not singular.any(),
                      "optimal field, a = %g: no singularity on the torus (%d points)"
                      % (alignment, singular.sum()))


def main():
    mesh, xyz, tris = jittered_torus(jitter=0.3)
    parallels = np.stack([-xyz[:, 1], xyz[:, 0], 0 * xyz[:, 0]], axis=-1)
    rho = np.hypot(xyz[:, 0], xyz[:, 1])
    meridians = np.stack([-xyz[:, 2] * xyz[:, 0] / rho, -xyz[:, 2] * xyz[:, 1] / rho, rho - 2.0],
                         axis=-1)

    frame = vtkCurvatureFrame()
    frame.SetInputData(mesh)
    frame.SetEstimatorToCurvatureTensor()
    frame.Update()
    pd = frame.GetOutput().GetPointData()
    mn = vtk_to_numpy(pd.GetArray("MinCurvatureDirection"))
    mx = vtk_to_numpy(pd.GetArray("MaxCurvatureDirection"))
    nn = vtk_to_numpy(pd.GetArray("Normals"))
    for name, v in (("min", mn), ("max", mx), ("normal", nn)):
        check(np.allclose(np.linalg.norm(v, axis=1), 1.0), name + " unit")
    check(np.abs(np.sum(mn * nn, axis=1)).max() < 1e-9, "min tangent")
    check(np.abs(np.sum(mn * mx, axis=1)).max() < 1e-9, "min orthogonal to max")
    error = np.degrees(np.median(line_angle(mn, parallels)))
    check(error < 1.0, "min direction along the parallels (%.3f deg)" % error)
    check(vtk_to_numpy(pd.GetArray("Singular")).max() == 0, "no hubs on a torus")

    weights = vtkCurvatureEdgeWeights()
    weights.SetInputConnection(frame.GetOutputPort())
    weights.SetDirectionToMinimum()
    weights.Update()
    w = vtk_to_numpy(weights.GetOutput().GetCellData().GetArray("EdgeWeights"))
    check(w.shape == (len(tris), 3), "EdgeWeights: 3 components per triangle")
    check(w.min() >= 0 and w.max() <= math.pi / 2, "weights in [0, pi/2]")
    # Component i weights the side tris[:, i] -> tris[:, i + 1]; recompute it.
    for i in range(3):
        a, b = tris[:, i], tris[:, (i + 1) % 3]
        e = xyz[b] - xyz[a]
        expected = 0.5 * (line_angle(e, mn[a]) + line_angle(e, mn[b]))
        check(np.abs(w[:, i] - expected).max() < 1e-9, "contract, component %d" % i)
    # Direction Nearer (issue 12): per end a x nearer angle + (1 - a) x pi/8, recomputed here.
    weights.SetDirectionToNearer()
    check(weights.GetDirectionAsString() == "Nearer", "Direction Nearer")
    weights.Update()
    wn = vtk_to_numpy(weights.GetOutput().GetCellData().GetArray("EdgeWeights"))
    k1 = np.abs(vtk_to_numpy(pd.GetArray("MinCurvature")))
    k2 = np.abs(vtk_to_numpy(pd.GetArray("MaxCurvature")))
    aniso = np.abs(k2 - k1) / (k1 + k2)
    for i in range(3):
        a, b = tris[:, i], tris[:, (i + 1) % 3]
        e = xyz[b] - xyz[a]
        expected = 0
        for end in (a, b):
            t = np.arctan2(np.abs(np.sum(e * mx[end], axis=1)), np.abs(np.sum(e * mn[end], axis=1)))
            nearer = np.minimum(t, np.pi / 2 - t)
            expected = expected + 0.5 * (aniso[end] * nearer + (1 - aniso[end]) * np.pi / 8)
        check(np.abs(wn[:, i] - expected).max() < 1e-9, "Nearer contract, component %d" % i)
    check(wn.max() <= np.pi / 4 + 1e-12, "Nearer weights in [0, pi/4]")
    weights.SetDirectionToMinimum()
    weights.Update()
    lines = weights.GetOutput(1)
    check(lines.GetNumberOfLines() == 3 * len(xyz), "port 1: E = 3 V lines")

    # Sec. 5: each weighting yields a set of cycles; the min set must contain a cycle along
    # the parallels, the max set one along the meridians (the paper merges the two sets).
    for label, field in (("min", parallels), ("max", meridians), ("uniform", parallels)):
        cycles = vtkFundamentalCycles()
        if label == "uniform":
            cycles.SetInputData(mesh)
            cycles.SetWeightModeToUniform()
        else:
            weights.SetDirectionToMinimum() if label == "min" else weights.SetDirectionToMaximum()
            cycles.SetInputConnection(weights.GetOutputPort())
        cycles.Update()
        angles = cycle_angles(cycles.GetOutput(), xyz, field)
        print("weights %-7s: mean angle of each cycle's edges to the %s: %s deg" % (
            label, "parallels" if field is parallels else "meridians",
            ", ".join("%.2f" % a for a in angles)))
        check(len(angles) == 2, "%s: 2 cycles on a torus" % label)
        if label != "uniform":
            # Chords of the jittered grid deviate by a few degrees from the exact directions.
            check(min(angles) < 10.0, "%s-weighted set has a cycle along its field" % label)
    check_globally_optimal(mesh, xyz, tris, parallels)
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
