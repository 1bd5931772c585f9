"""The one assertion helper of the Python tests (Testing/Python; Plugin/Testing imports it
from here): each check that fails prints one `FAILED:` line and is kept; `result()` prints
the verdict and gives the exit status. The C++ tests have the same in
Testing/Core/TestChecker.h.

    from checker import Checker
    check = Checker("TestSomething.py")
    check(len(cycles) == 6, "genus 3: 6 cycles, got %d" % len(cycles))
    sys.exit(check.result())
"""
import sys


class Checker:
    def __init__(self, name):
        self.name = name
        self.failures = []

    def __call__(self, ok, what):
        """Keeps `what` as a failure when `ok` is false; returns `ok`."""
        if not ok:
            self.failures.append(what)
            sys.stdout.flush()  # so that the line stays after what was printed before it
            print("FAILED:", what, file=sys.stderr, flush=True)
        return bool(ok)

    def result(self):
        """Prints "<name>: passed|FAILED (<n> failures)" and returns the exit status."""
        print("%s: %s (%d failures)" % (self.name, "FAILED" if self.failures else "passed",
                                        len(self.failures)))
        return 1 if self.failures else 0
