#!/usr/bin/python3
"""The speed-accuracy study (issue "speed against accuracy", item 1): one knob at a time around a
base scene, against a reference run, for each reference scene.

  bench/accuracy/speed_accuracy_study.py [--thicket BIN] [--workdir DIR] [--jobs 2]
                                         [--scenes phi0.55-mu0.5,...] [--knobs safety,...]
                                         [--strain 4] [--warmup 1]

For every run it records the wall time and eta_s, Z, the mobilized fraction and P(theta) (its
first two moments from the mean histogram and the fitted b, beta of Eq. 3 of the paper), then
the error of each against the reference run with the combined standard error (blocked standard
errors from thicket's summary; the fit's from its covariance). A run whose output is complete is
not run again (resume after a kill). Results: DIR/study.json, DIR/study.md and DIR/study-*.png;
docs/speed-accuracy.md quotes them.

The scenes: N = 500 bidisperse spheres (1:1.4, equal volumes), phi = 0.55 and 0.60, mu = 0.5
and 1e-4, contact + drag + lubrication, gdot = 1, St = 0.04 (density 0.04), as
configs/dense-frictional.yaml. Base knobs: safety 5 (dt = 0.5 tau_v), k_n = 1e5, gap_min 1e-2,
gap_max 0.05, model normal. The reference: N = 1000, k_n = 1e6, safety 2, gap_min 1e-2,
gap_max 0.1, model full, 1.5x the averaging strain.
"""
import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import sys
import time

import h5py
import numpy as np
import yaml

SCENES = {
    "phi0.55-mu0.5": {"phi": 0.55, "mu": 0.5},
    "phi0.55-mu1e-4": {"phi": 0.55, "mu": 1e-4},
    "phi0.60-mu0.5": {"phi": 0.60, "mu": 0.5},
    "phi0.60-mu1e-4": {"phi": 0.60, "mu": 1e-4},
}

BASE = {"count": 500, "safety": 5.0, "stiffness": 1e5, "gap_min": 1e-2, "gap_max": 0.05, "model": "normal",
        "strain_factor": 1.0}
# The most accurate run affordable here (about 4 min per scene on this machine): twice the
# particles, 2.5x smaller step, 10x stiffer, the full model, a wider lubrication range and 1.5x
# the averaging. gap_min is the base's: it is a model parameter (the regularisation) more than a
# numerical one, and 3e-3 would cost another 3.3x; its knob shows what it changes.
REFERENCE = {"count": 1000, "safety": 2.0, "stiffness": 1e6, "gap_min": 1e-2, "gap_max": 0.1, "model": "full",
             "strain_factor": 1.5}

# One knob at a time; the base value is the base run itself.
KNOBS = {
    "safety": [1.0, 2.0, 10.0],
    "stiffness": [1e4, 1e6],
    "gap_min": [3e-3, 3e-2],
    "gap_max": [0.025, 0.1],
    "model": ["full"],
    "count": [250, 1000],
}
# Combinations that could undercut `balanced` (full model, k_n 1e6, gap_max 0.1, safety 5):
# the step is already at its limit and k_n costs nothing while lubrication sets the step, so
# the one cheaper candidate is the shorter lubrication range.
CANDIDATES = {"full-k1e6-gapmax0.05": {"stiffness": 1e6, "model": "full", "gap_max": 0.05}}
# The averaging strain is measured without new runs: the base run's series, cut short.
AVERAGING_FRACTIONS = [0.25, 0.5]


PRESETS = ["fast", "balanced", "accurate"]


def scene_yaml(scene, knobs, strain, warmup, seed, preset=None):
    """The scene of one run; with `preset`, the keys the preset sets are left to it."""
    total = warmup + strain * knobs["strain_factor"]
    if preset is None:
        contact = f"stiffness: {knobs['stiffness']:g}, "
        lubrication = f"{{model: {knobs['model']}, gap_min: {knobs['gap_min']:g}, gap_max: {knobs['gap_max']:g}}}"
        integrator = f"{{timestep: auto, safety: {knobs['safety']:g}}}"
        accuracy = ""
    else:
        contact = ""
        # gap_min is the scene's model choice (the regularisation), not the preset's.
        lubrication = f"{{gap_min: {knobs['gap_min']:g}}}"
        integrator = "{timestep: auto}"
        accuracy = f"accuracy: {preset}\n"
    return f"""\
{accuracy}seed: {seed}
particles: {{count: {knobs['count']}, diameters: [1.0, 1.4], density: 0.04}}
volume_fraction: {scene['phi']}
flow: {{shear_rate: 1.0}}
forces:
  contact: {{{contact}friction: {scene['mu']:g}}}
  lubrication: {lubrication}
  drag: {{}}
integrator: {integrator}
run: {{strain: {total:g}}}
observers:
  - {{type: rheology, every: {{strain: 0.02}}, after: {{strain: {warmup:g}}}}}
  - {{type: coordination, every: {{strain: 0.02}}, after: {{strain: {warmup:g}}}}}
  - {{type: force_distribution, every: {{strain: 0.05}}, after: {{strain: {warmup:g}}}}}
  - {{type: mobilization, every: {{strain: 0.05}}, after: {{strain: {warmup:g}}}}}
"""


def run_status(out):
    """The output's status attribute, or None when there is no readable output."""
    try:
        with h5py.File(out, "r") as f:
            return str(f.attrs.get("status", ""))
    except OSError:
        return None


def run_one(thicket, workdir, name, text):
    """Runs one scene unless its output is complete (a half-written one is redone); returns
    (output, summary, why it did not complete or None)."""
    scene = os.path.join(workdir, f"{name}.yaml")
    out = os.path.join(workdir, f"{name}.h5")
    summary = os.path.join(workdir, f"{name}.summary.yaml")
    refused = os.path.join(workdir, f"{name}.refused.txt")
    same_scene = os.path.exists(scene) and open(scene).read() == text
    with open(scene, "w") as f:
        f.write(text)
    status = run_status(out)
    if os.path.exists(summary) and status == "complete":
        return out, summary, None
    # A run that blew up does so again (same scene, same seed); one killed mid-way is redone.
    if same_scene and status and status.startswith("failed"):
        return out, summary, status
    if os.path.exists(refused) and open(refused).read().startswith(text):
        return out, summary, open(refused).read()[len(text):]
    command = [thicket, "run", scene, "-o", out, "--overwrite", "--summary", summary, "--quiet"]
    # The child's own CPU time (wait4), less disturbed by other jobs on the machine than its
    # wall time; kept beside the output for the cost column.
    log = os.path.join(workdir, f"{name}.log")
    with open(log, "w") as stream:
        process = subprocess.Popen(command, stdout=stream, stderr=stream)
        _, code, usage = os.wait4(process.pid, 0)
    with open(os.path.join(workdir, f"{name}.cpu"), "w") as f:
        f.write(f"{usage.ru_utime + usage.ru_stime}\n")
    if os.waitstatus_to_exitcode(code) == 0:
        return out, summary, None
    stderr = open(log).read()
    status = run_status(out)
    why = status if status and status.startswith("failed") else "refused: " + stderr.strip().splitlines()[-1]
    if status is None:  # refused before any work: remember it, so a resumed study does not ask again
        with open(refused, "w") as f:
            f.write(text + why)
    return out, summary, why


def eq3(theta, a, b, c, beta):
    """Eq. 3 of the paper: P(theta) = a (1 - b exp(-c theta^2)) exp(-beta theta)."""
    return a * (1.0 - b * np.exp(-c * theta**2)) * np.exp(-beta * theta)


def fit_eq3(theta, pdf, err):
    from scipy.optimize import curve_fit
    mask = (pdf > 0) & (theta < 4.0)
    sigma = np.where(err[mask] > 0, err[mask], np.max(err[mask]) if np.any(err[mask] > 0) else 1.0)
    try:
        popt, pcov = curve_fit(eq3, theta[mask], pdf[mask], p0=[2.0, 0.5, 2.0, 1.5], sigma=sigma,
                               absolute_sigma=True, maxfev=20000)
        perr = np.sqrt(np.diag(pcov))
    except (RuntimeError, ValueError):
        return {k: (math.nan, math.nan) for k in "abc"} | {"beta": (math.nan, math.nan)}
    return {"a": (popt[0], perr[0]), "b": (popt[1], perr[1]), "c": (popt[2], perr[2]), "beta": (popt[3], perr[3])}


def blocked_mean(values):
    """Mean and its standard error by Flyvbjerg-Petersen blocking (the plateau's largest estimate)."""
    x = np.asarray(values, dtype=float)
    n = len(x)
    if n < 2:
        return float(np.mean(x)), math.nan
    best = np.std(x, ddof=1) / math.sqrt(n)
    while len(x) >= 4:
        x = 0.5 * (x[0:len(x) // 2 * 2:2] + x[1:len(x) // 2 * 2:2])
        best = max(best, np.std(x, ddof=1) / math.sqrt(len(x)))
    return float(np.mean(values)), float(best)


def measure(out, summary_path, fraction=1.0):
    """The figures of one run; `fraction` < 1 keeps the first part of the averaging window only."""
    with open(summary_path) as f:
        summary = yaml.safe_load(f)
    figures = {"wall_seconds": summary["run"]["wall_seconds"], "steps": summary["run"]["steps"],
               "dt": summary["run"]["dt"], "particles": summary["run"]["particles"]}
    figures["particle_steps"] = figures["steps"] * figures["particles"]
    cpu = summary_path.replace(".summary.yaml", ".cpu")
    figures["cpu_seconds"] = float(open(cpu).read()) if os.path.exists(cpu) else math.nan
    with h5py.File(out, "r") as f:
        def series(group, name):
            values = f[f"observers/{group}/{name}"][()]
            keep = max(2, int(round(len(values) * fraction)))
            return values[:keep]
        figures["eta_s"] = blocked_mean(series("rheology", "eta_s"))
        figures["Z"] = blocked_mean(series("coordination", "Z"))
        figures["mobilized_fraction"] = blocked_mean(series("mobilization", "mobilized_fraction"))
        figures["max_overlap"] = float(np.max(series("rheology", "max_overlap")))
        fd = f["observers/force_distribution"]
        edges = fd["bin_edges"][()]
        pdfs = fd["pdf"][()]
        keep = max(2, int(round(len(pdfs) * fraction)))
        pdfs = pdfs[:keep]
        pdf_mean = pdfs.mean(axis=0)
        pdf_err = pdfs.std(axis=0, ddof=1) / math.sqrt(len(pdfs))
        theta = 0.5 * (edges[1:] + edges[:-1])
        width = np.diff(edges)
        # The moments of each snapshot's histogram, then their mean and blocked error.
        m1 = (pdfs * theta * width).sum(axis=1)
        m2 = (pdfs * theta**2 * width).sum(axis=1)
        figures["theta_mean"] = blocked_mean(m1)
        figures["theta_second_moment"] = blocked_mean(m2)
        fit = fit_eq3(theta, pdf_mean, pdf_err)
        figures["b"] = fit["b"]
        figures["beta"] = fit["beta"]
    return figures


QUANTITIES = ["eta_s", "Z", "mobilized_fraction", "theta_mean", "theta_second_moment", "b", "beta"]


def error_against(figures, reference):
    """Relative error (absolute for Z) and its standard error, per quantity."""
    errors = {}
    for q in QUANTITIES:
        value, err = figures[q]
        ref, ref_err = reference[q]
        combined = math.hypot(err if math.isfinite(err) else 0.0, ref_err if math.isfinite(ref_err) else 0.0)
        if q == "Z":
            errors[q] = (value - ref, combined)
        else:
            errors[q] = ((value - ref) / ref if ref else math.nan, combined / abs(ref) if ref else math.nan)
    return errors


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--thicket", default=os.path.join(root, "build/release/bin/thicket"))
    parser.add_argument("--workdir", default=os.path.join(root, "build/accuracy-study"))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--scenes", default=",".join(SCENES))
    parser.add_argument("--knobs", default=",".join(KNOBS))
    parser.add_argument("--strain", type=float, default=4.0, help="averaging strain of the base run")
    parser.add_argument("--warmup", type=float, default=1.0)
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--presets", default=",".join(PRESETS),
                        help="accuracy presets to run as thicket sets them (empty: none)")
    parser.add_argument("--long-presets", default="balanced",
                        help="presets also run with 3x the averaging strain, to resolve their error "
                             "below the base run's statistical error (empty: none)")
    args = parser.parse_args()
    if not os.path.exists(args.thicket):
        subprocess.run([os.path.join(root, "scripts/ensure_dependencies.sh")], check=False)
        subprocess.run(["cmake", "--preset", "release", "-S", root], check=True, cwd=root)
        subprocess.run(["cmake", "--build", "--preset", "release", "--target", "thicket"], check=True, cwd=root)
    os.makedirs(args.workdir, exist_ok=True)
    scenes = args.scenes.split(",")
    knobs = args.knobs.split(",")

    presets = [p for p in args.presets.split(",") if p]
    runs = []  # (scene, label, knob, value, settings)
    for scene in scenes:
        runs.append((scene, "reference", None, None, REFERENCE))
        runs.append((scene, "base", None, None, BASE))
        for knob in knobs:
            for value in KNOBS[knob]:
                runs.append((scene, f"{knob}={value:g}" if not isinstance(value, str) else f"{knob}={value}", knob,
                             value, BASE | {knob: value}))
        for name, change in CANDIDATES.items():
            runs.append((scene, f"candidate={name}", "candidate", name, BASE | change))
        for preset in presets:
            runs.append((scene, f"preset={preset}", "preset", preset, BASE))
        for preset in [p for p in args.long_presets.split(",") if p]:
            runs.append((scene, f"preset={preset}-long", "preset", preset, BASE | {"strain_factor": 3.0}))
    started = time.time()
    outputs = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {}
        for scene, label, knob, value, settings in runs:
            name = f"{scene}.{label}".replace("=", "-")
            text = scene_yaml(SCENES[scene], settings, args.strain, args.warmup, args.seed,
                              preset=value if knob == "preset" else None)
            futures[pool.submit(run_one, args.thicket, args.workdir, name, text)] = (scene, label)
        for future in concurrent.futures.as_completed(futures):
            scene, label = futures[future]
            outputs[(scene, label)] = future.result()
            why = outputs[(scene, label)][2]
            print(f"[{time.time() - started:7.0f} s] {scene} {label}: {why or 'complete'}", flush=True)

    results = {}
    for scene in scenes:
        out, summary, why = outputs[(scene, "reference")]
        if why:
            print(f"{scene}: the reference did not complete ({why}); no errors for this scene", flush=True)
            results[scene] = [{"label": "reference", "knob": None, "failed": why}]
            continue
        reference = measure(out, summary)
        entries = [{"label": "reference", "knob": None, "figures": reference}]

        def add(label, knob, run_output, fraction=1.0):
            out, summary, why = run_output
            if why:
                entries.append({"label": label, "knob": knob, "failed": why})
                return None
            figures = measure(out, summary, fraction)
            entries.append({"label": label, "knob": knob, "figures": figures, "errors": error_against(figures, reference)})
            return figures

        base = add("base", "base", outputs[(scene, "base")])
        if base is not None:
            for fraction in AVERAGING_FRACTIONS:
                cut = add(f"averaging={args.strain * fraction:g}", "averaging", outputs[(scene, "base")], fraction)
                share = (args.warmup + args.strain * fraction) / (args.warmup + args.strain)
                for key in ("wall_seconds", "cpu_seconds", "particle_steps"):
                    cut[key] = base[key] * share
        for s, label, knob, value, settings in runs:
            if s == scene and knob is not None:
                add(label, knob, outputs[(scene, label)])
        results[scene] = entries

    with open(os.path.join(args.workdir, "study.json"), "w") as f:
        json.dump({"base": BASE, "reference": REFERENCE, "knobs": KNOBS, "strain": args.strain, "warmup": args.warmup,
                   "seed": args.seed, "results": results}, f, indent=1)
    write_markdown(args, results)
    plot(args, results)


def fmt(pair, absolute=False):
    value, err = pair
    if not math.isfinite(value):
        return "n/a"
    if absolute:
        return f"{value:+.3f} ± {err:.3f}"
    return f"{100 * value:+.1f} ± {100 * err:.1f}%"


def write_markdown(args, results):
    lines = [f"# Speed-accuracy study ({time.strftime('%Y-%m-%d')})", "",
             "`bench/accuracy/speed_accuracy_study.py " + " ".join(sys.argv[1:]) + "`", "",
             f"Base: {BASE}; reference: {REFERENCE}; averaging strain {args.strain:g} after {args.warmup:g} "
             "(the reference averages 1.5x as long). Errors are against the reference, with the combined "
             "standard error; Z is absolute, the rest relative. Cost is wall seconds of the run.", ""]
    for scene, entries in results.items():
        if "failed" in entries[0]:
            lines += [f"## {scene}", "", f"The reference run did not complete: {entries[0]['failed']}", ""]
            continue
        ref = entries[0]["figures"]
        lines += [f"## {scene}", "",
                  f"Reference: eta_s {ref['eta_s'][0]:.4g} ± {ref['eta_s'][1]:.2g}, Z {ref['Z'][0]:.4g} ± {ref['Z'][1]:.2g}, "
                  f"mobilized {ref['mobilized_fraction'][0]:.4g}, <theta^2> {ref['theta_second_moment'][0]:.4g}, "
                  f"b {ref['b'][0]:.3g}, beta {ref['beta'][0]:.3g}; {ref['wall_seconds']:.0f} s, dt {ref['dt']:.3g}, "
                  f"max overlap {ref['max_overlap']:.3g}", "",
                  "| run | wall s | CPU s | particle-steps | dt | eta_s | Z | mobilized | <theta> | <theta^2> | b | beta | max overlap |",
                  "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for entry in entries[1:]:
            if "failed" in entry:
                lines.append(f"| {entry['label']} | did not complete: {entry['failed'][:160]} |" + " |" * 11)
                continue
            fig, err = entry["figures"], entry["errors"]
            lines.append(f"| {entry['label']} | {fig['wall_seconds']:.0f} | {fig['cpu_seconds']:.0f} | "
                         f"{fig['particle_steps']:.3g} | {fig['dt']:.3g} | {fmt(err['eta_s'])} | "
                         f"{fmt(err['Z'], True)} | {fmt(err['mobilized_fraction'])} | {fmt(err['theta_mean'])} | "
                         f"{fmt(err['theta_second_moment'])} | {fmt(err['b'])} | {fmt(err['beta'])} | "
                         f"{fig['max_overlap']:.3g} |")
        lines.append("")
    lines += knob_effects(results)
    with open(os.path.join(args.workdir, "study.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def knob_effects(results):
    """What each knob changes on its own: the run against the base run (not the reference),
    for eta_s (relative) and Z (absolute), one column per scene."""
    scenes = list(results)
    lines = ["## The effect of each knob on its own (against the base run)", "",
             "eta_s relative and Z absolute change from the base run, with the combined standard error.", "",
             "| run | " + " | ".join(scenes) + " |", "|---|" + "---:|" * len(scenes)]
    labels = []
    for entries in results.values():
        for e in entries[2:]:
            if e["label"] not in labels:
                labels.append(e["label"])
    for label in labels:
        cells = []
        for scene in scenes:
            entries = {e["label"]: e for e in results[scene]}
            base, run = entries.get("base"), entries.get(label)
            if not base or "failed" in base or not run:
                cells.append("")
            elif "failed" in run:
                cells.append("failed" if run["failed"].startswith("failed") else "refused")
            else:
                (e1, s1), (e0, s0) = run["figures"]["eta_s"], base["figures"]["eta_s"]
                (z1, t1), (z0, t0) = run["figures"]["Z"], base["figures"]["Z"]
                cells.append(f"{100 * (e1 / e0 - 1):+.0f} ± {100 * math.hypot(s1, s0) / e0:.0f}%, "
                             f"{z1 - z0:+.2f} ± {math.hypot(t1, t0):.2f}")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return lines + [""]


def plot(args, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    quantities = [("eta_s", "|error| of eta_s"), ("Z", "|error| of Z (absolute)"),
                  ("mobilized_fraction", "|error| of the mobilized fraction"),
                  ("theta_second_moment", "|error| of <theta^2>"), ("b", "|error| of b"), ("beta", "|error| of beta")]
    for scene, entries in results.items():
        entries = [e for e in entries if "failed" not in e]
        if len(entries) < 2 or entries[1]["knob"] != "base":
            continue
        fig, axes = plt.subplots(2, 3, figsize=(13, 7.5))
        base = entries[1]
        knobs = sorted({e["knob"] for e in entries[2:] if e["knob"] not in ("preset", "base", "candidate")})
        for ax, (q, title) in zip(axes.flat, quantities):
            for knob in knobs:
                chosen = [base] + [e for e in entries if e["knob"] == knob]
                chosen.sort(key=lambda e: e["figures"]["wall_seconds"])
                cost = [e["figures"]["wall_seconds"] for e in chosen]
                error = [abs(e["errors"][q][0]) for e in chosen]
                sigma = [e["errors"][q][1] for e in chosen]
                ax.errorbar(cost, error, yerr=sigma, marker="o", capsize=2, label=knob)
            for e in entries:
                if e["knob"] == "preset":
                    ax.plot(e["figures"]["wall_seconds"], abs(e["errors"][q][0]), "k*", markersize=11)
                    ax.annotate(e["label"].split("=")[1], (e["figures"]["wall_seconds"], abs(e["errors"][q][0])),
                                fontsize=7, xytext=(4, 4), textcoords="offset points")
            ax.set_xscale("log")
            ax.set_xlabel("wall seconds")
            ax.set_title(title, fontsize=9)
        axes.flat[0].legend(fontsize=7)
        fig.suptitle(f"{scene}: error against the reference vs cost, one curve per knob (through the base run)")
        fig.tight_layout()
        fig.savefig(os.path.join(args.workdir, f"study-{scene}.png"), dpi=90)
        plt.close(fig)


if __name__ == "__main__":
    main()
