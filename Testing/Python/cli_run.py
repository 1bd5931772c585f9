"""The command-line tests' one way to run curvature-cycles: the CLI and data paths CTest
passes in the environment, a scratch folder, run(*args) -> (exit code, stdout, stderr), and
read_output(reader, path) for the files it writes."""

import os
import subprocess

CLI = os.environ["CURVATURECYCLES_CLI"]
DATA = os.environ["CURVATURECYCLES_DATA"]
TMP = os.environ.get("CURVATURECYCLES_TMP", ".")


def run(*args, timeout=None, cwd=None):
    """The CLI with args, in the folder cwd if given; after timeout seconds (if given)
    subprocess.TimeoutExpired."""
    p = subprocess.run([CLI] + list(args), capture_output=True, text=True, timeout=timeout,
                       cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def read_output(reader, path):
    """The data object that reader (a VTK reader, e.g. vtkXMLPolyDataReader()) reads from
    path."""
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()
