"""The code-made meshes of the Python tests and of Utilities/output-digests.sh, in the one
place for test meshes (Testing/Meshes; the C++ makers are the headers of this folder).
Debian's /usr/bin/python3 (VTK 9.1 and numpy); the tests find this folder on PYTHONPATH.

- torus(n, m): an n x m grid torus around z as vtkPolyData, quads or triangles;
- jittered_torus(...), lat_long_ellipsoid(n): triangle meshes with their numpy points and
  triangles, for tests that compare the filters with the analytic surface;
- write_seam_torus(path, n, m): an OFF torus whose seam points are duplicated (bounded until
  --merge-points glues them);
- write_bowtie(torus_off, path): two copies of an OFF torus touching at one point
  (non-manifold until --split-non-manifold);
- write_moebius_band(path), write_band_and_torus(torus_off, path): a Moebius band of quads
  (non-orientable), alone or after the points and faces of an OFF torus;
- write_book(path): three pages of a book of quads, each with its own spine points
  (coincident points whose gluing makes the surface non-manifold).
"""
import math

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def torus(n, m, triangles=False, shift=0.0, R=2.0, r=0.7):
    """n x m grid torus: point (i, j), id i * m + j, at u = 2 pi i / n around z and v = 2 pi j / m
    around the tube, moved by `shift` along x; quad (i, j) = (i, j), (i+1, j), (i+1, j+1),
    (i, j+1), or the triangles (a, b, c), (a, c, d) of it."""
    points = vtkPoints()
    for i in range(n):
        for j in range(m):
            u, v = 2 * math.pi * i / n, 2 * math.pi * j / m
            x = (R + r * math.cos(v)) * math.cos(u)
            points.InsertNextPoint(x + shift if shift else x, (R + r * math.cos(v)) * math.sin(u),
                                   r * math.sin(v))
    polys = vtkCellArray()
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            if triangles:
                polys.InsertNextCell(3, [a, b, c])
                polys.InsertNextCell(3, [a, c, d])
            else:
                polys.InsertNextCell(4, [a, b, c, d])
    pd = vtkPolyData()
    pd.SetPoints(points)
    pd.SetPolys(polys)
    return pd


def triangle_polydata(xyz, tris):
    """vtkPolyData of numpy points (k x 3) and triangles (t x 3, int64)."""
    points = vtkPoints()
    points.SetData(numpy_to_vtk(xyz, deep=True))
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(tris) + 1, 3), deep=True),
                  numpy_to_vtkIdTypeArray(tris.ravel(), deep=True))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    return mesh


def jittered_torus(R=2.0, r=0.7, nu=72, nv=26, jitter=0.0):
    """Triangulated torus with alternating diagonals; point (i, j) has id j * nu + i. Points
    move along the surface by up to jitter / 2 grid steps (fixed seed). (mesh, xyz, tris)."""
    rng = np.random.default_rng(7)
    i, j = np.meshgrid(np.arange(nu, dtype=float), np.arange(nv, dtype=float))
    p = 2 * np.pi * (i + jitter * (rng.random(i.shape) - 0.5)) / nu
    t = 2 * np.pi * (j + jitter * (rng.random(j.shape) - 0.5)) / nv
    rho = R + r * np.cos(t)
    xyz = np.stack([rho * np.cos(p), rho * np.sin(p), r * np.sin(t)], axis=-1).reshape(-1, 3)
    tris = []
    for j in range(nv):
        for i in range(nu):
            a, b = j * nu + i, j * nu + (i + 1) % nu
            c, d = ((j + 1) % nv) * nu + (i + 1) % nu, ((j + 1) % nv) * nu + i
            tris += [(a, b, c), (a, c, d)] if (i + j) % 2 == 0 else [(a, b, d), (b, c, d)]
    tris = np.asarray(tris, dtype=np.int64)
    return triangle_polydata(xyz, tris), xyz, tris


def lat_long_ellipsoid(n=24):
    """Lat-long ellipsoid-like surface: rings of semi-axes 1.3, 1 and 0.8, the poles single
    points at z = 1 and z = -0.8 (as the frame test has always had it): chi = 2.
    (mesh, xyz, tris)."""
    xyz = [(0.0, 0.0, 1.0)]
    for j in range(1, n):
        t = math.pi * j / n
        for i in range(2 * n):
            p = math.pi * i / n
            xyz.append((1.3 * math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), 0.8 * math.cos(t)))
    xyz.append((0.0, 0.0, -0.8))
    ring = lambda j, i: 1 + (j - 1) * 2 * n + i % (2 * n)  # noqa: E731
    tris = [(0, ring(1, i), ring(1, i + 1)) for i in range(2 * n)]
    for j in range(1, n - 1):
        for i in range(2 * n):
            tris += [(ring(j, i), ring(j + 1, i), ring(j + 1, i + 1)),
                     (ring(j, i), ring(j + 1, i + 1), ring(j, i + 1))]
    last = len(xyz) - 1
    tris += [(ring(n - 1, i), last, ring(n - 1, i + 1)) for i in range(2 * n)]
    xyz, tris = np.asarray(xyz), np.asarray(tris, dtype=np.int64)
    return triangle_polydata(xyz, tris), xyz, tris


def write_seam_torus(path, n, m):
    """An OFF grid torus (R 2, r 0.7, n x m quads as triangles) whose u = 0 and u = 2 pi
    columns are separate points, coincident up to rounding: an unmerged seam."""
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % ((n + 1) * m, 2 * n * m))
        for i in range(n + 1):
            u = 2 * math.pi * i / n
            for j in range(m):
                v = 2 * math.pi * j / m
                f.write("%.17g %.17g %.17g\n" % ((2 + 0.7 * math.cos(v)) * math.cos(u),
                                                 (2 + 0.7 * math.cos(v)) * math.sin(u),
                                                 0.7 * math.sin(v)))
        for i in range(n):
            for j in range(m):
                a, b = i * m + j, i * m + (j + 1) % m
                c, d = (i + 1) * m + j, (i + 1) * m + (j + 1) % m
                f.write("3 %d %d %d\n3 %d %d %d\n" % (a, c, d, a, d, b))


def write_bowtie(torus_off, path):
    """Two copies of the triangle OFF torus_off touching at one point, a bowtie vertex: the
    second is the first mirrored about the plane x = its largest x, faces reversed."""
    with open(torus_off) as f:
        lines = [line for line in f.read().splitlines() if line and not line.startswith("#")]
    nv, nf, _ = map(int, lines[1].split())
    verts, faces = lines[2:2 + nv], lines[2 + nv:2 + nv + nf]
    xs = [float(v.split()[0]) for v in verts]
    right = max(range(nv), key=lambda i: xs[i])
    shift = 2 * xs[right]  # the second torus, mirrored, touches the first at `right`
    verts2 = ["%s %s %s" % (shift - float(v.split()[0]), v.split()[1], v.split()[2])
              for v in verts]
    mirror = {i: (right if i == right else nv + i) for i in range(nv)}
    faces2 = ["3 " + " ".join(str(mirror[int(k)]) for k in reversed(fl.split()[1:]))
              for fl in faces]
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n%s\n%s\n" % (2 * nv, 2 * nf, "\n".join(verts + verts2),
                                           "\n".join(faces + faces2)))


def moebius_band(first, n=12):
    """The OFF lines of a Moebius band of n quads (width 0.8 around a unit circle, moved to
    x = 10): its 2 n point lines and its n face lines, the points numbered from `first`."""
    verts, faces = [], []
    for i in range(n):
        u = 2 * math.pi * i / n
        for t in (-0.4, 0.4):
            verts.append("%g %g %g" % ((1 + t * math.cos(u / 2)) * math.cos(u) + 10,
                                       (1 + t * math.cos(u / 2)) * math.sin(u),
                                       t * math.sin(u / 2)))
    for i in range(n):
        a, b = first + 2 * i, first + 2 * i + 1
        c, d = (first + 1, first) if i == n - 1 else (first + 2 * i + 2, first + 2 * i + 3)
        faces.append("4 %d %d %d %d" % (a, c, d, b))
    return verts, faces


def write_off_lines(path, verts, faces):
    """An OFF file of point and face lines as given."""
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n%s\n%s\n" % (len(verts), len(faces), "\n".join(verts),
                                             "\n".join(faces)))


def write_moebius_band(path):
    """A Moebius band alone: one non-orientable component with one boundary loop."""
    write_off_lines(path, *moebius_band(0))


def write_band_and_torus(torus_off, path):
    """The OFF torus torus_off and a Moebius band next to it: two components, one of them
    non-orientable."""
    with open(torus_off) as f:
        lines = [line for line in f.read().splitlines() if line and not line.startswith("#")]
    nv, nf, _ = map(int, lines[1].split())
    verts, faces = moebius_band(nv)
    write_off_lines(path, lines[2:2 + nv] + verts, lines[2 + nv:2 + nv + nf] + faces)


def write_book(path):
    """Three pages of a book (2 x 6 quads each, meeting along the z axis at 120 degrees),
    each with its own spine points: as read, coincident points; glued, a non-manifold
    spine; glued and split, three pages again."""
    pts, quads = [], []
    for page in range(3):
        angle, base = 2 * math.pi * page / 3, len(pts)
        pts += [(0.5 * j * math.cos(angle), 0.5 * j * math.sin(angle), 0.5 * i)
                for i in range(7) for j in range(3)]
        quads += [(base + 3 * i + j, base + 3 * i + j + 1, base + 3 * i + j + 4,
                   base + 3 * i + j + 3) for i in range(6) for j in range(2)]
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(pts), len(quads)))
        f.writelines("%r %r %r\n" % p for p in pts)
        f.writelines("4 %d %d %d %d\n" % q for q in quads)
