"""What the GUI tests check in the ParaView GUI's Python shell (GuiFirstHourCheck.py,
GuiRecipeCheck.py): the representation, visibility and styling of every output port, the
colours of a colour map on screen (counted in a picture of the view), and the report each
step leaves for the test's own assertions (gui-checks.json) with a picture of the whole screen
(GrabScreen.py, screen-<step>.png). The folder is CURVATURECYCLES_GUI_WORK, where the test
copies these scripts.
"""

import colorsys
import json
import os
import subprocess

from paraview import servermanager
from paraview.simple import FindSource, GetColorTransferFunction, GetSources, Render
from paraview.simple import SaveScreenshot
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

WORK = os.environ["CURVATURECYCLES_GUI_WORK"]
MIN_PIXELS = 60  # pixels of one cycle colour that count as "on screen": a tube seen over ~15 px
HUE_TOLERANCE = 12.0 / 360.0
PICTURE_SIZE = [640, 400]


def representation(view, name, port):
    proxy = FindSource(name)
    if proxy is None:
        return None
    rep = view.SMProxy.FindRepresentation(proxy.SMProxy, port)
    return servermanager._getPyProxy(rep) if rep is not None else None


def describe(view):
    """Every output port of every source: its representation, visibility and styling."""
    found = {}
    for (name, _), proxy in GetSources().items():
        for port in range(proxy.GetNumberOfOutputPorts()):
            rep = representation(view, name, port)
            key = "%s:%d" % (name, port)
            if rep is None:
                found[key] = None
            else:
                found[key] = {"representation": rep.SMProxy.GetXMLName(),
                              "visible": int(rep.Visibility),
                              "type": str(rep.Representation),
                              "color": [str(c) for c in rep.ColorArrayName],
                              "line_width": float(rep.LineWidth),
                              "tubes": int(rep.RenderLinesAsTubes)}
    return found


def read_rgb(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3] / 255.0


def save_view(view, path, legends=True):
    """The view at PICTURE_SIZE (the on-screen size depends on the docks, the Python shell's
    above all), with or without its colour legends (scalar bars)."""
    bars = [r for r in view.Representations if r.SMProxy.GetXMLName() == "ScalarBarWidgetRepresentation"]
    shown = [int(b.Visibility) for b in bars]
    if not legends:
        for bar in bars:
            bar.Visibility = 0
    SaveScreenshot(path, view, ImageResolution=PICTURE_SIZE)
    for bar, visible in zip(bars, shown):
        bar.Visibility = visible
    Render(view)


def colour_counts(view, array, values, path):
    """Pixels of each value's colour in a picture of the view without colour legends: the
    hue the colour map gives the value (within 12 degrees), saturated and not dark, so that
    the grey surface and the blue-grey background never count."""
    save_view(view, path, legends=False)
    lut = GetColorTransferFunction(array).GetClientSideObject()
    pixels = read_rgb(path)
    hsv = [colorsys.rgb_to_hsv(*p) for p in pixels.tolist()]
    counts = {}
    for value in values:
        rgb = [0.0, 0.0, 0.0]
        lut.GetColor(value, rgb)
        hue = colorsys.rgb_to_hsv(*rgb)[0]
        counts[str(value)] = sum(
            1 for h, s, v in hsv
            if s > 0.35 and v > 0.2 and min(abs(h - hue), 1 - abs(h - hue)) <= HUE_TOLERANCE)
    return counts


def check_thick_and_coloured(found, key, array, failures):
    rep = found.get(key)
    if rep is None:
        failures.append("%s is not shown" % key)
        return
    if not rep["visible"]:
        failures.append("%s is hidden" % key)
    if rep["color"] != ["CELLS", array]:
        failures.append("%s is coloured by %s, expected CELLS %s" % (key, rep["color"], array))
    if rep["line_width"] < 3 and not rep["tubes"]:
        failures.append("%s is drawn as %g-pixel lines" % (key, rep["line_width"]))


def check_hidden(found, key, failures):
    if found.get(key) is not None and found[key]["visible"]:
        failures.append("%s (one line per mesh edge) is shown" % key)


def check_colours_on_screen(view, producer, array, step, failures):
    """At least two values of the cell array `array` of `producer` show their colour on
    screen; returns the pixels counted per value."""
    ids = producer.CellData[array].GetRange() if producer.CellData.GetArray(array) else (0, -1)
    values = list(range(int(ids[0]), int(ids[1]) + 1))
    counts = colour_counts(view, array, values, os.path.join(WORK, "gui-%s-nolegend.png" % step))
    shown = [v for v, c in counts.items() if c >= MIN_PIXELS]
    if len(shown) < 2:
        failures.append("%s colours on screen: %d of %d (pixels per value %s), expected at least 2"
                        % (array, len(shown), len(values), counts))
    return counts


def report_and_grab(step, entry):
    """Adds `entry` as step `step` to gui-checks.json and starts the picture of the screen."""
    report_path = os.path.join(WORK, "gui-checks.json")
    report = json.load(open(report_path)) if os.path.exists(report_path) else {}
    report[step] = entry
    text = json.dumps(report, indent=1, sort_keys=True)  # all of it, or nothing, is written
    with open(report_path, "w") as f:
        f.write(text)

    # A picture of the whole screen, taken by a separate process (the system Python with its
    # own VTK, hence the cleaned environment) while the GUI repaints during the pause that
    # follows in the playback XML.
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "LD_LIBRARY_PATH", "PYTHONHOME")}
    subprocess.Popen(["/usr/bin/python3", os.path.join(WORK, "GrabScreen.py"), "--delay", "2",
                      os.path.join(WORK, "screen-%s.png" % step)], env=env,
                     stdout=open(os.path.join(WORK, "grab-%s.log" % step), "w"),
                     stderr=subprocess.STDOUT)
