"""The command line shared by the CLI test scripts: `SCRIPT CASE --thicket BIN --source DIR --workdir DIR`.

Each script defines its cases as functions of one context object and ends with
`case_runner.main(globals(), Context)`. A case passes by returning and fails by raising.
"""
import argparse
import os
import shutil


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
