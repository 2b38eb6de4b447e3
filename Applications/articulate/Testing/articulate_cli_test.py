"""What the command-line tests share: running `articulate` in a scratch
folder and collecting failed checks."""
import os
import shutil
import subprocess
import sys


class CommandLineTest:
    def __init__(self, exe, work):
        self.exe, self.work = exe, work
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        self.failures = []

    def run(self, *args):
        p = subprocess.run([self.exe, *args], capture_output=True, text=True, cwd=self.work)
        return p.returncode, p.stdout, p.stderr

    def check(self, condition, what):
        if not condition:
            self.failures.append(what)

    def finish(self, message):
        if self.failures:
            print("\n".join(self.failures))
            sys.exit(1)
        print(message)
