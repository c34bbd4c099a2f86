#!/usr/bin/python3
"""The hard-sphere limit near jamming (docs/speed-accuracy.md, "The hard-sphere limit"): how
far eta_s, Z, Z without rattlers, <theta>, <theta^2> and the Eq. 3 fit of P(theta) still move
with the contact stiffness, and with the other knobs near-jamming numbers depend on.

  bench/accuracy/hard_sphere_limit.py run [--part stiffness,step,damped,knobs,presets,inertia] [--jobs 2] [--workdir DIR]
  bench/accuracy/hard_sphere_limit.py export [--workdir DIR]       # the complete points -> data/
  bench/accuracy/hard_sphere_limit.py analyse [--output DIR]         # data/ -> results/hard-sphere/*

`run` writes one `thicket sweep` file per part into the work folder (default
bench/accuracy/hard-sphere-work/, not committed) and runs it: resumable, a second call runs only
what is not complete. `export` copies what the analysis needs of every complete point (its
summary and its P(theta) means, no HDF5 file) into bench/accuracy/results/hard-sphere/data/,
which is committed, so that `analyse` redraws every table and figure from the repository.

The scenes are configs/paper-small's before the hard-sphere limit (500 spheres, St 0.04,
`balanced`: full lubrication with gap_max 0.1 and gap_min 0.01, safety 5; 1 strain unit of
warm-up, 6 averaged), with a fixed k_n:
  stiffness  mu = 1e-4, 0.5, 10 at one volume fraction within 0.02 of the rigid-sphere phi_J
             (0.63, 0.575 and 0.55), a second near one for mu <= 0.5 (0.64, 0.58) and one mid
             (0.58, 0.54, 0.50), k_n = 1e5 ... 1e8 (the observers of the time: BASE_FIRST).
  step       at the three nearest points, k_n = 1e8: the step t_c/25 (safety 2) against t_c/10.
  damped     mu = 1e-4, phi 0.63 with a critical dashpot on every pair (`restitution: 0`),
             k_n = 1e6 and 1e7, with today's observers (Z within h_min, P(theta) normalised by
             the run and over the pairs within h_min).
  knobs      at mu = 1e-4, phi 0.63 and mu = 0.5, phi 0.575, k_n = 1e7: gap_min 3e-3 and 3e-2
             (against 1e-2), lubrication `normal` (against `full`), St 0.01 (against 0.04).
  presets    `fast`, `balanced` and `accurate` at the three nearest points (their errors near
             jamming against the extrapolated limit, or where the inertia part has one, against
             its stiff run with damped contacts).
  inertia    mu = 10, phi 0.50 at k_n = 1e6 and 1e8 with St 0.0025 and 0.01 (against 0.04), and
             phi 0.55 with St 0.0025, averaged over strain 1-3:
             whether the frictional drift with k_n is the bounce of stiff, less damped contacts;
             and mu = 10, phi 0.50 and 0.55 at St 0.04, k_n 1e8 with a critical dashpot on every
             pair (`restitution: 0`): whether damping the normal motion alone does the same.
The limit k_n -> infinity of each quantity, per (mu, phi), is its stiffest run plus the tail its
last change implies if Q = Q_inf + A delta^p goes on (delta the mean overlap; p fitted jointly
over every (mu, phi) of the quantity with scipy, weighted by the blocked standard errors), with
an error that holds the whole tail; the overlap from which every stiffer run is within the
paper's error bar of that limit is reported, or "not reached".
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import paper_figures  # noqa: E402  (reading points and exporting them)

DATA = os.path.join(HERE, "results", "hard-sphere", "data")
RESULTS = os.path.join(HERE, "results", "hard-sphere")

# The stiffness part as it was run (at c96ee95, whose physics gives the same trajectories bit for
# bit as today's for these scenes): configs/paper-small's base.yaml before the hard-sphere limit.
BASE_FIRST = """\
accuracy: balanced
seed: 1
particles: {count: 500, diameters: [1.0, 1.4], density: 0.04}
volume_fraction: 0.55
flow: {shear_rate: 1.0}
forces:
  contact: {friction: 0.5}
  lubrication: {gap_min: 1.0e-2}
  drag: {}
integrator: {timestep: auto}
run: {strain: 7.0}
observers:
  - {type: rheology, every: {strain: 0.02}, after: {strain: 1.0}}
  - {type: coordination, every: {strain: 0.02}, after: {strain: 1.0}}
  - {type: force_distribution, every: {strain: 0.1}, after: {strain: 1.0}, bins: 60, theta_max: 6.0}
  - {type: force_distribution, name: force_distribution_contact, normal_force: contact, every: {strain: 0.1},
     after: {strain: 1.0}, bins: 60, theta_max: 6.0}
  - {type: mobilization, every: {strain: 0.1}, after: {strain: 1.0}}
"""
# The other parts: the same scene with the observers of configs/paper-small today (Z within
# h_min, Z without frictional rattlers, P(theta) normalised by the run and over the pairs within
# h_min).
BASE = BASE_FIRST.replace(
    "  - {type: mobilization",
    "  - {type: coordination, name: coordination_frictional, rattler_threshold: 2, every: {strain: 0.02},\n"
    "     after: {strain: 1.0}}\n"
    "  - {type: force_distribution, name: force_distribution_within_gap_min, pairs: within_gap_min,\n"
    "     every: {strain: 0.1}, after: {strain: 1.0}, bins: 60, theta_max: 6.0, run_normalised: true}\n"
    "  - {type: mobilization").replace(
    "bins: 60, theta_max: 6.0}\n  - {type: force_distribution, name: force_distribution_contact",
    "bins: 60, theta_max: 6.0, run_normalised: true}\n  - {type: force_distribution, name: force_distribution_contact")

# The scenes' particle density, i.e. their Stokes number at gdot = eta_f = d_s = 1, where a point
# does not set its own.
BASE_DENSITY = float(yaml.safe_load(BASE)["particles"]["density"])
NEAREST = [(1e-4, 0.63), (0.5, 0.575), (10.0, 0.55)]
PARTS = {
    "stiffness": [
        {"forces.contact.friction": [1.0e-4], "volume_fraction": [0.64, 0.63, 0.58],
         "forces.contact.stiffness": [1.0e5, 1.0e6, 1.0e7, 1.0e8]},
        {"forces.contact.friction": [0.5], "volume_fraction": [0.58, 0.575, 0.54],
         "forces.contact.stiffness": [1.0e5, 1.0e6, 1.0e7, 1.0e8]},
        {"forces.contact.friction": [10.0], "volume_fraction": [0.55, 0.50],
         "forces.contact.stiffness": [1.0e5, 1.0e6, 1.0e7, 1.0e8]},
    ],
    # At k_n = 1e8 the step is the contact's, t_c/10 (safety 5): whether that resolves the
    # contacts (safety 2: t_c/25).
    "step": [
        {"forces.contact.friction": [mu], "volume_fraction": [phi], "forces.contact.stiffness": [1.0e8],
         "integrator.safety": [2.0]} for mu, phi in NEAREST
    ],
    # A critical dashpot on every pair (restitution 0), which keeps the contacts as overdamped at
    # every k_n as the lubrication alone keeps them at k_n <= 1e6: whether the bounce of stiff
    # undamped contacts matters. Run at 1e6 and 1e7 (thicket e95b08f, whose step rule took the
    # dashpot and the lubrication one by one: the 1e6 run chattered, docs/physics.md "Time step").
    "damped": [
        {"forces.contact.friction": [1.0e-4], "volume_fraction": [0.63], "forces.contact.restitution": [0.0],
         "forces.contact.stiffness": [1.0e6, 1.0e7]},
    ],
    # The model's other knobs at k_n = 1e7 (against the stiffness part's run there): gap_min, the
    # lubrication model and the Stokes number.
    "knobs": [
        {"forces.contact.friction": [mu], "volume_fraction": [phi], "forces.contact.stiffness": [1.0e7], **knob}
        for mu, phi in NEAREST[:2]
        for knob in ({"forces.lubrication.gap_min": [3.0e-3, 3.0e-2]}, {"forces.lubrication.model": ["normal"]},
                     {"particles.density": [0.01]})
    ],
    # Whether the frictional drift with k_n is inertial: at fixed St the lubrication in overlap
    # (a fixed dashpot) damps a stiffer contact less (damping ratio 3.8 ... 0.12 for k_n 1e5 ...
    # 1e8 at St 0.04, docs/physics.md), so stiff contacts bounce. At mu = 10, phi 0.50 (mid,
    # where eta_s falls by 37% and Z by 0.9 from 1e6 to 1e8 at St 0.04) the same two stiffnesses at
    # St 0.0025 and 0.01 (a 4x and 2x higher damping ratio): if the drift is inertial it shrinks.
    # Averaged over strain 2 (1-3), not 6: the St 0.04 drift is 10 standard errors of that.
    # Appended after the mid point had answered (the drift shrinks 6x at St 0.0025): the same at
    # phi 0.55, 0.02 below phi_J, where eta_s fell 5x from 1e6 to 1e8 at St 0.04.
    "inertia": [
        {"forces.contact.friction": [10.0], "volume_fraction": [0.50], "particles.density": [density],
         "forces.contact.stiffness": [1.0e6, 1.0e8], "run.strain": [3.0]}
        for density in (0.0025, 0.01)
    ] + [
        {"forces.contact.friction": [10.0], "volume_fraction": [0.55], "particles.density": [0.0025],
         "forces.contact.stiffness": [1.0e6, 1.0e8], "run.strain": [3.0]}
    ] + [
        # Appended after St 0.0025 had answered: whether a critical dashpot on every pair
        # (restitution 0) at St 0.04 gives the same damped limit as lowering St 16x, at a
        # fraction of the steps (the dashpot's rate enters the step like the lubrication's).
        # Run with thicket f8219cd (the step rule that sums the two damping rates).
        {"forces.contact.friction": [10.0], "volume_fraction": [0.50, 0.55], "forces.contact.restitution": [0.0],
         "forces.contact.stiffness": [1.0e8], "run.strain": [3.0]}
    ],
    # The presets as a user gets them (stiffness auto at their target overlaps, no dashpot) at the
    # nearest points, against the limit of the stiffness part.
    "presets": [
        {"forces.contact.friction": [mu], "volume_fraction": [phi], "accuracy": ["fast", "balanced", "accurate"]}
        for mu, phi in NEAREST
    ],
}
# The paper's error bars, as far as it gives them or its goals imply them (issue: phi_J +- 0.005
# needs eta_s to ~5% near jamming; Z_J +- 0.1; Table 1 within 10%, c within 2x).
TOLERANCES = {"eta_s": ("relative", 0.05), "Z": ("absolute", 0.05), "Z_without_rattlers": ("absolute", 0.05),
              "theta_mean": ("relative", 0.03), "theta_second_moment": ("relative", 0.03),
              "a": ("relative", 0.10), "b": ("relative", 0.10), "c": ("factor", 2.0), "beta": ("relative", 0.10)}


def workdir_of(args):
    return os.path.abspath(args.workdir or os.path.join(HERE, "hard-sphere-work"))


def run(args):
    work = workdir_of(args)
    os.makedirs(work, exist_ok=True)
    for name, text in [("base-first.yaml", BASE_FIRST), ("base.yaml", BASE)]:
        with open(os.path.join(work, name), "w") as f:
            f.write(text)
    status = 0
    for part in args.part.split(","):
        sweep = os.path.join(work, f"{part}.yaml")
        base = "base-first.yaml" if part == "stiffness" else "base.yaml"
        with open(sweep, "w") as f:
            yaml.safe_dump({"base": base, "output": part, "grid": PARTS[part]}, f, sort_keys=False)
        print(f"$ {args.thicket} sweep {sweep} --jobs {args.jobs}", flush=True)
        status = max(status, subprocess.run([args.thicket, "sweep", sweep, "--jobs", str(args.jobs)]).returncode)
    return status


def export(args):
    work = workdir_of(args)
    problems = paper_figures.Problems()
    for part in PARTS:
        index = os.path.join(work, part, "index.yaml")
        if not os.path.isfile(index):
            continue
        paper_figures.export_data(paper_figures.read_sweeps([index], problems), os.path.join(DATA, part))
    return 0


# ---------------------------------------------------------------------------------------------

def read_data():
    rows = []
    problems = paper_figures.Problems()
    for part in PARTS:
        index = os.path.join(DATA, part, "index.yaml")
        if not os.path.isfile(index):
            continue
        with open(index) as f:
            listing = yaml.safe_load(f)
        for p in paper_figures.read_sweeps([index], problems):
            s = p["entry"]["set"] or {}
            with open(os.path.join(DATA, part, p["entry"]["summary"])) as f:
                summary = yaml.safe_load(f)
            p["part"] = part
            p["knob"] = ", ".join(f"{k.split('.')[-1]} {v:g}" if isinstance(v, float) else f"{k.split('.')[-1]} {v}"
                                  for k, v in s.items()
                                  if k not in ("forces.contact.friction", "volume_fraction", "forces.contact.stiffness"))
            p["stiffness"] = float(s.get("forces.contact.stiffness", p["stiffness"]))
            p["density"] = float(s.get("particles.density", BASE_DENSITY))
            p["Z_without_rattlers"], p["Z_without_rattlers_err"] = paper_figures.summary_figure(
                summary, "coordination.Z_without_rattlers")
            # Absent from the stiffness part's summaries (it was run before the observer had it): nan.
            p["Z_within_gap_min"], p["Z_within_gap_min_err"] = paper_figures.summary_figure(
                summary, "coordination.Z_within_gap_min")
            p["theta_second_moment"], p["theta_second_moment_err"] = paper_figures.summary_figure(
                summary, "force_distribution.theta_second_moment")
            p["wall_seconds"] = float(summary["run"]["wall_seconds"])
            p["contact_damping"] = contact_damping(summary)
            # <theta> of the mean histogram (linear bins) by the midpoint rule, over the in-range
            # contacts: 1 per snapshot by definition over all contacts, so what it measures is
            # how much of P(theta) lies beyond theta_max or below 0 and the bin width.
            d = p["distributions"]["total"]
            width = float(d["theta"][1] - d["theta"][0])
            mass = np.sum(d["pdf"]) * width
            p["theta_mean"] = float(np.sum(d["theta"] * d["pdf"]) * width / mass)
            p["theta_mean_err"] = float(np.sqrt(np.sum((d["theta"] * d["pdf_std"]) ** 2)) * width / mass /
                                        math.sqrt(max(d["snapshots"], 1)))
            rows.append(p)
        del listing
    return rows


def eq3_fit(point, which="total"):
    """a, b, c, beta of Eq. 3 (kept a dip, 0 <= b <= 1), weighted by the standard error of the
    mean per bin, with scipy (the script needs no thicket binary)."""
    from scipy.optimize import curve_fit
    d = point["distributions"][which]
    err = d["pdf_std"] / math.sqrt(max(d["snapshots"], 1))
    keep = (d["pdf"] > 0) & (err > 0)
    try:
        values, covariance = curve_fit(paper_figures.eq3, d["theta"][keep], d["pdf"][keep], sigma=err[keep],
                                       absolute_sigma=True, p0=[1.5, 0.6, 3.0, 1.2],
                                       bounds=([0, 0, 0, 0], [20, 1, 200, 10]), maxfev=20000)
        return {k: (float(v), float(math.sqrt(covariance[i, i]))) for i, (k, v) in enumerate(zip("a b c beta".split(), values))}
    except (RuntimeError, ValueError):
        return {k: (math.nan, math.nan) for k in "a b c beta".split()}


def joint_exponent(series):
    """The exponent p of Q_g(delta) = Q_inf,g + A_g (delta/1e-4)^p fitted over every group g of
    one quantity at once (a group's four or five stiffnesses cannot fix three parameters alone),
    weighted by the standard errors; nan without a group of 3 runs. Only p is used: the limits
    come from limit_from_stiffest."""
    from scipy.optimize import least_squares
    groups = [g for g, rows in series.items() if len(rows) >= 3]
    if not groups:
        return math.nan
    data = [np.asarray(series[g], dtype=float) for g in groups]

    def residuals(x):
        p = x[-1]
        out = []
        for k, d in enumerate(data):
            q_inf, a = x[2 * k], x[2 * k + 1]
            err = np.where(d[:, 2] > 0, d[:, 2], np.nanmax(d[:, 2]))
            out.append((q_inf + a * (d[:, 0] / 1e-4) ** p - d[:, 1]) / err)
        return np.concatenate(out)

    start = []
    for d in data:
        start += [d[np.argmin(d[:, 0]), 1], d[np.argmax(d[:, 0]), 1] - d[np.argmin(d[:, 0]), 1]]
    best = None
    for p0 in (0.3, 0.6, 1.0):  # the least-squares surface is not convex in p
        fit = least_squares(residuals, np.array(start + [p0]), bounds=(
            [-np.inf] * len(start) + [0.05], [np.inf] * len(start) + [2.0]))
        if best is None or fit.cost < best.cost:
            best = fit
    return float(best.x[-1])


def tolerance_of(quantity, value):
    kind, tolerance = TOLERANCES[quantity]
    return {"relative": tolerance * abs(value), "absolute": tolerance, "factor": abs(value) * (tolerance - 1.0)}[kind]


def limit_from_stiffest(series, p):
    """The limit k_n -> inf from the two stiffest runs of one (mu, phi): the stiffest value plus
    the tail the last change implies if Q = Q_inf + A delta^p continues, i.e. Q_last + D g with
    D = Q_last - Q_prev and g = r^p / (1 - r^p), r the ratio of their overlaps. Its error holds the
    statistical one and the whole tail (the power law is an assumption). The joint fit's own Q_inf
    is not used: over four stiffnesses of which the softest are far from the limit it extrapolates
    a non-monotonic or noisy series to absurd values. A change within twice its standard error is
    taken as noise (no tail).
    -> (limit, error, tail) or None when fewer than two runs."""
    if len(series) < 2 or not p == p:
        return None
    ordered = sorted(series, key=lambda row: -row[0])  # largest overlap (softest) first
    (d_prev, q_prev, e_prev), (d_last, q_last, e_last) = ordered[-2], ordered[-1]
    change = q_last - q_prev
    if abs(change) <= 2.0 * math.hypot(e_last, e_prev):
        # A change within twice its standard error is no evidence of a trend: the stiffest value,
        # with the change as a bound on what is left.
        return q_last, math.hypot(e_last, change), 0.0
    r = d_last / d_prev
    g = r ** p / (1.0 - r ** p) if 0 < r < 1 else 0.0
    tail = change * g
    statistical = math.hypot(e_last * (1 + g), e_prev * g)
    return q_last + tail, math.hypot(statistical, tail), tail


def within_overlap(series, limit, quantity):
    """The largest measured mean overlap from which every stiffer run is within the quantity's
    tolerance of the limit (point values), and the limit's own error is within it too; None when
    not even the stiffest run is (the limit is not reached at the stiffest k_n measured)."""
    value, error, _ = limit
    allowed = tolerance_of(quantity, value)
    if error > allowed:
        return None
    best = None
    for delta, q, _ in sorted(series, key=lambda row: row[0]):  # stiffest first
        if abs(q - value) > allowed:
            break
        best = delta
    return best


def analyse(args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    output = os.path.abspath(args.output or RESULTS)
    os.makedirs(output, exist_ok=True)
    rows = read_data()
    if not rows:
        raise SystemExit(f"hard_sphere_limit: no data in {DATA} (run, then export)")
    for p in rows:
        p.update({k: v for k, v in eq3_fit(p).items()})
    quantities = ["eta_s", "Z", "Z_without_rattlers", "Z_within_gap_min", "theta_mean", "theta_second_moment",
                  "a", "b", "c", "beta"]
    with_errors = ("eta_s", "Z", "Z_without_rattlers", "Z_within_gap_min", "theta_mean", "theta_second_moment")
    groups = {}
    for p in rows:
        if p["part"] in ("stiffness", "damped"):
            groups.setdefault((p["part"], p["mu"], p["phi"]), []).append(p)
    report = {"groups": [], "knobs": []}
    lines = ["# The hard-sphere limit near jamming (bench/accuracy/hard_sphere_limit.py)", "",
             f"{len(rows)} runs of 500 spheres (configs/paper-small's scene with a fixed k_n), averaged over "
             "strain 1-7. Per (mu, phi): each quantity against k_n with the mean overlap delta (of d_s) it "
             "gave; the limit k_n -> inf as the stiffest run plus the tail its last change implies if "
             "Q = Q_inf + A delta^p goes on (p fitted jointly over every (mu, phi) of the quantity), with an "
             "error holding that whole tail; and the mean overlap from which every stiffer run is within the "
             "paper's error bar of the limit (eta_s 5%, Z 0.05, <theta>, <theta^2> 3%, a, b, beta 10%, c 2x; "
             "'not reached' when the limit's own error is larger). Z_within_gap_min: pairs closer than "
             "h_min (touching or in the regularised gap), measured in the damped part only. a, b, c, beta: "
             "Eq. 3 fitted to P(theta) weighted by the standard error per bin.", ""]
    def series_of(q, points):
        values = []
        for p in points:
            v = p[q]
            value, err = (v if isinstance(v, tuple) else (v, p.get(q + "_err", math.nan)))
            if value == value and not (q == "Z_without_rattlers" and value == 0.0):  # 0: nothing left
                values.append((p["mean_overlap"], value, err if err == err else 0.0))
        return values

    exponents = {}
    for q in quantities:
        exponents[q] = joint_exponent({g: series_of(q, points) for g, points in groups.items()})
    lines += ["The exponent p of each quantity, fitted jointly over every (mu, phi): " +
              ", ".join(f"{q} {exponents[q]:.2f}" for q in quantities) + ".", ""]
    for (part, mu, phi), points in sorted(groups.items()):
        points.sort(key=lambda p: p["stiffness"])
        contacts = "without a dashpot" if part == "stiffness" else "with a critical dashpot (restitution 0)"
        lines += [f"## mu = {mu:g}, phi = {phi:g}, {contacts}", "",
                  "| k_n | mean / max overlap | " + " | ".join(quantities) + " | wall s |",
                  "|---" * (len(quantities) + 3) + "|"]
        for p in points:
            cells = [paper_figures.fmt((p[q], p.get(q + "_err", math.nan)), 4) if q in with_errors
                     else paper_figures.fmt(p[q], 3) for q in quantities]
            lines.append(f"| {p['stiffness']:.0e} | {p['mean_overlap']:.2g} / {p['max_overlap']:.2g} | " +
                         " | ".join(cells) + f" | {p['wall_seconds']:.0f} |")
        group = {"part": part, "mu": mu, "phi": phi, "runs": [{k: p[k] for k in ["stiffness", "mean_overlap", "max_overlap", "wall_seconds"]
                                                 + quantities} for p in points], "limits": {}}
        limit_cells, within_cells = [], []
        for q in quantities:
            series = series_of(q, points)
            # The damped part is a comparison at two stiffnesses, not a ladder.
            limit = limit_from_stiffest(series, exponents[q]) if part == "stiffness" else None
            if limit:
                overlap = within_overlap(series, limit, q)
                group["limits"][q] = {"limit": limit[0], "limit_err": limit[1], "tail": limit[2], "p": exponents[q],
                                      "within_tolerance_below_overlap": overlap}
                limit_cells.append(paper_figures.fmt((limit[0], limit[1]), 4))
                within_cells.append("not reached" if overlap is None else f"{overlap:.1g}")
            else:
                limit_cells.append("-")
                within_cells.append("-")
        if part == "stiffness":
            lines.append("| limit k_n -> inf | | " + " | ".join(limit_cells) + " | |")
            lines.append("| within the paper's error bar below a mean overlap of | | " + " | ".join(within_cells) + " | |")
        else:
            lines += ["", "Run by thicket e95b08f, whose step rule took the dashpot and the lubrication one by one: "
                      "at k_n = 1e6 the step (2.1e-5) let the pairs in overlap chatter (<theta^2> 57, Z 4.2). "
                      "With their damping rates summed (docs/physics.md, \"Time step\") the same scene gives "
                      "<theta^2> 1.59 and Z 5.31 over strain 1-2 (the work folder's base.yaml, `--set` friction 1e-4, "
                      "volume_fraction 0.63, restitution 0, stiffness 1e6, run.strain 2), as at a 2.5x smaller "
                      "step (safety 2: 1.62, 5.28)."]
        lines.append("")
        report["groups"].append(group)
        fig, axes = plt.subplots(1, 3, figsize=(11, 3.3))
        for ax, q in zip(axes, ["eta_s", "Z", "theta_second_moment"]):
            x = [p["mean_overlap"] for p in points]
            y = [p[q] for p in points]
            e = [p.get(q + "_err", 0.0) for p in points]
            ax.errorbar(x, y, yerr=e, fmt="o")
            if q in group["limits"]:
                limit = group["limits"][q]
                ax.axhspan(limit["limit"] - limit["limit_err"], limit["limit"] + limit["limit_err"], color="grey",
                           alpha=0.25, lw=0, label="limit k_n -> inf")
                ax.axhline(limit["limit"], ls=":", color="grey")
            ax.set(xscale="log", xlabel="mean overlap / d_s", ylabel=q)
        fig.suptitle(f"mu = {mu:g}, phi = {phi:g}, {contacts}: against the contact stiffness")
        fig.tight_layout()
        fig.savefig(os.path.join(output, f"hard-sphere-{part}-mu{mu:g}-phi{phi:g}.png"), dpi=120)
        plt.close(fig)
    report["exponents"] = exponents
    steps = [p for p in rows if p["part"] == "step"]
    if steps:
        lines += ["## The step at k_n = 1e8: t_c/25 (safety 2) against t_c/10 (safety 5)", "",
                  "| mu | phi | safety | eta_s | Z | <theta^2> | beta | wall s |", "|---" * 8 + "|"]
        reference = {(p["mu"], p["phi"]): p for p in rows if p["part"] == "stiffness" and p["stiffness"] == 1e8}
        report["step"] = []
        for p in sorted(steps, key=lambda p: p["mu"]):
            for safety, q in [(5, reference.get((p["mu"], p["phi"]))), (2, p)]:
                if q is None:
                    continue
                lines.append(f"| {q['mu']:g} | {q['phi']:g} | {safety} | {paper_figures.fmt((q['eta_s'], q['eta_s_err']))} | "
                             f"{paper_figures.fmt((q['Z'], q['Z_err']), 4)} | "
                             f"{paper_figures.fmt((q['theta_second_moment'], q['theta_second_moment_err']), 4)} | "
                             f"{paper_figures.fmt(q['beta'])} | {q['wall_seconds']:.0f} |")
                report["step"].append({"mu": q["mu"], "phi": q["phi"], "safety": safety, "eta_s": (q["eta_s"], q["eta_s_err"]),
                                       "Z": (q["Z"], q["Z_err"]), "wall_seconds": q["wall_seconds"]})
        lines.append("")
    knobs = [p for p in rows if p["part"] == "knobs"]
    if knobs:
        lines += ["## Other knobs at k_n = 1e7", "", "| mu | phi | knob | eta_s | Z | <theta^2> | b | c | beta | wall s |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        reference = {(p["mu"], p["phi"]): p for p in rows if p["part"] == "stiffness" and p["stiffness"] == 1e7}
        shown = set()
        for p in sorted(knobs, key=lambda p: (p["mu"], p["knob"])):
            first = (p["mu"], p["phi"]) not in shown
            shown.add((p["mu"], p["phi"]))
            for label, q in [("reference (gap_min 0.01, full, St 0.04)", reference.get((p["mu"], p["phi"])) if first else None),
                             (p["knob"], p)]:
                if q is None:
                    continue
                lines.append(f"| {q['mu']:g} | {q['phi']:g} | {label} | {paper_figures.fmt((q['eta_s'], q['eta_s_err']))} | "
                             f"{paper_figures.fmt((q['Z'], q['Z_err']), 4)} | "
                             f"{paper_figures.fmt((q['theta_second_moment'], q['theta_second_moment_err']), 4)} | "
                             f"{paper_figures.fmt(q['b'])} | {paper_figures.fmt(q['c'])} | {paper_figures.fmt(q['beta'])} | "
                             f"{q['wall_seconds']:.0f} |")
            report["knobs"].append({k: p[k] for k in ["mu", "phi", "knob", "eta_s", "Z", "theta_second_moment", "b", "c",
                                                      "beta", "wall_seconds"]})
    inertia = [p for p in rows if p["part"] == "inertia"]
    if inertia:
        lines += inertia_table(rows, inertia, report)
    presets = [p for p in rows if p["part"] == "presets"]
    if presets:
        limits = {(g["mu"], g["phi"]): g["limits"] for g in report["groups"] if g["part"] == "stiffness"}
        # Where the inertia part has a stiff run with damped contacts (its lowest St at k_n 1e8), that
        # run is the reference: the St 0.04 ladder's frictional drift is the bounce of its contacts,
        # and its extrapolated "limit" is no limit.
        damped = {}
        for p in rows:
            if p["part"] == "inertia" and p["stiffness"] == 1e8:
                if (p["mu"], p["phi"]) not in damped or p["density"] < damped[(p["mu"], p["phi"])][0]:
                    damped[(p["mu"], p["phi"])] = (p["density"], p)
        notes = []
        for key in sorted({(p["mu"], p["phi"]) for p in presets} & set(damped)):
            density, p = damped[key]
            limits[key] = {q: {"limit": p[q], "limit_err": p.get(q + "_err", 0.0)} for q in ("eta_s", "Z", "theta_second_moment")}
            notes.append(f"At mu = {key[0]:g}, phi = {key[1]:g} the reference is the inertia part's run at St {density:g}, "
                         "k_n 1e8 (contacts damped), not the St 0.04 ladder's extrapolation.")
        lines += ["## The presets near jamming, against the limit of the stiffness part", "",
                  "Each preset as a user gets it (stiffness auto at its target overlap, no dashpot); the error "
                  "is against the limit above with the combined error of the run and the limit. " + " ".join(notes), "",
                  "| mu | phi | preset | k_n held | mean overlap | eta_s | error | Z | error | <theta^2> | error | "
                  "beta | wall s |", "|---" * 13 + "|"]
        order = {"fast": 0, "balanced": 1, "accurate": 2}
        report["presets"] = []
        for p in sorted(presets, key=lambda p: (p["mu"], order.get(p["entry"]["set"].get("accuracy"), 9))):
            name = p["entry"]["set"].get("accuracy")
            limit = limits.get((p["mu"], p["phi"]), {})
            cells, record = [], {"mu": p["mu"], "phi": p["phi"], "preset": name, "stiffness": p["stiffness"],
                                 "wall_seconds": p["wall_seconds"]}
            for q in ("eta_s", "Z", "theta_second_moment"):
                value, err = p[q], p.get(q + "_err", math.nan)
                cells.append(paper_figures.fmt((value, err), 4))
                if q in limit:
                    difference = value - limit[q]["limit"]
                    combined = math.hypot(err, limit[q]["limit_err"])
                    relative = q != "Z"
                    scale = abs(limit[q]["limit"]) / 100.0 if relative else 1.0
                    cells.append(f"{difference / scale:+.3g} ± {combined / scale:.2g}{'%' if relative else ''}")
                    record[q + "_error"] = (difference, combined)
                else:
                    cells.append("-")
                record[q] = (value, err)
            lines.append(f"| {p['mu']:g} | {p['phi']:g} | {name} | {p['stiffness']:.3g} | {p['mean_overlap']:.2g} | " +
                         " | ".join(cells) + f" | {paper_figures.fmt(p['beta'])} | {p['wall_seconds']:.0f} |")
            report["presets"].append(record)
        lines.append("")
    with open(os.path.join(output, "hard-sphere.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(output, "hard-sphere.json"), "w") as f:
        json.dump(report, f, indent=1, default=float)
    print(os.path.join(output, "hard-sphere.md"))
    return 0


def contact_damping(summary):
    """The damping ratio zeta of two small spheres in overlap by the lubrication at h_min, and the
    restitution it gives: S(h_min)/(2 sqrt(m_eff k_n)) = t_c/(2 pi tau_v) from the run's own facts
    (docs/physics.md, "Normal force"); nan where the run has no lubrication."""
    physics = summary.get("physics", {})
    try:
        t_c = float(str(physics["contact_time"]).split()[0])
        tau_v = float(str(physics["lubrication_time"]).split()[0])
    except (KeyError, ValueError):
        return math.nan, math.nan
    zeta = t_c / (2.0 * math.pi * tau_v)
    restitution = math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta * zeta)) if zeta < 1.0 else 0.0
    return zeta, restitution


def inertia_table(rows, inertia, report):
    """The inertia part beside the stiffness part's St 0.04 runs of the same (mu, phi): per Stokes
    number, each quantity at k_n 1e6 and 1e8 and its change between them."""
    lines = ["## Inertia: the change from k_n 1e6 to 1e8 against the Stokes number", "",
             "St = rho gdot d_s^2/eta_f (particles.density here). zeta: the damping ratio of two small spheres "
             "in overlap by the lubrication at h_min, S(h_min)/(2 sqrt(m_eff k_n)) = t_c/(2 pi tau_v) from the "
             "run's facts, and e the restitution it gives. St 0.04: the stiffness part's runs (averaged over "
             "strain 1-7, made before the observer had Z_within_gap_min); the others over strain 1-3. The "
             "change is 1e8 against 1e6 with the combined error.", "",
             "| mu | phi | St | k_n | zeta, e | mean overlap | eta_s | Z | Z_within_gap_min | <theta^2> | wall s |",
             "|---" * 11 + "|"]
    report["inertia"] = []
    for mu, phi in sorted({(p["mu"], p["phi"]) for p in inertia}):
        by_st = {}
        for p in rows:
            if (p["mu"] == mu and p["phi"] == phi and p["stiffness"] in (1e6, 1e8) and p["part"] in ("inertia", "stiffness")
                    and not has_dashpot(p)):
                by_st.setdefault(p["density"], {})[p["stiffness"]] = p
        for density in sorted(by_st):
            runs = by_st[density]
            for k in sorted(runs):
                q = runs[k]
                zeta, restitution = q["contact_damping"]
                lines.append(f"| {mu:g} | {phi:g} | {density:g} | {k:.0e} | {zeta:.2f}, {restitution:.2f} | "
                             f"{q['mean_overlap']:.2g} | {paper_figures.fmt((q['eta_s'], q['eta_s_err']))} | "
                             f"{paper_figures.fmt((q['Z'], q['Z_err']), 4)} | "
                             f"{paper_figures.fmt((q['Z_within_gap_min'], q['Z_within_gap_min_err']), 4)} | "
                             f"{paper_figures.fmt((q['theta_second_moment'], q['theta_second_moment_err']), 4)} | "
                             f"{q['wall_seconds']:.0f} |")
            record = {"mu": mu, "phi": phi, "St": density,
                      "runs": {f"{k:.0e}": {"eta_s": (q["eta_s"], q["eta_s_err"]), "Z": (q["Z"], q["Z_err"]),
                                            "mean_overlap": q["mean_overlap"], "damping_ratio": q["contact_damping"][0]}
                               for k, q in runs.items()}}
            if len(runs) == 2:
                soft, stiff = runs[1e6], runs[1e8]
                ratio = stiff["eta_s"] / soft["eta_s"]
                change_err = ratio * math.hypot(stiff["eta_s_err"] / stiff["eta_s"], soft["eta_s_err"] / soft["eta_s"])
                dz, dz_err = stiff["Z"] - soft["Z"], math.hypot(stiff["Z_err"], soft["Z_err"])
                lines.append(f"| {mu:g} | {phi:g} | {density:g} | change | | | {100 * (ratio - 1):+.3g} ± "
                             f"{100 * change_err:.2g}% | {dz:+.3f} ± {dz_err:.3f} | | | |")
                record["eta_s_change"] = (ratio - 1.0, change_err)
                record["Z_change"] = (dz, dz_err)
            report["inertia"].append(record)
    lines += dashpot_table(rows, inertia, report)
    return lines + [""]


def has_dashpot(point):
    return "forces.contact.restitution" in (point["entry"]["set"] or {})


def dashpot_table(rows, inertia, report):
    """A critical dashpot on every pair (restitution 0) at St 0.04 beside the undamped runs at
    St 0.04 and at the lowest St, all at k_n 1e8: whether damping the normal motion alone gives
    the low-St limit."""
    dashpot = [p for p in inertia if has_dashpot(p)]
    if not dashpot:
        return []
    lines = ["", "### A critical contact dashpot instead of a lower St (k_n 1e8)", "",
             "restitution 0: gamma_n = 2 sqrt(m_eff k_n) on every pair, on top of the lubrication in overlap, "
             "at St 0.04; against the undamped runs at St 0.04 and at St 0.0025 (the inertia part above). "
             "The change is against the St 0.0025 run, with the combined error.", "",
             "| mu | phi | run | eta_s | change | Z | Z_within_gap_min | <theta^2> | steps | wall s |",
             "|---" * 10 + "|"]
    report["dashpot"] = []
    for q in sorted(dashpot, key=lambda p: (p["mu"], p["phi"])):
        mu, phi = q["mu"], q["phi"]
        same = [p for p in rows if p["mu"] == mu and p["phi"] == phi and p["stiffness"] == 1e8 and not has_dashpot(p)
                and p["part"] in ("inertia", "stiffness")]
        reference = min(same, key=lambda p: p["density"], default=None)
        undamped = [p for p in same if p["density"] == q["density"]]
        record = {"mu": mu, "phi": phi, "eta_s": (q["eta_s"], q["eta_s_err"]), "Z": (q["Z"], q["Z_err"])}
        for label, p in ([("St 0.04, undamped", undamped[0])] if undamped else []) + \
                [("St 0.04, restitution 0", q)] + ([(f"St {reference['density']:g}, undamped", reference)] if reference else []):
            change = ""
            if reference is not None and p is not reference:
                ratio = p["eta_s"] / reference["eta_s"]
                err = ratio * math.hypot(p["eta_s_err"] / p["eta_s"], reference["eta_s_err"] / reference["eta_s"])
                change = f"{100 * (ratio - 1):+.3g} ± {100 * err:.2g}%"
                if p is q:
                    record["eta_s_change_against_low_St"] = (ratio - 1.0, err)
            lines.append(f"| {mu:g} | {phi:g} | {label} | {paper_figures.fmt((p['eta_s'], p['eta_s_err']))} | {change} | "
                         f"{paper_figures.fmt((p['Z'], p['Z_err']), 4)} | "
                         f"{paper_figures.fmt((p['Z_within_gap_min'], p['Z_within_gap_min_err']), 4)} | "
                         f"{paper_figures.fmt((p['theta_second_moment'], p['theta_second_moment_err']), 4)} | "
                         f"{p['steps']:.3g} | {p['wall_seconds']:.0f} |")
        report["dashpot"].append(record)
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("command", choices=["run", "export", "analyse"])
    parser.add_argument("--part", default="stiffness,step,damped,knobs,presets,inertia")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--workdir")
    parser.add_argument("--output", help="analyse: where the tables and figures go (default: results/hard-sphere/, "
                                         "beside the data)")
    parser.add_argument("--thicket", default=shutil.which("thicket") or os.path.join(ROOT, "build/release/bin/thicket"))
    args = parser.parse_args()
    return {"run": run, "export": export, "analyse": analyse}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
