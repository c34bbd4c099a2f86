#!/usr/bin/python3
"""The committed results are what their committed data makes (issue 14, "Results that last").

  committed_results_tests.py CASE --thicket BIN --source DIR --workdir DIR

Long sweeps are not rerun in CI; what they measured is committed as data (each point's summary
and P(theta) means, and the index), beside the tables and figures drawn from it. These cases
redraw the tables from the data alone, with the repository's own scripts, and compare them with
the committed ones byte for byte (a JSON file's numbers to a relative 1e-4: same_files): a table
edited by hand, or data changed without the tables (or the scripts' analysis changed without
redrawing), fails here.
"""
import json
import math
import os
import re
import subprocess

import case_runner


class Context:
    def __init__(self, thicket, source, workdir):
        self.thicket = thicket
        self.source = source
        self.workdir = workdir


def check(condition, message):
    if not condition:
        raise AssertionError(message)


# The hard-sphere study's P(theta) and extrapolation fits are scipy's (curve_fit,
# least_squares), which stop at a relative tolerance of 1e-8 (ftol, xtol): their last digits
# follow the machine's BLAS and vector paths. A new machine (AMD EPYC family 26) gave relative
# differences of 1e-9 on the P(theta) fits and up to 1.6e-6 on the power-law extrapolation
# (its exponent is weakly determined). A JSON file's numbers are compared to 1e-4 relative, 60
# times that spread and below any digit the tables print (4 significant at most); its keys,
# strings and structure, and the tables, byte for byte.
FIT_RELATIVE_TOLERANCE = 1e-4


def same_json(a, b, where="$"):
    """None when a and b are the same structure with numbers equal to FIT_RELATIVE_TOLERANCE,
    else the path of the first difference."""
    if isinstance(a, bool) or isinstance(b, bool) or not isinstance(a, (int, float)) or not isinstance(b, (int, float)):
        if type(a) is not type(b):
            return where
        if isinstance(a, dict):
            if list(a) != list(b):
                return where
            return next((d for k in a if (d := same_json(a[k], b[k], f"{where}.{k}"))), None)
        if isinstance(a, list):
            if len(a) != len(b):
                return where
            return next((d for k, (x, y) in enumerate(zip(a, b)) if (d := same_json(x, y, f"{where}[{k}]"))), None)
        return None if a == b else where
    both_nan = math.isnan(a) and math.isnan(b)  # a fit that could not be made, in both
    return None if both_nan or math.isclose(a, b, rel_tol=FIT_RELATIVE_TOLERANCE, abs_tol=0.0) else where


def same_files(committed_dir, redrawn_dir, names):
    for name in names:
        committed = os.path.join(committed_dir, name)
        redrawn = os.path.join(redrawn_dir, name)
        check(os.path.isfile(committed), f"{committed} is not committed")
        with open(committed) as f:
            a = f.read()
        with open(redrawn) as f:
            b = f.read()
        if name.endswith(".json"):
            difference = same_json(json.loads(a), json.loads(b))
            check(difference is None, f"{committed} is not what its committed data makes at {difference} "
                                      f"(relative tolerance {FIT_RELATIVE_TOLERANCE}; redrawn: {redrawn})")
        else:
            check(a == b, f"{committed} is not what its committed data makes (redrawn: {redrawn})")


def hard_sphere_study_tables_are_what_its_data_makes(ctx):
    results = os.path.join(ctx.source, "bench", "accuracy", "results", "hard-sphere")
    check(os.path.isfile(os.path.join(results, "data", "stiffness", "index.yaml")), "no committed data")
    redrawn = os.path.join(ctx.workdir, "hard-sphere")
    result = subprocess.run(["/usr/bin/python3", os.path.join(ctx.source, "bench", "accuracy", "hard_sphere_limit.py"),
                             "analyse", "--output", redrawn], capture_output=True, text=True, timeout=280)
    check(result.returncode == 0, result.stdout + result.stderr)
    same_files(results, redrawn, ["hard-sphere.md", "hard-sphere.json"])


def multiple_timestep_tables_are_what_their_data_makes(ctx):
    results = os.path.join(ctx.source, "bench", "accuracy", "results", "multiple-timestep")
    for mode in ("fixed", "rule"):
        check(os.path.isfile(os.path.join(results, mode, "index.yaml")), f"no committed {mode} data")
        redrawn = os.path.join(ctx.workdir, "multiple-timestep", mode)
        result = subprocess.run(["/usr/bin/python3", os.path.join(ctx.source, "bench", "accuracy", "multiple_timestep.py"),
                                 mode, "--compare-only", "--output", redrawn], capture_output=True, text=True, timeout=120)
        check(result.returncode == 0, result.stdout + result.stderr)
        same_files(os.path.join(results, mode), redrawn, ["comparison.md"])


def reproduction_tables_are_what_its_data_makes(ctx):
    """docs/reproduction/hard-sphere/ (the reduced reproduction in the hard-sphere limit) from
    docs/reproduction/data/paper-small/ (its points' summaries and P(theta) means), with the fits
    made by this build's `thicket fit`."""
    redraw_reproduction(ctx, "hard-sphere", "paper-small")


def low_stokes_tables_are_what_their_data_makes(ctx):
    """docs/reproduction/low-stokes/ (the reproduction with its frictional near-jamming points at
    St 0.0025, configs/paper-small/low-stokes.yaml) from the two committed data sets."""
    redraw_reproduction(ctx, "low-stokes", "paper-small", instead="paper-small-low-stokes")


def finite_size_tables_are_what_their_data_makes(ctx):
    """docs/reproduction/finite-size/: Table 1 of the 1872-sphere points and of their 500-sphere
    counterparts (--same-points-as), from the committed data sets."""
    redraw_reproduction(ctx, "finite-size/n1872", "paper-small-finite-size", names=["table1.md"])
    redraw_reproduction(ctx, "finite-size/n500", ["paper-small", "paper-small-low-stokes"],
                        same_points_as="paper-small-finite-size", names=["table1.md"])


def sweep_cost_tables_are_what_their_data_makes(ctx):
    """bench/sweeps/results/<date>.md: every `compare_sweeps.py ... --markdown` command it quotes,
    run on the committed data (<date>/*.json), prints exactly the tables that follow the command."""
    results = os.path.join(ctx.source, "bench", "sweeps", "results")
    pages = sorted(name for name in os.listdir(results) if name.endswith(".md"))
    check(pages, f"no results page in {results}")
    quoted = 0
    for page in pages:
        with open(os.path.join(results, page)) as f:
            text = f.read()
        for match in re.finditer(r"`bench/sweeps/compare_sweeps\.py ([^`]*)`:\n\n", text):
            arguments = match.group(1).split()
            result = subprocess.run(["/usr/bin/python3", os.path.join(ctx.source, "bench", "sweeps", "compare_sweeps.py"),
                                     *arguments], capture_output=True, text=True, timeout=120, cwd=ctx.source)
            check(result.returncode == 0, result.stdout + result.stderr)
            tables = result.stdout[result.stdout.index("| "):].rstrip("\n")
            following = text[match.end():match.end() + len(tables)]
            check(following == tables, f"{page}: the tables after `compare_sweeps.py {match.group(1)}` are not what "
                                       f"it prints on the committed data:\n{tables}")
            quoted += 1
    check(quoted > 0, "no compare_sweeps.py command quoted in bench/sweeps/results")


def redraw_reproduction(ctx, tables, data_sets, instead=None, same_points_as=None,
                        names=("table1.md", "measurements.md", "measurements.json")):
    """scripts/paper_figures.py on docs/reproduction/data/<data set>/index.yaml (one or several;
    with --instead or --same-points-as those of the sets named), with this build's `thicket fit`;
    its tables must be docs/reproduction/<tables>/'s."""
    def index_of(name):
        index = os.path.join(ctx.source, "docs", "reproduction", "data", name, "index.yaml")
        check(os.path.isfile(index), f"{index} is not committed")
        return index
    arguments = [index_of(name) for name in ([data_sets] if isinstance(data_sets, str) else data_sets)]
    arguments += ["--instead", index_of(instead)] if instead else []
    arguments += ["--same-points-as", index_of(same_points_as)] if same_points_as else []
    redrawn = os.path.join(ctx.workdir, tables)
    result = subprocess.run(["/usr/bin/python3", os.path.join(ctx.source, "scripts", "paper_figures.py"), *arguments,
                             "-o", redrawn, "--thicket", ctx.thicket], capture_output=True, text=True, timeout=280)
    # Exit 2: a fit could not be made (named in the tables); the tables are written all the same.
    check(result.returncode in (0, 2), result.stdout + result.stderr)
    same_files(os.path.join(ctx.source, "docs", "reproduction", tables), redrawn, list(names))


if __name__ == "__main__":
    case_runner.main(globals(), Context)
