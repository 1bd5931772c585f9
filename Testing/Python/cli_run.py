"""The command-line tests' one way to run curvature-cycles: the CLI and data paths CTest
passes in the environment, a scratch folder, and run(*args) -> (exit code, stdout, stderr)."""

import os
import subprocess

CLI = os.environ["CURVATURECYCLES_CLI"]
DATA = os.environ["CURVATURECYCLES_DATA"]
TMP = os.environ.get("CURVATURECYCLES_TMP", ".")


def run(*args):
    p = subprocess.run([CLI] + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr
