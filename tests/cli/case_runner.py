"""The command line shared by the CLI test scripts: `SCRIPT CASE --thicket BIN --source DIR --workdir DIR`.

Each script defines its cases as functions of one context object and ends with
`case_runner.main(globals(), Context)`. A case passes by returning and fails by raising.
"""
import argparse
import os
import shutil
import subprocess


class CommandContext:
    """What a case gets: the thicket binary, the source tree, its own empty folder, and a way to
    run a command in that folder and check its exit code."""

    def __init__(self, thicket, source, workdir):
        self.thicket = thicket
        self.source = source
        self.workdir = workdir

    def path(self, name):
        return os.path.join(self.workdir, name)

    def scene(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)
        return self.path(name)

    def run(self, *args, expect=0, **popen):
        result = subprocess.run([self.thicket, *args], cwd=self.workdir, capture_output=True, text=True, timeout=280,
                                **popen)
        if expect is not None and result.returncode != expect:
            raise AssertionError(f"thicket {' '.join(args)} exited {result.returncode}, expected {expect}\n"
                                 f"stdout:\n{result.stdout}\nstderr:\n{result.stderr}")
        return result


def main(cases, make_context):
    parser = argparse.ArgumentParser()
    parser.add_argument("case")
    parser.add_argument("--thicket", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--workdir", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.workdir, ignore_errors=True)
    os.makedirs(args.workdir)
    cases[args.case](make_context(os.path.abspath(args.thicket), args.source, args.workdir))
    print(f"{args.case}: passed")
