"""Image regression check of the figures of Examples/ParaView/paper_figures.py: each named
PNG of FOLDER is compared with Testing/Data/Baseline/<name> by vtkImageDifference, as VTK's
own regression tests do, and the check fails when any of them differs by more than the
threshold (or has another size, or is missing).

    pvpython CompareBaselineImages.py FOLDER BASELINE_FOLDER NAME.png [NAME.png ...]
        [--threshold T]

The error is vtkImageDifference's thresholded error with its defaults (per-pixel threshold
105 on the summed RGB difference, 3x3 averaging, shifts of up to two pixels allowed): about
the number of wholly wrong pixels, after those that a shift or the antialiasing of an edge
explain. The default threshold, 10, is the one of `vtkRegressionTestImage` in ParaView 5.11's
Python (`vtkmodules.util.misc`). Measured on this machine: 0 between two runs (the same
bytes); fig1 with the default minimum spanning tree instead of the breadth-first one 44, fig1
with red and blue swapped (two pairs recoloured) 48; fig2 as the spanning tree before
WeightTolerance made it (generators and meridian elsewhere) 136; a 10x10 black square on white
58.

On a failure the test image, the baseline and the difference image are written next to the
test image (NAME.diff.png), with CDash's DartMeasurement lines. When the rendering changes
on purpose, look at the new figures and copy them over the baselines.
"""

import argparse
import os
import sys

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

# The tests' one checker (Testing/Python/checker.py), also under pvpython.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Testing", "Python"))
from checker import Checker  # noqa: E402


def read(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader


def compare(test_path, baseline_path, threshold):
    """What is wrong with test_path against baseline_path ("" when its thresholded error is
    within the threshold): a missing file, another size, or the error, with the difference
    image written."""
    for path in (test_path, baseline_path):
        if not os.path.isfile(path):
            return "%s is missing" % path
    test, baseline = read(test_path), read(baseline_path)
    test_size = test.GetOutput().GetDimensions()[:2]
    baseline_size = baseline.GetOutput().GetDimensions()[:2]
    if test_size != baseline_size:
        return "%s is %dx%d, its baseline %s is %dx%d" % (test_path, test_size[0], test_size[1],
                                                           baseline_path, *baseline_size)
    difference = vtkImageDifference()
    difference.SetInputConnection(test.GetOutputPort())
    difference.SetImageConnection(baseline.GetOutputPort())
    difference.Update()
    error = difference.GetThresholdedError()
    print('<DartMeasurement name="ImageError" type="numeric/double">%f</DartMeasurement>' % error)
    if error <= threshold:
        print("%s: image error %.3f (threshold %g)" % (os.path.basename(test_path), error,
                                                      threshold))
        return ""
    diff_path = os.path.splitext(test_path)[0] + ".diff.png"
    writer = vtkPNGWriter()
    writer.SetInputConnection(difference.GetOutputPort())
    writer.SetFileName(diff_path)
    writer.Write()
    for name, path in (("TestImage", test_path), ("ValidImage", baseline_path),
                       ("DifferenceImage", diff_path)):
        print('<DartMeasurementFile name="%s" type="image/png">%s</DartMeasurementFile>'
              % (name, path))
    return "%s differs from %s: image error %.3f > threshold %g (difference image %s)" % (
        test_path, baseline_path, error, threshold, diff_path)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder", help="folder of the figures to check")
    parser.add_argument("baselines", help="folder of the baseline PNGs (Testing/Data/Baseline)")
    parser.add_argument("names", nargs="+", help="file names present in both folders")
    parser.add_argument("--threshold", type=float, default=10.0)
    args = parser.parse_args()
    check = Checker("CompareBaselineImages.py")
    for name in args.names:
        failure = compare(os.path.join(args.folder, name), os.path.join(args.baselines, name),
                          args.threshold)
        check(not failure, failure)
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
