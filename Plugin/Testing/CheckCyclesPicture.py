"""Checks a picture made by Examples/ParaView/cycles_picture.py: the requested size, tubes
of at least N distinct hues (one per cycle pair: Rainbow Uniform over PairId), so a picture
without cycles, with cycles hidden inside the surface or colored by one value fails, and the
whole model inside the picture: its outermost rows and columns are background (before the
screen-space camera reset, at the test's 800x450, torus.off lost its front, 158 pixels of
the bottom row, and multi.vtp its top, 51).

    pvpython CheckCyclesPicture.py picture.png WIDTH HEIGHT PAIRS
"""

import colorsys
import os
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

# The tests' one checker (Testing/Python/checker.py), also under pvpython.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Testing", "Python"))
from checker import Checker  # noqa: E402

BINS = 36  # hue histogram bins of 10 degrees
MIN_PIXELS = 40  # a populated bin: a tube seen over a few pixels, not anti-aliasing noise


def hue_clusters(rgb):
    counts = [0] * BINS
    for r, g, b in rgb:
        h, s, v = colorsys.rgb_to_hsv(r / 255.0, g / 255.0, b / 255.0)
        if s > 0.5 and v > 0.3:  # the grey surface and blue-grey background are below 0.5
            counts[int(h * BINS) % BINS] += 1
    populated = [c >= MIN_PIXELS for c in counts]
    if all(populated):
        return 1, counts
    # Clusters: runs of consecutive populated bins on the hue circle (bin -1 is bin 35).
    return sum(1 for i in range(BINS) if populated[i] and not populated[i - 1]), counts


def border_pixels(rgb):
    """Pixels unlike the background (the corner's colour) in each outermost row and column."""
    background = rgb[0, 0].astype(int)
    differs = abs(rgb.astype(int) - background).sum(axis=2) > 30
    return {"bottom": int(differs[0].sum()), "top": int(differs[-1].sum()),
            "left": int(differs[:, 0].sum()), "right": int(differs[:, -1].sum())}


def main(path, width, height, pairs):
    check = Checker("CheckCyclesPicture.py")
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    if not check((dims[0], dims[1]) == (width, height),
                 "%s is %dx%d, expected %dx%d" % (path, dims[0], dims[1], width, height)):
        return check.result()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]
    cropped = border_pixels(pixels.reshape(height, width, 3))
    check(not any(cropped.values()), "%s crops the model: pixels other than the background on "
          "its border %s" % (path, cropped))
    clusters, counts = hue_clusters(pixels.tolist())
    check(clusters >= pairs, "%s shows tubes in %d hues, expected one per pair (%d); hue "
          "histogram %s" % (path, clusters, pairs, counts))
    print("%s: %dx%d, %d hue clusters for %d pairs" % (path, width, height, clusters, pairs))
    return check.result()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])))
