"""Runs every command that README.md and Plugin/README.md show, taken from the files
themselves, so that a document cannot drift from the code (issue 14).

What counts as a command, and how it runs:

- A fenced block ```sh (or bash, shell) runs with `bash -e -o pipefail`: each command must
  succeed.
- A fenced block ```python runs with the interpreter its imports call for: paraview.simple
  with the repository's Plugin/pvpython.sh (ParaView's pvpython), curvaturecycles or
  vtkmodules with Debian's /usr/bin/python3 and PYTHONPATH=build/lib/python3/dist-packages
  (the README's own Python command). A print line with a trailing comment, such as
  `print(n)   # 6 on the genus-3 surface`, expects the first word of the comment (here "6")
  as the next line it prints.
- A fenced block without a language whose lines start with "$ " is a transcript: each "$ "
  line runs in bash and the lines after it are its expected standard output, where a line
  "..." stands for any number of lines.
- A fenced block without a language that starts with `build/bin/curvature-cycles INPUT` is the
  usage synopsis: its options and those of `curvature-cycles --help` must be the same.
- An indented block (four spaces, after a blank line) is a shell command, as a fenced sh block.
- Any other block fails the test: say what it is, or opt out.

Opting out: an HTML comment on the line before a block, `<!-- doc-test: skip: REASON -->`,
visible in the file, printed by every run, counted in the summary. Keep them rare: a command
that needs another machine, or is itself the whole suite.

Where: a scratch folder that mirrors the source tree (directories made, files linked, except
pictures, which are copied), with `build` a link to the build tree under test and HOME a
folder of its own, so that `cmake --install build --prefix $HOME/cc` installs into the
scratch folder. CURVATURECYCLES_CACHE keeps pointing at the real ParaView prefix. A command
that writes one of the repository's pictures (a README picture command) writes the copy; the
copy must then match the committed picture (vtkImageDifference, thresholded error at most
10, as the image regression tests): a picture in a README is what its command makes.
A run whose output says "bad X server connection" (the Xvfb flake of
Plugin/Testing/run-under-xvfb.sh) is retried, at most three times.

    /usr/bin/python3 Testing/Docs/TestDocCommands.py SOURCE_DIR BUILD_DIR SCRATCH_DIR
        [--only FILE] [--no-plugin]

--no-plugin (a build without the ParaView plugin test) skips the blocks that need the
plugin, and says so.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import time

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

# The tests' one checker (Testing/Python/checker.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from checker import Checker  # noqa: E402

DOCUMENTS = ["README.md", "Plugin/README.md"]
SKIP = re.compile(r"<!--\s*doc-test:\s*skip:\s*(.*?)\s*-->")
FENCE = re.compile(r"^```\s*([\w+-]*)\s*$")
PICTURE_SUFFIXES = (".png", ".jpg")
IMAGE_THRESHOLD = 10.0
TIMEOUT = 1200
X_FLAKE = "bad X server connection"
PLUGIN = "plugin/lib/paraview-5.11/plugins/CurvatureCycles/CurvatureCycles.so"


class Block:
    def __init__(self, document, line, kind, text, skip):
        self.document, self.line, self.kind, self.text, self.skip = document, line, kind, text, skip

    def where(self):
        return "%s:%d" % (self.document, self.line)

    def needs_plugin(self):
        return "pvpython.sh" in self.text or "paraview.simple" in self.text or \
            "build/plugin" in self.text


def parse(document, text):
    """The code blocks of a Markdown text: fenced ones with their language, indented ones."""
    blocks = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        skip = SKIP.search(lines[i - 1]) if i > 0 else None
        reason = skip.group(1) if skip else None
        fence = FENCE.match(lines[i])
        if fence:
            start, body = i + 1, []
            i += 1
            while i < len(lines) and not lines[i].startswith("```"):
                body.append(lines[i])
                i += 1
            kind = fence.group(1).lower() or "plain"
            blocks.append(Block(document, start, kind, "\n".join(body) + "\n", reason))
        elif lines[i].startswith("    ") and lines[i].strip() and (i == 0 or not lines[i - 1].strip()):
            start, body = i + 1, []
            while i < len(lines) and (lines[i].startswith("    ") or not lines[i].strip()):
                body.append(lines[i][4:])
                i += 1
            while body and not body[-1].strip():
                body.pop()
            blocks.append(Block(document, start, "indented", "\n".join(body) + "\n", reason))
            continue
        i += 1
    return blocks


def make_scratch(source, build, scratch):
    """The mirror of the source tree described above; returns {copied picture: original}."""
    if os.path.exists(scratch):
        shutil.rmtree(scratch)
    pictures = {}
    skipped_dirs = {".git"}
    for root, dirs, files in os.walk(source):
        rel = os.path.relpath(root, source)
        files = [f for f in files if f != ".git"]  # a worktree's .git is a file
        dirs[:] = [d for d in dirs if d not in skipped_dirs and not
                   (rel == "." and (d.startswith("build") or d == "example"))]
        target_root = os.path.join(scratch, rel)
        os.makedirs(target_root, exist_ok=True)
        for name in files:
            src, dst = os.path.join(root, name), os.path.join(target_root, name)
            if name.endswith(PICTURE_SUFFIXES):
                shutil.copy2(src, dst)
                pictures[dst] = src
            else:
                os.symlink(src, dst)
    os.symlink(build, os.path.join(scratch, "build"))
    os.makedirs(os.path.join(scratch, "home"))
    return pictures


def environment(scratch, build):
    env = dict(os.environ)
    env["HOME"] = os.path.join(scratch, "home")
    env["CURVATURECYCLES_CACHE"] = os.environ.get(
        "CURVATURECYCLES_CACHE", os.path.join(os.path.expanduser("~"), ".cache", "curvaturecycles"))
    return env


def run(command, scratch, env, stdin_text=None):
    """(exit status, stdout, stderr) of a bash script in the scratch folder, retried on the
    Xvfb flake."""
    for attempt in range(3):
        process = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", command], cwd=scratch,
                                 env=env, input=stdin_text or "", capture_output=True, text=True,
                                 timeout=TIMEOUT)
        if process.returncode == 0 or X_FLAKE not in process.stdout + process.stderr:
            break
        print("  retry %d: %s" % (attempt + 1, X_FLAKE))
    return process.returncode, process.stdout, process.stderr


def tail(text, lines=25):
    return "\n".join("    | " + line for line in text.rstrip().splitlines()[-lines:])


def check_shell(block, scratch, env):
    status, out, err = run(block.text, scratch, env)
    if status != 0:
        return ["exit status %d\n%s\n%s" % (status, tail(out), tail(err))]
    return []


def python_interpreter(text):
    if "paraview" in text:
        return "bash Plugin/pvpython.sh"
    if "curvaturecycles" in text or "vtkmodules" in text:
        return "PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3"
    return None


def expected_prints(text):
    """The first word of the trailing comment of every print line, in order."""
    found = []
    for line in text.splitlines():
        match = re.match(r"^\s*print\(.*\)\s*#\s*(\S+)", line)
        if match:
            found.append(match.group(1))
    return found


def check_python(block, scratch, env):
    interpreter = python_interpreter(block.text)
    if interpreter is None:
        return ["a Python block that imports neither paraview nor curvaturecycles/vtkmodules: "
                "which interpreter?"]
    path = os.path.join(scratch, "doc-block-%s-%d.py" % (os.path.basename(block.document), block.line))
    with open(path, "w") as f:
        f.write(block.text)
    status, out, err = run("%s %s" % (interpreter, path), scratch, env)
    if status != 0:
        return ["%s exited with %d\n%s\n%s" % (interpreter, status, tail(out), tail(err))]
    printed = [line.strip() for line in out.splitlines()]
    failures, position = [], 0
    for expected in expected_prints(block.text):
        while position < len(printed) and printed[position] != expected:
            position += 1
        if position == len(printed):
            failures.append("expected the printed line '%s' (its comment says so); printed:\n%s"
                            % (expected, tail(out)))
            break
        position += 1
    return failures


def matches(expected, actual):
    """Expected lines against actual ones, "..." matching any number of lines."""
    if not expected:
        return not actual
    if expected[0].strip() == "...":
        return any(matches(expected[1:], actual[k:]) for k in range(len(actual) + 1))
    return bool(actual) and expected[0].strip() == actual[0].strip() and \
        matches(expected[1:], actual[1:])


def check_transcript(block, scratch, env):
    failures = []
    commands, current = [], None
    for line in block.text.splitlines():
        if line.startswith("$ "):
            current = [line[2:], []]
            commands.append(current)
        elif current is not None:
            current[1].append(line)
    for command, expected in commands:
        status, out, err = run(command, scratch, env)
        if status != 0:
            failures.append("'%s' exited with %d\n%s" % (command, status, tail(err)))
        elif not matches(expected, out.rstrip("\n").splitlines()):
            failures.append("'%s' printed other lines than the document shows:\n%s"
                            % (command, tail(out, 40)))
    return failures


OPTION = re.compile(r"(?<![\w-])(--[a-z][a-z-]*|-[a-z])\b")


def help_options(text):
    """The options --help lists, one set per entry: the options that start a line indented by
    one to four spaces ("  -o, --output FILE" gives {-o, --output}, two spellings of one
    option); deeper lines continue an entry's text."""
    entries = []
    for line in text.splitlines():
        match = re.match(r"^ {1,4}((?:-[\w-]+(?:,\s*|\s+|$))+)", line)
        if match:
            names = set(OPTION.findall(match.group(1)))
            if names:
                entries.append(names)
    return entries


def check_synopsis(block, scratch, env):
    """The synopsis and --help name the same options (-h/--help aside, which the README
    names in its prose)."""
    program = block.text.split()[0]
    status, out, err = run("%s --help" % program, scratch, env)
    if status != 0:
        return ["%s --help exited with %d" % (program, status)]
    documented = set(OPTION.findall(block.text))
    entries = [e for e in help_options(out) if not e & {"-h", "--help"}]
    failures = []
    unknown = sorted(documented - set().union(*entries)) if entries else sorted(documented)
    if unknown:
        failures.append("the synopsis names options that --help does not: %s" % " ".join(unknown))
    missing = sorted("/".join(sorted(e)) for e in entries if not e & documented)
    if missing:
        failures.append("--help has options that the synopsis lacks: %s" % " ".join(missing))
    return failures


def image_error(test_path, baseline_path):
    readers = []
    for path in (test_path, baseline_path):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        readers.append(reader)
    if readers[0].GetOutput().GetDimensions() != readers[1].GetOutput().GetDimensions():
        return None
    difference = vtkImageDifference()
    difference.SetInputConnection(readers[0].GetOutputPort())
    difference.SetImageConnection(readers[1].GetOutputPort())
    difference.Update()
    return difference.GetThresholdedError()


def picture_times(pictures):
    return {copy: os.stat(copy).st_mtime_ns for copy in pictures}


def check_pictures(pictures, before, source):
    """Every committed picture that a block rewrote must equal the committed one."""
    failures = []
    for copy, original in sorted(pictures.items()):
        if os.stat(copy).st_mtime_ns == before[copy]:
            continue
        error = image_error(copy, original)
        rel = os.path.relpath(original, source)
        if error is None:
            failures.append("the command made %s in another size than the committed one" % rel)
        elif error > IMAGE_THRESHOLD:
            failures.append("the command makes another picture than the committed %s (image "
                            "error %.1f > %g; new picture: %s)" % (rel, error, IMAGE_THRESHOLD, copy))
        else:
            print("  picture %s: image error %.2f" % (rel, error))
    return failures


CHECKS = {"sh": check_shell, "bash": check_shell, "shell": check_shell, "indented": check_shell,
          "python": check_python}


def check(block, scratch, env):
    if block.kind in CHECKS:
        return CHECKS[block.kind](block, scratch, env)
    if block.kind == "plain":
        lines = [line for line in block.text.splitlines() if line.strip()]
        if lines and lines[0].startswith("$ "):
            return check_transcript(block, scratch, env)
        if lines and lines[0].startswith("build/bin/curvature-cycles INPUT"):
            return check_synopsis(block, scratch, env)
    return ["a block this test does not know how to run (language '%s'): give it a language "
            "(sh, python), write it as a '$ ' transcript, or opt out with "
            "<!-- doc-test: skip: REASON -->" % block.kind]


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("source")
    parser.add_argument("build")
    parser.add_argument("scratch")
    parser.add_argument("--only", help="one document (README.md or Plugin/README.md)")
    parser.add_argument("--no-plugin", action="store_true")
    args = parser.parse_args()
    source, build, scratch = (os.path.abspath(p) for p in (args.source, args.build, args.scratch))
    pictures = make_scratch(source, build, scratch)
    env = environment(scratch, build)

    checker = Checker("TestDocCommands.py")
    ran, skipped, failed = 0, [], []
    for document in [args.only] if args.only else DOCUMENTS:
        with open(os.path.join(source, document)) as f:
            blocks = parse(document, f.read())
        for block in blocks:
            if block.skip is not None:
                skipped.append((block, block.skip))
                print("SKIP %s: %s" % (block.where(), block.skip))
                continue
            if args.no_plugin and block.needs_plugin():
                skipped.append((block, "--no-plugin"))
                print("SKIP %s: needs the ParaView plugin (--no-plugin)" % block.where())
                continue
            if not checker(not block.needs_plugin() or os.path.exists(os.path.join(build, PLUGIN)),
                         "%s: needs the ParaView plugin, which is not built (%s): run ctest -R "
                         "ParaViewPlugin, or pass --no-plugin" % (block.where(), PLUGIN)):
                failed.append(block)
                continue
            first = block.text.strip().splitlines()[0] if block.text.strip() else ""
            print("RUN  %s (%s): %s" % (block.where(), block.kind, first[:90]))
            before = picture_times(pictures)
            began = time.time()
            failures = check(block, scratch, env) + check_pictures(pictures, before, source)
            ran += 1
            print("     %.1f s" % (time.time() - began))
            for failure in failures:
                checker(False, "%s: %s" % (block.where(), failure))
            if failures:
                failed.append(block)
    print("%d blocks run, %d skipped, %d failed" % (ran, len(skipped), len(failed)))
    checker(ran > 0, "no block ran")
    return checker.result()


if __name__ == "__main__":
    sys.exit(main())
