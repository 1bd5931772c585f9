"""Checks the figures of Examples/ParaView/paper_figures.py: every figure exists, is a row of
its panels at the requested panel size, and in every panel the model covers a fair part of
the picture (not a blank or single-colour image) and coloured marks (tubes, edges, glyphs)
cover at least a few hundred pixels (not the grey surface alone).

    pvpython CheckPaperFigures.py FOLDER PANEL_WIDTH PANEL_HEIGHT
"""

import os
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

# The tests' one checker (Testing/Python/checker.py), also under pvpython.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Testing", "Python"))
from checker import Checker  # noqa: E402

FIGURES = {"fig1_cycles.png": 1, "fig2_decomposition.png": 2, "fig6_merged.png": 3,
           "fig7_fields.png": 3}
MIN_MODEL = 0.05  # fraction of a panel's pixels that differ from the white background
MIN_COLOURED = 300  # pixels of saturation above 0.4 (the surface and its shading are grey)


def read(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    rgb = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].reshape(h, w, 3)
    return w, h, rgb.astype(float) / 255.0


def main(folder, width, height):
    check = Checker("CheckPaperFigures.py")
    for name, panels in FIGURES.items():
        path = os.path.join(folder, name)
        if not check(os.path.isfile(path), "%s was not written" % path):
            continue
        w, h, rgb = read(path)
        if not check((w, h) == (panels * width, height), "%s is %dx%d, expected %d panels of "
                     "%dx%d" % (path, w, h, panels, width, height)):
            continue
        for k in range(panels):
            panel = rgb[:, k * width:(k + 1) * width]
            model = numpy.mean(numpy.any(panel < 0.97, axis=2))
            high, low = panel.max(axis=2), panel.min(axis=2)
            saturation = numpy.where(high > 0, (high - low) / numpy.maximum(high, 1e-9), 0)
            coloured = int(numpy.sum((saturation > 0.4) & (high > 0.25)))
            colours = len(numpy.unique(panel.reshape(-1, 3), axis=0))
            check(model >= MIN_MODEL and colours >= 2, "%s panel %d is blank: model on %.1f%% of "
                  "it, %d colours" % (path, k + 1, 100 * model, colours))
            check(coloured >= MIN_COLOURED, "%s panel %d shows no coloured marks (%d pixels)"
                  % (path, k + 1, coloured))
            print("%s panel %d: model %.0f%%, %d coloured pixels, %d colours"
                  % (name, k + 1, 100 * model, coloured, colours))
    return check.result()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3])))
