"""curvature-cycles --png as a user runs it: without a display it fails with exit status 1
and a one-line reason naming xvfb-run (VTK's X window would abort the process); under
xvfb-run it writes an 800x600 picture of genus3.off --merge in which the tubes of the three
complementary pairs show in the palette's first three hues (blue, orange, green).

Environment (set by CTest): CURVATURECYCLES_CLI, CURVATURECYCLES_DATA, CURVATURECYCLES_TMP.
"""

import colorsys
import os
import random
import shutil
import subprocess
import sys

from checker import Checker
from cli_run import CLI, DATA, TMP, read_output

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

# Hues (degrees) of pairs 0, 1, 2 in CategoryColor (Filters/CLI/CliRender.cxx).
PAIR_HUES = {"blue": 205, "orange": 28, "green": 120}
MIN_PIXELS = 100


check = Checker("TestCliPicture")


def without_display():
    png = os.path.join(TMP, "no-display.png")
    if os.path.exists(png):
        os.remove(png)
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    run = subprocess.run([CLI, os.path.join(DATA, "torus.off"), "--png", png,
                          "-o", os.path.join(TMP, "no-display.vtp")],
                         env=env, capture_output=True, text=True, timeout=120)
    check(run.returncode == 1, "exit status %d without a display, expected 1" % run.returncode)
    check("no X display (DISPLAY is not set)" in run.stderr and "xvfb-run" in run.stderr,
          "unclear reason without a display: %r" % run.stderr)
    check(len(run.stderr.strip().splitlines()) == 1, "more than one line: %r" % run.stderr)
    check(not os.path.exists(png), "a picture was written without a display")
    print("ok without a display:", run.stderr.strip())


def hue_counts(png):
    image = read_output(vtkPNGReader(), png)
    dims = image.GetDimensions()
    check((dims[0], dims[1]) == (800, 600), "%s is %dx%d, expected 800x600" % (png, dims[0], dims[1]))
    counts = dict.fromkeys(PAIR_HUES, 0)
    for r, g, b in vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].tolist():
        h, s, v = colorsys.rgb_to_hsv(r / 255.0, g / 255.0, b / 255.0)
        if s < 0.5 or v < 0.3:
            continue  # the grey surface, the white background, dark shading
        for name, hue in PAIR_HUES.items():
            if min(abs(360 * h - hue), 360 - abs(360 * h - hue)) < 15:
                counts[name] += 1
    return counts


def under_xvfb():
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        print("xvfb-run not found (apt-get install xvfb xauth): picture part skipped")
        return False
    png = os.path.join(TMP, "genus3-merge.png")
    if os.path.exists(png):
        os.remove(png)
    run = subprocess.run([xvfb, "-n", str(random.randint(200, 899)), "-a", "-s",
                          "-screen 0 1024x768x24", CLI, os.path.join(DATA, "genus3.off"),
                          "--merge", "--png", png, "-o", os.path.join(TMP, "genus3-merge.vtp")],
                         capture_output=True, text=True, timeout=300)
    if not check(run.returncode == 0, "exit status %d: %s" % (run.returncode, run.stderr)):
        return True
    check(("and " + png) in run.stdout, "the report does not name the picture: %r" % run.stdout)
    counts = hue_counts(png)
    check(all(c >= MIN_PIXELS for c in counts.values()),
          "expected the tubes of three pairs in blue, orange and green, got pixels %s" % counts)
    print("ok under xvfb-run: %s, pair hue pixels %s" % (png, counts))
    return True


def main():
    without_display()
    if not under_xvfb() and not check.failures:
        return 125
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
