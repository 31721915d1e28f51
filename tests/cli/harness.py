"""What the command-line test scripts share: a work folder of their own, cleared first (output
folders are never reused silently), checks that print ok/FAIL and are counted, and the exit."""
import os
import shutil
import sys


class Checks:
    def __init__(self, work):
        self.work = work
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        self.failures = []

    def __call__(self, condition, what):
        print(("ok   " if condition else "FAIL ") + what)
        if not condition:
            self.failures.append(what)

    def finish(self, name):
        if self.failures:
            print(f"{len(self.failures)} check(s) failed")
            sys.exit(1)
        print(f"all {name} checks passed")
