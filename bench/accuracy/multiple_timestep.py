#!/usr/bin/python3
"""The accuracy of multiple time steps (integrator.multiple_timestep) against the single step,
near jamming in the reduced reproduction's scene (docs/speed-accuracy.md, "Multiple time steps").

  /usr/bin/python3 bench/accuracy/multiple_timestep.py fixed|rule [--thicket BIN] [--jobs N] [--compare-only]

fixed: bench/accuracy/multiple_timestep/fixed.yaml, configs/paper-small/base.yaml at a fixed k_n (the
       one its stiffness rule held in the committed run) at three near-jamming points, each with the
       single step and with the contacts on substeps, the touching pairs' lubrication on the
       substeps (touching_pairs: inner) or once per step (outer); compared within the sweep.
rule:  bench/accuracy/multiple_timestep/sweep.yaml, configs/paper-small/base.yaml itself (stiffness
       auto) with touching_pairs: outer, against the same points of the committed single-step run
       (docs/reproduction/data/paper-small); the two runs' rules hold different k_n.
Each sweep is resumable (run the command again after a stop); its points are exported as data
(summaries and P(theta) means) to bench/accuracy/results/multiple-timestep/<mode>/ with the table
comparison.md. The runs of a pair are different trajectories of the same steady state, so each
difference is given in units of the two blocked standard errors combined. --compare-only redraws
the table from the committed data.
"""
import argparse
import math
import os
import subprocess
import sys

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import paper_figures  # noqa: E402  (the sweep reader and the data export)

SWEEPS = {"fixed": (os.path.join(HERE, "multiple_timestep", "fixed.yaml"),
                    os.path.join(ROOT, "build", "multiple-timestep-fixed")),
          "rule": (os.path.join(HERE, "multiple_timestep", "sweep.yaml"),
                   os.path.join(ROOT, "build", "multiple-timestep-rule"))}
RESULTS = os.path.join(HERE, "results", "multiple-timestep")
REFERENCE = os.path.join(ROOT, "docs", "reproduction", "data", "paper-small", "index.yaml")

# (label, summary path): the quantities the paper's figures are made of.
FIGURES = [("eta_s", "rheology.eta_s"), ("Z", "coordination.Z"),
           ("Z within h_min", "coordination.Z_within_gap_min"),
           ("<theta^2>", "force_distribution.theta_second_moment"),
           ("mobilized", "mobilization.mobilized_fraction")]


def points_of(index):
    """{(mu, phi, critical_load): point} of a sweep index or an exported data index."""
    points = paper_figures.read_sweeps([index], set())
    for p in points:
        with open(os.path.join(os.path.dirname(os.path.abspath(index)), p["entry"]["summary"])) as f:
            p["summary"] = yaml.safe_load(f)
    return points


def variant(point):
    """'single', or the multiple-time-step variant 'split, touching inner|outer'."""
    scene_set = point["entry"].get("set") or {}
    touching = scene_set.get("integrator.multiple_timestep.touching_pairs")
    substeps = point["summary"].get("physics", {}).get("substeps")
    if substeps is None:
        return "single"
    return f"split, touching {touching or 'outer'}"


def figure(point, path):
    return paper_figures.summary_figure(point["summary"], path)


def p_theta_chi2(a, b):
    """chi^2 per bin between two P(theta) means, each bin's error the snapshots' spread over the
    square root of their number (the snapshots are 0.1 strain apart, nearly independent)."""
    da, db = a["distributions"]["total"], b["distributions"]["total"]
    ea = np.asarray(da["pdf_std"]) / math.sqrt(max(da["snapshots"], 1))
    eb = np.asarray(db["pdf_std"]) / math.sqrt(max(db["snapshots"], 1))
    var = ea ** 2 + eb ** 2
    used = var > 0
    chi2 = float(np.sum((np.asarray(da["pdf"])[used] - np.asarray(db["pdf"])[used]) ** 2 / var[used]))
    return chi2 / max(int(used.sum()), 1), int(used.sum())


def row(key, a, b, label_b):
    """One table row: point b against point a."""
    steps_a, steps_b = int(a["summary"]["run"]["steps"]), int(b["summary"]["run"]["steps"])
    substeps = int(b["summary"]["physics"].get("substeps", 1))
    cells = (f"| {key[0]:g} | {key[1]:g} | {label_b} | {a['stiffness']:.3g}, {b['stiffness']:.3g} | "
             f"{steps_a:.3g} -> {steps_b:.3g} x {substeps} |")
    worst = 0.0
    for label, path in FIGURES:
        (ma, ea), (mb, eb) = figure(a, path), figure(b, path)
        if math.isnan(ma) or math.isnan(mb) or (label == "mobilized" and key[0] < 1e-3):
            cells += " - |"
            continue
        sigma = math.hypot(ea, eb)
        z = (mb - ma) / sigma if sigma > 0 else (math.inf if mb != ma else 0.0)
        worst = max(worst, abs(z))
        cells += f" {ma:.4g} +- {ea:.2g} \\| {mb:.4g} +- {eb:.2g} \\| {z:+.1f} |"
    chi2, bins = p_theta_chi2(a, b)
    return cells + f" {chi2:.2f} ({bins}) |", worst


def compare(mode, index):
    points = points_of(index)
    lines = [f"# Multiple time steps against the single step, `{mode}` (bench/accuracy/multiple_timestep.py)", "",
             "configs/paper-small/base.yaml (500 spheres, St 0.04, full lubrication at gap_min 0.01, drag, safety 5,",
             "6 strain units averaged after 1). split: `integrator.multiple_timestep: {inner: contact}`, the contacts on",
             "substeps of at most t_c/10 and the rest once per step of 0.5 tau_v; touching inner: the lubrication of the",
             "touching pairs on the substeps too. Each cell: single | split | (split - single)/sigma, sigma the two blocked",
             "standard errors combined; P(theta): chi^2 per bin between the two means (bins with data).", ""]
    if mode == "fixed":
        lines.append("The same fixed k_n in both runs (the one the stiffness rule held in the committed single-step run).")
        pairs = []

        def same(p):  # the single step's twin: the same scene but for the split, and the same seed
            return (p["mu"], p["phi"], p["stiffness"], int(p["summary"]["run"]["seed"]))

        singles = {same(p): p for p in points if variant(p) == "single"}
        for p in points:
            if variant(p) != "single" and same(p) in singles:
                seed = int(p["summary"]["run"]["seed"])
                label = variant(p) + (f" (seed {seed})" if seed != 1 else "")
                pairs.append(((p["mu"], p["phi"]), singles[same(p)], p, label))
    else:
        lines.append("Stiffness auto in both runs: each run's rule holds its own k_n (within 25% of its target overlap);")
        lines.append("single: the committed run, docs/reproduction/data/paper-small.")
        reference = {(p["mu"], p["phi"], p["critical_load"]): p for p in points_of(REFERENCE)}
        pairs = [((p["mu"], p["phi"]), reference[(p["mu"], p["phi"], p["critical_load"])], p, variant(p))
                 for p in points if (p["mu"], p["phi"], p["critical_load"]) in reference]
    header = "| mu | phi | split | k_n single, split | steps single -> split x substeps |"
    for label, _ in FIGURES:
        header += f" {label} |"
    header += " P(theta) chi^2/bin |"
    lines += ["", header, "|" + "---|" * (header.count("|") - 1)]
    worst = 0.0
    for key, a, b, label in sorted(pairs, key=lambda t: (t[0], t[3])):
        text, largest = row(key, a, b, label)
        lines.append(text)
        worst = max(worst, largest)
    lines += ["", f"Largest |difference|/sigma over the table: {worst:.1f}."]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=sorted(SWEEPS))
    parser.add_argument("--thicket", default=os.path.join(ROOT, "build", "release", "bin", "thicket"))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--compare-only", action="store_true")
    parser.add_argument("--output", help="folder of comparison.md (default: the data folder)")
    args = parser.parse_args()
    sweep, output = SWEEPS[args.mode]
    data = os.path.join(RESULTS, args.mode)
    if not args.compare_only:
        status = subprocess.run([args.thicket, "sweep", sweep, "--jobs", str(args.jobs)]).returncode
        if status == 1:
            return 1
        paper_figures.export_data(paper_figures.read_sweeps([os.path.join(output, "index.yaml")], set()), data)
    table = compare(args.mode, os.path.join(data, "index.yaml"))
    output_folder = args.output or data
    os.makedirs(output_folder, exist_ok=True)
    with open(os.path.join(output_folder, "comparison.md"), "w") as f:
        f.write(table)
    print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
