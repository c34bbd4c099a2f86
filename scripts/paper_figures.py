#!/usr/bin/python3
"""Figs. 1a, 1b, 2 (with inset), 3, 4a-c and Table 1 of the seed paper from sweep outputs.

  /usr/bin/python3 scripts/paper_figures.py SWEEP_INDEX [SWEEP_INDEX ...] [-o FOLDER] [--thicket BIN]
                                           [--instead SWEEP_INDEX ...] [--export DATA_FOLDER]

SWEEP_INDEX is the index.yaml of a `thicket sweep` (e.g. configs/paper-small/results/index.yaml).
Only the sweep's outputs are read: each complete point's HDF5 file (its resolved /scene says what
the point is: friction, volume fraction, critical load, shear rate, fluid viscosity, diameters)
and its summary (means and blocked standard errors). Points without a critical load make the
friction series (Figs. 1-3, 4a); points with one make the CLM scan (Figs. 4b, c).

With --export the points are also written as data that outlives the HDF5 files (each point's
summary and a JSON file of its P(theta) means; DATA_FOLDER/index.yaml lists them), and
DATA_FOLDER/index.yaml is itself an index this script reads: docs/reproduction/data/ holds the
committed sets. Points the stiffness rule found jammed are left out of the fits and named.
With --instead the points of those indexes take the place of the points of the same friction,
volume fraction and critical load (e.g. the near-jamming points rerun at a lower Stokes number,
configs/paper-small/low-stokes.yaml); the tables name them.

Every fit is made by `thicket fit` (the project's C++ fits, docs/fits.md), on CSV files this
script writes into FOLDER/fits/; a fit that fails is reported in the tables, not hidden.

  Fig. 1a  eta_s(phi) per mu with Eq. 1 fits (p = -2)            -> phi_J(mu), alpha(mu)
  Fig. 1b  Z(phi) per mu, the lines used to extrapolate Z_J      -> Z_J(mu) for mu <= 0.75
  Fig. 2   phi_J(mu), Z_J(mu); inset Z_J against phi_J with Eq. 2 -> q
  Fig. 3   Z_J - Z against phi_J - phi, log-log, with power laws   -> n (two regimes; also
           with Z counted within h_min, in the tables)
  Fig. 4a  P(theta) of the point nearest jamming per mu, Eq. 3 fits -> Table 1
  Fig. 4b  P(theta) in the CLM scan at phi = 0.54 at each stress, with the low- and high-mu fits
  Fig. 4c  frictional fraction f(sigma/sigma*) per phi, with Eq. 4 from both fits -> alpha
  Fig. S6  P(theta) of the total normal force and of the contact force alone, when the scene has
           a second force_distribution observer with normal_force: contact (configs/paper*)
Writes FOLDER/fig1a.png ... fig4c.png (and figS6.png), FOLDER/table1.md (Table 1), FOLDER/measurements.md (our
phi_J, Z_J, q, n, Table 1 and alpha beside the paper's) and FOLDER/measurements.json.
FOLDER defaults to figures/ beside the (first) index. Exit 0 when everything was drawn, 1 for
bad input (no index, no complete point), 2 when some figure or fit could not be made (the
message says which; the rest is still written).
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

# The seed paper's numbers (force-chains-paper.tex), for the comparison tables.
PAPER = {
    "phi_J_low_mu": 0.65, "phi_J_high_mu": 0.57, "q": 1.676, "n_low": 0.96, "n_high": 0.32,
    "alpha_clm": 1.85,
    "table1": {"mu = 1e-4": (1.12, 0.54, 33.0, 1.0), "mu -> infinity": (1.12, 0.0, None, 1.0),
               "amorphous smooth spheres (Blair et al. 2001)": (1.5, 0.59, 3.1, 1.21)},
}
Z_J_WINDOW = 0.011        # the paper's extrapolation window phi_J - phi <= 0.011
Z_J_MAX_MU = 0.75         # the paper does not extrapolate Z_J above mu = 0.75
NEAR_FIT_WINDOW = 0.05     # Eq. 1 again over the points this close to the phi_J of the fit over all
DEFICIT_CROSSOVER = 0.06  # Fig. 3: n ~ 1 below delta phi ~ 0.06, n ~ 0.3 above
LOW_MU_MAX = 0.06         # Fig. 3's two friction groups: low mu up to this, high mu above


class Problems:
    """What could not be made; the script goes on and exits 2 at the end if there is any."""

    def __init__(self):
        self.items = []

    def add(self, what):
        self.items.append(what)
        print(f"paper_figures: {what}", file=sys.stderr)


# ---------------------------------------------------------------------------------------------
# Reading the sweep

def scene_value(scene, path, default=None):
    node = scene
    for key in path.split("."):
        if not isinstance(node, dict) or key not in node:
            return default
        node = node[key]
    return node


def summary_figure(summary, path):
    """(mean, stderr) of a summary figure such as 'rheology.eta_s'; (nan, nan) when absent."""
    node = scene_value(summary, path)
    if isinstance(node, dict) and "mean" in node:
        return float(node["mean"]), float(node.get("stderr", math.nan))
    return math.nan, math.nan


def read_point(folder, entry):
    """One complete (or stopped) point: what it is (from its resolved scene) and what it measured. From the
    point's HDF5 file when it is there, else from the data file an --export wrote (the
    committed data of docs/reproduction/data/)."""
    with open(os.path.join(folder, entry["summary"])) as f:
        summary = yaml.safe_load(f)
    output = os.path.join(folder, entry.get("output", ""))
    if entry.get("output") and os.path.isfile(output):
        point = read_point_file(output, summary)
    elif entry.get("data"):
        with open(os.path.join(folder, entry["data"])) as f:
            point = json.load(f)
        for d in point.get("distributions", {}).values():
            for key in ("theta", "pdf", "pdf_std"):
                d[key] = np.array(d[key])
    else:
        raise SystemExit(f"paper_figures: {entry.get('name')}: neither its output nor a data file is there")
    point["name"] = entry["name"]
    point["particles"] = int(summary["run"]["particles"])
    if "total" in point.get("distributions", {}):
        point.update(point["distributions"]["total"])
    for name, path in [("eta_s", "rheology.eta_s"), ("sigma", "rheology.shear_stress"),
                       ("Z", "coordination.Z"), ("f", "mobilization.frictional_fraction"),
                       ("max_overlap", "rheology.max_overlap"), ("mean_overlap", "rheology.mean_overlap"),
                       ("Z_within_gap_min", "coordination.Z_within_gap_min")]:
        point[name], point[name + "_err"] = summary_figure(summary, path)
    physics = summary.get("physics", {})
    point["stiffness"] = float(physics.get("contact_stiffness", math.nan))
    point["stokes_number"] = float(physics.get("stokes_number", math.nan))
    # What the point cost: steps are exact and do not depend on the machine's load; the wall
    # time of a one-thread run does.
    point["steps"] = int(summary["run"]["steps"])
    point["wall_seconds"] = float(summary["run"]["wall_seconds"])
    # A state whose overlaps did not fall as the stiffness rule raised k_n is jammed: it has no
    # hard-sphere flow, and it is left out of the fits (and named).
    point["jammed"] = bool(physics.get("contact_stiffness_jammed", 0))
    # A rule that ended at its k_n bound with the overlap still off its target did not reach the
    # hard-sphere state it was asked for (the rule's own explanation says so, in these words):
    # the point measured a soft sphere, and is left out of the fits like a jammed one.
    point["stiffness_at_bound"] = "k_n at its bound" in str(physics.get("contact_stiffness_rule", ""))
    return point


def read_point_file(path, summary):
    """What a point is (its resolved /scene) and its P(theta) means, from its HDF5 file."""
    with h5py.File(path, "r") as f:
        scene = yaml.safe_load(f["scene"].asstr()[()])
        point = {
            "mu": float(scene_value(scene, "forces.contact.friction", 0.0)),
            "phi": float(scene_value(scene, "volume_fraction", math.nan)),
            "critical_load": float(scene_value(scene, "forces.contact.critical_load", 0.0) or 0.0),
            "shear_rate": float(scene_value(scene, "flow.shear_rate", 1.0)),
            "eta_f": float(scene_value(scene, "fluid.viscosity", 1.0)),
            "d": float(min(scene_value(scene, "particles.diameters", [1.0]))),
        }
        # Each force_distribution observer, by the normal force it histograms (total: the
        # paper's P(theta); contact: the contact force alone, the paper's Fig. S6 check; with
        # `_within_gap_min`, over the pairs closer than h_min too), per snapshot and, where the
        # observer has run_normalised, normalised by the run's mean (`total_run`, ...).
        for observer in scene.get("observers") or []:
            if observer.get("type") != "force_distribution":
                continue
            group = f"observers/{observer.get('name') or observer['type']}"
            which = observer.get("normal_force", "total")
            if observer.get("pairs", "contacts") == "within_gap_min":
                which += "_within_gap_min"
            if group not in f or "pdf" not in f[group] or which in point.get("distributions", {}):
                continue
            g = f[group]
            edges = g["bin_edges"][()]
            pdfs = g["pdf"][()]
            pdfs = pdfs[np.all(np.isfinite(pdfs), axis=1)]
            theta = 0.5 * (edges[1:] + edges[:-1])
            point.setdefault("distributions", {})[which] = {
                "theta": theta, "pdf": pdfs.mean(axis=0),
                "pdf_std": pdfs.std(axis=0, ddof=1) if len(pdfs) > 1 else np.zeros(len(edges) - 1),
                "snapshots": len(pdfs)}
            if "pdf_run_mean" in g:
                point["distributions"][which + "_run"] = {
                    "theta": theta, "pdf": g["pdf_run_mean"][()], "pdf_std": g["pdf_run_std"][()],
                    "snapshots": int(g.attrs["run_snapshots"])}
    return point


def read_sweeps(indexes, problems):
    points = []
    for index in indexes:
        try:
            with open(index) as f:
                listing = yaml.safe_load(f)
        except (OSError, yaml.YAMLError) as error:
            raise SystemExit(f"paper_figures: {index}: not a readable sweep index ({error})")
        if not isinstance(listing, dict) or not isinstance(listing.get("points"), list):
            raise SystemExit(f"paper_figures: {index}: not a sweep index (no list of points)")
        folder = os.path.dirname(os.path.abspath(index))
        for entry in listing["points"]:
            status = str(entry.get("status"))
            if status.startswith("stopped:"):
                # Ended by its stiffness rule (off_target: stop) at the warm-up's end: nothing averaged,
                # but named among the points left out, with its k_n, as one that ran on would be (its
                # summary's rule says jammed or at its bound, as read_point reads it).
                point = read_point(folder, entry) | {"index": index, "entry": entry, "stopped": status}
                if not (point["jammed"] or point["stiffness_at_bound"]):
                    problems.add(f"{index}: {entry.get('name')} is {status!r}; left out")
                    continue
                points.append(point)
                continue
            if status != "complete":
                problems.add(f"{index}: {entry.get('name')} is {entry.get('status')!r}; left out")
                continue
            points.append(read_point(folder, entry) | {"index": index, "entry": entry})
    if not any("stopped" not in p for p in points):
        raise SystemExit("paper_figures: no complete point in " + ", ".join(indexes))
    return points


def replace_points(points, replacements):
    """points with each of replacements in the place of the points of the same (mu, phi,
    critical load), each marked with whether it replaced one (so that the tables say which)."""
    def key(p):
        return (p["mu"], p["phi"], p["critical_load"])
    instead = {}
    for r in replacements:
        if key(r) in instead:
            raise SystemExit(f"paper_figures: --instead has two points at mu = {r['mu']:g}, phi = {r['phi']:g}")
        instead[key(r)] = r
    present = {key(p) for p in points}
    for r in replacements:
        r["replaces"] = key(r) in present
    return [p for p in points if key(p) not in instead] + replacements


def same_points(points, like):
    """The points of the same (mu, phi, critical load, Stokes number) as a point of like."""
    def key(p):
        return (p["mu"], p["phi"], p["critical_load"], p["stokes_number"])
    wanted = {key(p) for p in like}
    kept = [p for p in points if key(p) in wanted]
    if not kept:
        raise SystemExit("paper_figures: --same-points-as: no point in common")
    return kept


def export_data(points, folder):
    """The points as data that outlives the HDF5 files: FOLDER/index.yaml, each point's summary
    and a JSON file of what the figures read from its HDF5 file (what the point is, its P(theta)
    means and spreads). `paper_figures.py FOLDER/index.yaml` redraws everything from them."""
    os.makedirs(folder, exist_ok=True)
    entries = []
    for p in points:
        name = p["name"]
        source_folder = os.path.dirname(os.path.abspath(p["index"]))
        shutil.copyfile(os.path.join(source_folder, p["entry"]["summary"]), os.path.join(folder, f"{name}.summary.yaml"))
        data = {k: p[k] for k in ("mu", "phi", "critical_load", "shear_rate", "eta_f", "d")}
        data["distributions"] = {
            which: {"theta": [float(x) for x in d["theta"]], "pdf": [float(x) for x in d["pdf"]],
                    "pdf_std": [float(x) for x in d["pdf_std"]], "snapshots": int(d["snapshots"])}
            for which, d in p.get("distributions", {}).items()}
        with open(os.path.join(folder, f"{name}.json"), "w") as f:
            json.dump(data, f, indent=0)
        entries.append({"name": name, "status": p.get("stopped", "complete"), "set": p["entry"].get("set"),
                        "summary": f"{name}.summary.yaml", "data": f"{name}.json"})
    with open(os.path.join(folder, "index.yaml"), "w") as f:
        f.write("# The complete points of a thicket sweep (and those their stiffness rule stopped), exported by\n"
                "# scripts/paper_figures.py --export:\n"
                "# each point's summary and the P(theta) means its figures need (no HDF5 files).\n")
        yaml.safe_dump({"points": entries}, f, sort_keys=False)


# ---------------------------------------------------------------------------------------------
# Fits, by `thicket fit`

class Fitter:
    def __init__(self, thicket, folder, problems):
        self.thicket = thicket
        self.folder = folder
        self.problems = problems
        os.makedirs(folder, exist_ok=True)

    def __call__(self, kind, name, header, rows, *options):
        """Writes the rows to FOLDER/fits/NAME.csv and fits them; the parsed YAML, or None."""
        path = os.path.join(self.folder, name + ".csv")
        with open(path, "w") as f:
            f.write(",".join(header) + "\n")
            for row in rows:
                f.write(",".join(repr(float(v)) for v in row) + "\n")
        command = [self.thicket, "fit", kind, path, *[str(o) for o in options]]
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            self.problems.add(f"fit {name} ({kind}) failed: {result.stderr.strip()}")
            return None
        return yaml.safe_load(result.stdout)


def value(fit, name):
    """(value, stderr) of a fitted parameter; (nan, nan) for a failed fit."""
    if not fit or name not in fit:
        return math.nan, math.nan
    entry = fit[name]
    return float(entry["value"]), float(entry.get("stderr", 0.0) if not entry.get("fixed") else 0.0)


def z_j_window(distance):
    """The extrapolation window over phi_J - phi: the paper's, or where fewer than three points lie
    in it (e.g. the packer's phi limit) the nearest three, which the tables then say."""
    if (distance <= Z_J_WINDOW).sum() >= 3:
        return Z_J_WINDOW
    return float(np.sort(distance)[min(2, len(distance) - 1)]) + 1e-9


def extrapolate_z_j(fit, name, phi, Z, Z_err, phi_J, phi_J_err, window):
    """Z_J: Z(phi) extrapolated linearly to phi_J over phi_J - phi <= window (`thicket fit`)."""
    return fit("jamming-contacts", name, ["phi", "Z", "err"], zip(phi, Z, Z_err),
               "--phi-j", phi_J, "--phi-j-stderr", phi_J_err, "--window", window)


def jamming_relation(fit, name, rows):
    """Eq. 2's fit (q) on (phi_J, Z_J, phi_J's error) rows with an error, or None below two."""
    rows = [row for row in rows if row[2] > 0]
    return fit("jamming-relation", name, ["phi_J", "Z_J", "err"], rows) if len(rows) >= 2 else None


def deficit_exponents(fit, problems, deficit, prefix, ax):
    """Fig. 3's exponents n of Z_J - Z ~ (phi_J - phi)^n, per friction group (rows (delta phi,
    delta Z, error)), below and above DEFICIT_CROSSOVER; the fitted lines drawn on ax if given."""
    exponents = {}
    styles = {"low_mu": "-", "high_mu": "--", "high_mu_extrapolated": ":"}
    for group, rows in deficit.items():
        for regime, option in [("below", "--max-delta-phi"), ("above", "--min-delta-phi")]:
            chosen = [r for r in rows if (r[0] <= DEFICIT_CROSSOVER) == (regime == "below")]
            key = f"{group}_{regime}_{DEFICIT_CROSSOVER:g}"
            span = (min(r[0] for r in chosen), max(r[0] for r in chosen)) if chosen else (math.nan, math.nan)
            exponents[key] = {"rows": len(chosen), "n": math.nan, "n_err": math.nan, "delta_phi_range": span}
            # An exponent needs a range: at least 4 rows over a factor 1.5 in delta phi.
            if len(chosen) < 4 or span[1] < 1.5 * span[0]:
                problems.add(f"contact deficit {prefix}{key}: {len(chosen)} rows over delta phi "
                             f"{span[0]:.3g}-{span[1]:.3g}, too few or too narrow for an exponent")
                continue
            result = fit("contact-deficit", f"contact_deficit_{prefix}{key}", ["delta_phi", "delta_Z", "err"], chosen,
                         option, DEFICIT_CROSSOVER)
            n, n_err = value(result, "n")
            exponents[key].update({"n": n, "n_err": n_err})
            if result and ax is not None:
                pre = value(result, "prefactor")[0]
                x = np.array(sorted(r[0] for r in chosen))
                ax.plot(x, pre * x**n, styles[group], color="k", lw=1,
                        label=f"{group.replace('_', ' ')}, {regime} {DEFICIT_CROSSOVER:g}: n = {n:.2f}")
    return exponents


def eq1(phi, phi_J, alpha, p=-2.0):
    return alpha * (phi_J - phi) ** p


def eq3(theta, a, b, c, beta):
    return a * (1.0 - b * np.exp(-c * theta**2)) * np.exp(-beta * theta)


def eq3_cumulative(b, c, beta):
    """theta on [0, 60] and the trapezoidal integral of Eq. 3 (a = 1) from 0 to each theta; c may
    be NaN when b = 0 (the pure exponential), where it does not enter. Numerical on purpose: an
    independent check of the closed form `thicket fit` uses."""
    theta = np.linspace(0.0, 60.0, 60001)
    p = eq3(theta, 1.0, b, c if c == c else 0.0, beta)
    return theta, np.concatenate([[0.0], np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(theta))])


def eq4(ratio, alpha, b, c, beta):
    """f(sigma) of Eq. 4 for P of Eq. 3, theta_CLM = alpha sigma*/sigma."""
    theta, cumulative = eq3_cumulative(b, c, beta)
    return 1.0 - np.interp(alpha / np.asarray(ratio), theta, cumulative) / cumulative[-1]


def save_figure(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=150)
    plt.close(fig)


def pdf_rows(point):
    """(theta, pdf, stderr) rows of a point's mean P(theta); empty bins and bins without scatter
    carry no information on the error and are left out of the fit."""
    err = point["pdf_std"] / math.sqrt(max(point["snapshots"], 1))
    keep = (point["pdf"] > 0) & (err > 0)
    return [(t, p, e) for t, p, e, k in zip(point["theta"], point["pdf"], err, keep) if k]


# ---------------------------------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("indexes", nargs="+", metavar="SWEEP_INDEX")
    parser.add_argument("-o", "--output", help="folder of the figures and tables (default: figures/ beside the index)")
    parser.add_argument("--thicket", help="the thicket binary (default: on PATH, else build/release/bin/thicket)")
    parser.add_argument("--instead", nargs="+", default=[], metavar="SWEEP_INDEX",
                        help="points of these indexes replace the points of the same friction, volume fraction "
                             "and critical load in SWEEP_INDEX (e.g. the same points rerun at another Stokes number); "
                             "a point with no counterpart is added")
    parser.add_argument("--same-points-as", metavar="SWEEP_INDEX",
                        help="keep only the points of the same friction, volume fraction, critical load and "
                             "Stokes number as a point of this index (e.g. the 500-sphere counterparts of a "
                             "finite-size set)")
    parser.add_argument("--export", metavar="FOLDER",
                        help="also write the points as data (summaries and P(theta) means, no HDF5) to FOLDER")
    args = parser.parse_args()

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    thicket = args.thicket or shutil.which("thicket") or os.path.join(root, "build/release/bin/thicket")
    if not os.access(thicket, os.X_OK):
        raise SystemExit(f"paper_figures: no thicket binary at {thicket} (build it, or pass --thicket)")
    for index in args.indexes + args.instead + ([args.same_points_as] if args.same_points_as else []):
        if not os.path.isfile(index):
            raise SystemExit(f"paper_figures: {index}: no such sweep index")
    out = args.output or os.path.join(os.path.dirname(os.path.abspath(args.indexes[0])), "figures")
    os.makedirs(out, exist_ok=True)
    problems = Problems()
    fit = Fitter(thicket, os.path.join(out, "fits"), problems)
    points = read_sweeps(args.indexes, problems)
    if args.instead:
        points = replace_points(points, read_sweeps(args.instead, problems))
    if args.same_points_as:
        points = same_points(points, read_sweeps([args.same_points_as], problems))
    if args.export:
        export_data(points, args.export)
    jammed = [p for p in points if p["jammed"] or p["stiffness_at_bound"]]
    for p in jammed:
        why = ("is jammed (its overlaps did not fall with k_n)" if p["jammed"] else
               "ended with k_n at the rule's bound and its overlap off the target (not in the hard-sphere limit)")
        problems.add(f"{p['name']} (mu = {p['mu']:g}, phi = {p['phi']:g}) {why}; left out of the fits")
    points = [p for p in points if not (p["jammed"] or p["stiffness_at_bound"])]
    series = {}
    for p in points:
        if p["critical_load"] == 0.0:
            series.setdefault(p["mu"], []).append(p)
    for mu in series:
        series[mu].sort(key=lambda p: p["phi"])
    clm = [p for p in points if p["critical_load"] > 0.0]
    mus = sorted(series)
    colours = {mu: plt.cm.viridis(k / max(len(mus) - 1, 1)) for k, mu in enumerate(mus)}
    results = {"points": len(points), "particles": sorted({p["particles"] for p in points}), "mu": {},
               "jammed": [{"mu": p["mu"], "phi": p["phi"], "stiffness": p["stiffness"],
                           "why": ("jammed" if p["jammed"] else "k_n at its bound, overlap off the target") +
                                  ("; stopped at the end of the warm-up" if "stopped" in p else "")}
                          for p in jammed]}
    instead = [{"mu": p["mu"], "phi": p["phi"],
                "index": os.path.join(os.path.basename(os.path.dirname(os.path.abspath(p["index"]))),
                                      os.path.basename(p["index"])),
                "replaces": p["replaces"]}
               for p in points if "replaces" in p]
    if instead:
        results["instead"] = instead

    # Fig. 1a: Eq. 1 per mu.
    fig, ax = plt.subplots(figsize=(5, 4))
    for mu in mus:
        s = series[mu]
        phi = np.array([p["phi"] for p in s])
        eta = np.array([p["eta_s"] for p in s])
        err = np.array([p["eta_s_err"] for p in s])
        ax.errorbar(phi, eta, yerr=err, fmt="o", color=colours[mu], ms=4, label=f"mu = {mu:g}")
        entry = results["mu"].setdefault(f"{mu:g}", {"mu": mu, "points": len(s)})
        result = fit("viscosity", f"viscosity_mu{mu:g}", ["phi", "eta_s", "err"], zip(phi, eta, err))
        entry["phi_J"], entry["phi_J_err"] = value(result, "phi_J")
        entry["alpha"], entry["alpha_err"] = value(result, "alpha")
        entry["viscosity_chi2_dof"] = result["chi2"] / max(result["dof"], 1) if result else math.nan
        free = fit("viscosity", f"viscosity_free_mu{mu:g}", ["phi", "eta_s", "err"], zip(phi, eta, err),
                   "--exponent", "free")
        entry["phi_J_free_p"], entry["phi_J_free_p_err"] = value(free, "phi_J")
        entry["p_free"], entry["p_free_err"] = value(free, "p")
        # Eq. 1 over the points near jamming only (phi_J - phi <= NEAR_FIT_WINDOW of the fit over
        # all, at least 3 points): where alpha is not constant over the whole range (the
        # hydrodynamic part weighs more at low phi), this is the divergence itself.
        entry["phi_J_near"] = entry["phi_J_near_err"] = entry["near_points"] = math.nan
        if result:
            near = entry["phi_J"] - phi <= NEAR_FIT_WINDOW
            if near.sum() >= 3:
                close = fit("viscosity", f"viscosity_near_mu{mu:g}", ["phi", "eta_s", "err"],
                            zip(phi[near], eta[near], err[near]))
                entry["phi_J_near"], entry["phi_J_near_err"] = value(close, "phi_J")
                entry["near_points"] = int(near.sum())
        if result:
            line = np.linspace(phi.min() - 0.01, entry["phi_J"] - 2e-3, 200)
            ax.plot(line, eq1(line, entry["phi_J"], entry["alpha"]), "-.", color=colours[mu], lw=1)
    ax.set(xlabel="phi", ylabel="eta_s", yscale="log", title="Fig. 1a: relative viscosity, Eq. 1 fits")
    ax.legend(fontsize=7)
    save_figure(fig, out, "fig1a.png")

    # Fig. 1b: Z(phi) and Z_J by linear extrapolation over phi_J - phi <= 0.011 (mu <= 0.75).
    fig, ax = plt.subplots(figsize=(5, 4))
    for mu in mus:
        s, entry = series[mu], results["mu"][f"{mu:g}"]
        phi = np.array([p["phi"] for p in s])
        Z = np.array([p["Z"] for p in s])
        Z_err = np.array([p["Z_err"] for p in s])
        ax.errorbar(phi, Z, yerr=Z_err, fmt="o", color=colours[mu], ms=4, label=f"mu = {mu:g}")
        entry["Z_J"] = entry["Z_J_err"] = math.nan
        entry["Z_J_source"] = "none"
        if mu > Z_J_MAX_MU or not entry["phi_J"] == entry["phi_J"]:
            continue
        window = z_j_window(entry["phi_J"] - phi)
        result = extrapolate_z_j(fit, f"jamming_contacts_mu{mu:g}", phi, Z, Z_err,
                                 entry["phi_J"], entry["phi_J_err"], window)
        entry["Z_J"], entry["Z_J_err"] = value(result, "Z_J")
        entry["Z_J_window"] = window
        if result:
            entry["Z_J_source"] = "extrapolated" if window == Z_J_WINDOW else f"extrapolated over {window:.3f}"
            slope = value(result, "slope")[0]
            line = np.linspace(entry["phi_J"] - window, entry["phi_J"], 20)
            ax.plot(line, entry["Z_J"] + slope * (line - entry["phi_J"]), "--", color=colours[mu], lw=1)
    ax.set(xlabel="phi", ylabel="Z", title="Fig. 1b: contact number; lines: Z_J extrapolation")
    ax.legend(fontsize=7)
    save_figure(fig, out, "fig1b.png")

    # Eq. 2 on the extrapolated (phi_J, Z_J); then Z_J = 2 q phi_J / (1 - phi_J) where Z_J
    # could not be extrapolated (mu > 0.75), as the paper does.
    known = [results["mu"][f"{mu:g}"] for mu in mus if results["mu"][f"{mu:g}"]["Z_J_source"] != "none"]
    relation = jamming_relation(fit, "jamming_relation", [(e["phi_J"], e["Z_J"], e["phi_J_err"]) for e in known])
    if len(known) < 2:
        problems.add("Eq. 2 needs Z_J at two friction coefficients at least")
    results["q"], results["q_err"] = value(relation, "q")
    for mu in mus:
        entry = results["mu"][f"{mu:g}"]
        if entry["Z_J_source"] == "none" and results["q"] == results["q"] and entry["phi_J"] == entry["phi_J"]:
            entry["Z_J"] = 2.0 * results["q"] * entry["phi_J"] / (1.0 - entry["phi_J"])
            entry["Z_J_err"] = 2.0 * results["q"] * entry["phi_J_err"] / (1.0 - entry["phi_J"]) ** 2
            entry["Z_J_source"] = "Eq. 2"

    # The same with Z counted over the pairs within the lubrication's h_min (coordination's
    # Z_within_gap_min: the touching pairs and those closer than h_min), where the points have it.
    within = {}
    for mu in mus:
        s, entry = series[mu], results["mu"][f"{mu:g}"]
        if (entry["Z_J_source"] in ("none", "Eq. 2") or
                not all(p["Z_within_gap_min"] == p["Z_within_gap_min"] for p in s)):
            continue
        phi = np.array([p["phi"] for p in s])
        result = extrapolate_z_j(fit, f"jamming_contacts_within_gap_min_mu{mu:g}", phi,
                                 [p["Z_within_gap_min"] for p in s], [p["Z_within_gap_min_err"] for p in s],
                                 entry["phi_J"], entry["phi_J_err"], entry["Z_J_window"])
        if result:
            within[f"{mu:g}"] = {"phi_J": entry["phi_J"], "phi_J_err": entry["phi_J_err"],
                                 "Z_J": value(result, "Z_J")[0], "Z_J_err": value(result, "Z_J")[1]}
    if within:
        relation_within = jamming_relation(fit, "jamming_relation_within_gap_min",
                                           [(e["phi_J"], e["Z_J"], e["phi_J_err"]) for e in within.values()])
        results["within_gap_min"] = {"mu": within, "q": value(relation_within, "q")}

    # The same chain from the phi_J of Eq. 1 over the points near jamming only: Z_J (touching,
    # and within h_min) extrapolated to it, and Eq. 2's q on those.
    near_chain = {}
    for mu in mus:
        s, entry = series[mu], results["mu"][f"{mu:g}"]
        if mu > Z_J_MAX_MU or not entry.get("phi_J_near") == entry.get("phi_J_near"):
            continue
        phi = np.array([p["phi"] for p in s])
        window = z_j_window(entry["phi_J_near"] - phi)
        row = {"phi_J": entry["phi_J_near"], "phi_J_err": entry["phi_J_near_err"], "window": window}
        for key, name in (("Z", "touching"), ("Z_within_gap_min", "within_gap_min")):
            if not all(p[key] == p[key] for p in s):
                continue
            result = extrapolate_z_j(fit, f"jamming_contacts_near_{name}_mu{mu:g}", phi,
                                     [p[key] for p in s], [p[key + "_err"] for p in s],
                                     entry["phi_J_near"], entry["phi_J_near_err"], window)
            row[name] = value(result, "Z_J")
        near_chain[f"{mu:g}"] = row
    if near_chain:
        for name in ("touching", "within_gap_min"):
            relation_near = jamming_relation(fit, f"jamming_relation_near_{name}",
                                             [(e["phi_J"], e[name][0], e["phi_J_err"]) for e in near_chain.values()
                                              if name in e and e[name][0] == e[name][0]])
            near_chain.setdefault("q", {})[name] = value(relation_near, "q")
        results["near_jamming_fit"] = near_chain

    # Fig. 2: phi_J(mu), Z_J(mu), inset Z_J(phi_J) with Eq. 2.
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(5, 6.5), sharex=True)
    for mu in mus:
        e = results["mu"][f"{mu:g}"]
        if e["phi_J"] != e["phi_J"]:
            continue
        a1.errorbar(mu, e["phi_J"], yerr=e["phi_J_err"], fmt="o", color=colours[mu])
        if e["Z_J"] != e["Z_J"]:
            continue
        a2.errorbar(mu, e["Z_J"], yerr=e["Z_J_err"], fmt="o" if e["Z_J_source"] != "Eq. 2" else "s",
                    mfc="none" if e["Z_J_source"] == "Eq. 2" else colours[mu], color=colours[mu])
    a1.set(xscale="log", ylabel="phi_J", title="Fig. 2: jamming point against friction")
    a2.set(xscale="log", xlabel="mu", ylabel="Z_J (open: from Eq. 2)")
    inset = a2.inset_axes([0.1, 0.1, 0.4, 0.42])  # lower left: Z_J falls with mu, so that corner is empty
    for e in known:
        inset.errorbar(e["phi_J"], e["Z_J"], xerr=e["phi_J_err"], yerr=e["Z_J_err"], fmt="o", ms=3,
                       color=colours[e["mu"]])
    z = np.linspace(3.5, 7.0, 50)
    if results["q"] == results["q"]:
        inset.plot(z / (z + 2 * results["q"]), z, "--", color="k", lw=1, label=f"q = {results['q']:.3f}")
    inset.plot(z / (z + 2 * PAPER["q"]), z, ":", color="grey", lw=1, label=f"paper q = {PAPER['q']}")
    inset.set_xlabel("phi_J", fontsize=7)
    inset.set_ylabel("Z_J", fontsize=7)
    inset.tick_params(labelsize=6)
    inset.legend(fontsize=5)
    save_figure(fig, out, "fig2.png")

    # Fig. 3: the contact number deficit.
    fig, ax = plt.subplots(figsize=(5, 4))
    # The paper's own reading of its high-mu data: the series whose Z_J was extrapolated collapse
    # onto n ~ 1 at small delta phi, and only "including the points" whose Z_J came from Eq. 2
    # do they tend to n ~ 0.3: so the high-mu exponents are given with and without those.
    deficit = {"low_mu": [], "high_mu": [], "high_mu_extrapolated": []}
    for mu in mus:
        e = results["mu"][f"{mu:g}"]
        if e["Z_J"] != e["Z_J"]:
            continue
        rows = [(e["phi_J"] - p["phi"], e["Z_J"] - p["Z"], p["Z_err"]) for p in series[mu]
                if e["phi_J"] - p["phi"] > 0 and e["Z_J"] - p["Z"] > 0]
        if rows:
            d = np.array(rows)
            from_eq2 = e["Z_J_source"] == "Eq. 2"
            ax.errorbar(d[:, 0], d[:, 1], yerr=d[:, 2], fmt="s" if from_eq2 else "o",
                        color=colours[mu], ms=4, label=f"mu = {mu:g}")
            deficit["low_mu" if mu <= LOW_MU_MAX else "high_mu"].extend(rows)
            if mu > LOW_MU_MAX and not from_eq2:
                deficit["high_mu_extrapolated"].extend(rows)
    results["deficit"] = deficit_exponents(fit, problems, deficit, "", ax)
    # The same with Z counted within h_min, which does not drift with k_n as the touching count
    # does (docs/speed-accuracy.md): Z_J within h_min extrapolated where it was (mu <= 0.75), from
    # Eq. 2 with that count's q elsewhere.
    within_chain = results.get("within_gap_min")
    if within_chain:
        q_within = within_chain["q"][0]
        deficit_within = {"low_mu": [], "high_mu": [], "high_mu_extrapolated": []}
        for mu in mus:
            e = results["mu"][f"{mu:g}"]
            extrapolated = f"{mu:g}" in within_chain["mu"]
            if extrapolated:
                z_j = within_chain["mu"][f"{mu:g}"]["Z_J"]
            elif q_within == q_within and e["phi_J"] == e["phi_J"]:
                z_j = 2.0 * q_within * e["phi_J"] / (1.0 - e["phi_J"])
            else:
                continue
            if not all(p["Z_within_gap_min"] == p["Z_within_gap_min"] for p in series[mu]):
                continue
            rows = [(e["phi_J"] - p["phi"], z_j - p["Z_within_gap_min"], p["Z_within_gap_min_err"])
                    for p in series[mu] if e["phi_J"] - p["phi"] > 0 and z_j - p["Z_within_gap_min"] > 0]
            deficit_within["low_mu" if mu <= LOW_MU_MAX else "high_mu"].extend(rows)
            if mu > LOW_MU_MAX and extrapolated:
                deficit_within["high_mu_extrapolated"].extend(rows)
        results["deficit_within_gap_min"] = deficit_exponents(fit, problems, deficit_within, "within_gap_min_", None)
    ax.set(xscale="log", yscale="log", xlabel="phi_J - phi", ylabel="Z_J - Z",
           title="Fig. 3: contact number deficit")
    ax.legend(fontsize=6)
    save_figure(fig, out, "fig3.png")

    # Fig. 4a and Table 1: P(theta) of the point nearest jamming per mu, Eq. 3.
    fig, ax = plt.subplots(figsize=(5, 4))
    table = {}
    for mu in mus:
        e = results["mu"][f"{mu:g}"]
        nearest = [p for p in series[mu] if "pdf" in p][-1:]
        if not nearest:
            continue
        p = nearest[0]
        e["P_theta_point"] = {"phi": p["phi"], "delta_phi": e["phi_J"] - p["phi"], "snapshots": p["snapshots"]}
        ax.errorbar(p["theta"], p["pdf"], yerr=p["pdf_std"], fmt="o", ms=2.5, color=colours[mu], elinewidth=0.5,
                    label=f"mu = {mu:g}, phi_J - phi = {e['phi_J'] - p['phi']:.3f}")
        rows = pdf_rows(p)
        # Eq. 3 as the dip of Table 1 (0 <= b <= 1), the unconstrained minimum, and b = 0.
        full = fit("force-distribution", f"force_distribution_mu{mu:g}", ["theta", "pdf", "err"], rows, "--dip")
        free = fit("force-distribution", f"force_distribution_free_mu{mu:g}", ["theta", "pdf", "err"], rows)
        pure = fit("force-distribution", f"force_distribution_exp_mu{mu:g}", ["theta", "pdf", "err"], rows,
                   "--pure-exponential")
        contact = p.get("distributions", {}).get("contact")
        contact_fit = fit("force-distribution", f"force_distribution_contact_mu{mu:g}", ["theta", "pdf", "err"],
                          pdf_rows(contact), "--dip") if contact else None
        # theta normalised by the mean over the whole run instead of each snapshot's
        # (force_distribution run_normalised): the paper does not say which it uses.
        run = p.get("distributions", {}).get("total_run")
        run_fit = fit("force-distribution", f"force_distribution_run_mu{mu:g}", ["theta", "pdf", "err"],
                      pdf_rows(run), "--dip") if run else None
        run_pure = fit("force-distribution", f"force_distribution_run_exp_mu{mu:g}", ["theta", "pdf", "err"],
                       pdf_rows(run), "--pure-exponential") if run else None

        def chi2_dof(result):
            return result["chi2"] / max(result["dof"], 1) if result else math.nan

        table[mu] = {"full": {k: value(full, k) for k in "a b c beta".split()},
                     "full_at_bound": bool(full and full.get("at_bound")),
                     "chi2_dof_full": chi2_dof(full),
                     "unconstrained": {k: value(free, k) for k in "a b c beta".split()},
                     "chi2_dof_unconstrained": chi2_dof(free),
                     "contact_force": {k: value(contact_fit, k) for k in "a b c beta".split()} if contact else None,
                     "contact_at_bound": bool(contact_fit and contact_fit.get("at_bound")),
                     "chi2_dof_contact": chi2_dof(contact_fit),
                     "pure_exponential": {k: value(pure, k) for k in "a b beta".split()},
                     "chi2_dof_pure": chi2_dof(pure),
                     "run_normalised": {k: value(run_fit, k) for k in "a b c beta".split()} if run else None,
                     "run_at_bound": bool(run_fit and run_fit.get("at_bound")),
                     "chi2_dof_run": chi2_dof(run_fit),
                     "run_pure_exponential": {k: value(run_pure, k) for k in "a b beta".split()} if run else None,
                     "chi2_dof_run_pure": chi2_dof(run_pure),
                     "variants": {}}
        # The paper says neither how it weighted its fit nor which pairs and which mean its
        # theta counts: Eq. 3 (kept a dip) unweighted (every bin alike, as a plain least-squares
        # fit of the drawn curve), and over the other pairs and normalisations where measured.
        for key, label in [("total", "unweighted"), ("total_run", "run-normalised, unweighted"),
                           ("total_within_gap_min", "pairs within h_min"),
                           ("total_within_gap_min", "pairs within h_min, unweighted"),
                           ("total_within_gap_min_run", "pairs within h_min, run-normalised, unweighted")]:
            d = p.get("distributions", {}).get(key)
            if not d:
                continue
            rows = pdf_rows(d)
            weighted = "unweighted" not in label
            name = f"force_distribution_{label.replace(', ', '_').replace(' ', '_')}_mu{mu:g}"
            result = fit("force-distribution", name, ["theta", "pdf", "err"] if weighted else ["theta", "pdf"],
                         rows if weighted else [(t, q) for t, q, _ in rows], "--dip")
            table[mu]["variants"][label] = {"fit": {k: value(result, k) for k in "a b c beta".split()},
                                            "at_bound": bool(result and result.get("at_bound")),
                                            "chi2_dof": chi2_dof(result)}
    theta = np.linspace(0.0, 6.0, 300)
    low, high = (mus[0], mus[-1]) if mus else (None, None)
    low_fit = table.get(low, {}).get("full")
    high_fit = table.get(high, {}).get("pure_exponential")
    if table.get(low, {}).get("full_at_bound"):
        low_fit = None  # no dip: the low-mu limit has no Eq. 3 fit of its own to draw
    if low_fit and low_fit["a"][0] == low_fit["a"][0]:
        ax.plot(theta, eq3(theta, *[low_fit[k][0] for k in "a b c beta".split()]), "-", color="k", lw=1,
                label=f"Eq. 3, mu = {low:g} fit")
    if high_fit and high_fit["a"][0] == high_fit["a"][0]:
        ax.plot(theta, eq3(theta, high_fit["a"][0], 0.0, 0.0, high_fit["beta"][0]), "--", color="k", lw=1,
                label=f"Eq. 3, mu = {high:g} fit (b = 0)")
    ax.plot(theta, eq3(theta, 1.5, 0.59, 3.1, 1.21), "-.", color="grey", lw=1, label="Blair et al. 2001")
    ax.set(xlabel="theta = F_n / <F_n>", ylabel="P(theta)", yscale="log", ylim=(1e-3, 2),
           title="Fig. 4a: normal force distribution near jamming")
    ax.legend(fontsize=6)
    save_figure(fig, out, "fig4a.png")
    results["table1"] = {f"{mu:g}": t for mu, t in table.items()}

    # Fig. 4a again with theta normalised by the run's mean force (where the points have it).
    with_run = [mu for mu in mus if "total_run" in series[mu][-1].get("distributions", {})]
    if with_run:
        fig, ax = plt.subplots(figsize=(5, 4))
        for mu in with_run:
            p, e = series[mu][-1], results["mu"][f"{mu:g}"]
            d = p["distributions"]["total_run"]
            ax.errorbar(d["theta"], d["pdf"], yerr=d["pdf_std"], fmt="o", ms=2.5, color=colours[mu], elinewidth=0.5,
                        label=f"mu = {mu:g}, phi_J - phi = {e['phi_J'] - p['phi']:.3f}")
        ax.plot(theta, eq3(theta, *PAPER["table1"]["mu = 1e-4"]), "-", color="k", lw=1, label="paper, mu = 1e-4")
        ax.plot(theta, eq3(theta, 1.12, 0.0, 0.0, 1.0), "--", color="k", lw=1, label="paper, mu -> infinity")
        ax.set(xlabel="theta = F_n / <F_n>_run", ylabel="P(theta)", yscale="log", ylim=(1e-3, 2),
               title="Fig. 4a, theta normalised by the run's mean force")
        ax.legend(fontsize=6)
        save_figure(fig, out, "fig4a_run.png")

    # Fig. S6 of the paper: P(theta) of the total normal force against the contact force alone.
    with_contact = [mu for mu in mus if "contact" in series[mu][-1].get("distributions", {})]
    if with_contact:
        fig, ax = plt.subplots(figsize=(5, 4))
        for mu in sorted({with_contact[0], with_contact[-1]}):
            p = series[mu][-1]
            for which, marker in [("total", "o"), ("contact", "x")]:
                d = p["distributions"][which]
                ax.plot(d["theta"], d["pdf"], marker, ms=3, color=colours[mu],
                        label=f"mu = {mu:g}, phi = {p['phi']:g}: {which} normal force")
        ax.set(xlabel="theta", ylabel="P(theta)", yscale="log", ylim=(1e-3, 2),
               title="Fig. S6: with and without the lubrication force")
        ax.legend(fontsize=6)
        save_figure(fig, out, "figS6.png")

    # Figs. 4b, c: the CLM scan.
    results["clm"] = {"points": len(clm)}
    params = {}
    if low_fit and low_fit["a"][0] == low_fit["a"][0]:
        params["low"] = (low_fit["b"][0], low_fit["c"][0], low_fit["beta"][0])
    if high_fit and high_fit["a"][0] == high_fit["a"][0]:
        params["high"] = (0.0, math.nan, high_fit["beta"][0])
    if clm:
        for p in clm:
            p["sigma_star"] = p["critical_load"] / (1.5 * math.pi * p["d"] ** 2)
            p["ratio"] = p["sigma"] / p["sigma_star"]
        fig, ax = plt.subplots(figsize=(5, 4))
        scan_phi = min({p["phi"] for p in clm}, key=lambda phi: abs(phi - 0.54))
        scan = sorted([p for p in clm if p["phi"] == scan_phi and "pdf" in p], key=lambda p: p["ratio"])
        for k, p in enumerate(scan):
            ax.plot(p["theta"], p["pdf"], "o-", ms=2.5, lw=0.5, color=plt.cm.plasma(k / max(len(scan) - 1, 1)),
                    label=f"sigma/sigma* = {p['ratio']:.3g}")
        for label, style, key in [(f"mu = {low:g} fit", "-", "low"), (f"mu = {high:g} fit", "--", "high")]:
            if key in params:
                b, c, beta = params[key]
                a = 1.0 / eq3_cumulative(b, c, beta)[1][-1]  # normalised, as the histograms are
                ax.plot(theta, eq3(theta, a, b, c if c == c else 0.0, beta), style, color="k", lw=1, label=label)
        ax.set(xlabel="theta", ylabel="P(theta)", yscale="log", ylim=(1e-3, 2),
               title=f"Fig. 4b: CLM, phi = {scan_phi:g}, mu = {scan[0]['mu']:g}" if scan else "Fig. 4b")
        ax.legend(fontsize=6)
        save_figure(fig, out, "fig4b.png")

        fig, ax = plt.subplots(figsize=(5, 4))
        phis = sorted({p["phi"] for p in clm})
        rows = [(p["ratio"], p["f"]) for p in clm if p["f"] == p["f"]]
        for k, phi in enumerate(phis):
            s = sorted([p for p in clm if p["phi"] == phi], key=lambda p: p["ratio"])
            ax.errorbar([p["ratio"] for p in s], [p["f"] for p in s], yerr=[p["f_err"] for p in s], fmt="o",
                        color=plt.cm.cividis(k / max(len(phis) - 1, 1)), label=f"phi = {phi:g}")
        ratio = np.logspace(math.log10(min(r for r, _ in rows)) - 0.3, math.log10(max(r for r, _ in rows)) + 0.3, 200)
        # Eq. 4 with the paper's own Table 1 shapes too: whether this run's f(sigma/sigma*) gives the
        # paper's alpha when P(theta) is the paper's, i.e. whether a miss of alpha is P(theta)'s.
        _, b_paper, c_paper, beta_paper = PAPER["table1"]["mu = 1e-4"]
        params["paper_low"] = (b_paper, c_paper, beta_paper)
        params["paper_high"] = (0.0, math.nan, PAPER["table1"]["mu -> infinity"][3])
        for key, style in [("low", "-"), ("high", "--"), ("paper_low", ":"), ("paper_high", "-.")]:
            if key not in params:
                continue
            b, c, beta = params[key]
            options = ["--b", b, "--beta", beta, "--sigma-star", 1.0]
            if b != 0.0:
                options += ["--c", c]
            result = fit("frictional-fraction", f"frictional_fraction_{key}_mu", ["sigma", "f"], rows, *options)
            alpha, alpha_err = value(result, "alpha")
            results["clm"][f"alpha_{key}_mu_fit"] = (alpha, alpha_err)
            if result:
                ax.plot(ratio, eq4(ratio, alpha, b, c, beta), style, color="k", lw=1,
                        label=f"Eq. 4, {key.replace('_', ' ')}-mu P(theta): alpha = {alpha:.2f}")
        ax.set(xscale="log", xlabel="sigma / sigma*", ylabel="f (frictional contacts)", ylim=(-0.02, 1.02),
               title="Fig. 4c: frictional fraction in the CLM")
        ax.legend(fontsize=6)
        save_figure(fig, out, "fig4c.png")
        results["clm"]["rows"] = [{"phi": p["phi"], "critical_load": p["critical_load"], "sigma": p["sigma"],
                                   "sigma_over_sigma_star": p["ratio"], "f": p["f"], "f_err": p["f_err"]}
                                  for p in sorted(clm, key=lambda p: (p["phi"], p["ratio"]))]
    else:
        problems.add("no point with a critical load: Figs. 4b and 4c not drawn")

    results["cost"] = cost_table(series, clm, results["mu"])
    write_tables(out, results)
    print("\n".join(os.path.join(out, n) for n in sorted(os.listdir(out)) if n.endswith((".png", ".md", ".json"))))
    return 2 if problems.items else 0


def fmt(pair, digits=3):
    v, e = pair
    if v != v:
        return "-"
    if e != e or e == 0.0:
        return f"{v:.{digits}g}"
    return f"{v:.{digits}g} ± {e:.2g}"


def eq3_note(f, at_bound=False):
    """What a reader must know about an Eq. 3 fit: Eq. 3 with 0 < b <= 1 is a depletion of small
    forces; the least-squares minimum may lie elsewhere, or leave a parameter undetermined."""
    notes = []
    if at_bound:
        notes.append("no dip: the best fit with 0 <= b <= 1 is at b = 0")
    if f["b"][0] < 0:
        notes.append("b < 0: a hump at small theta, outside Eq. 3's dip form")
    if any(e == e and v == v and abs(e) > abs(v) for v, e in f.values()):
        notes.append("a parameter undetermined (error > value)")
    return "; ".join(notes)


def cost_table(series, clm, fitted):
    """Steps and wall time per point, by friction and by distance to that friction's phi_J
    (Eq. 1): near (< 0.02), mid (0.02-0.06), far (> 0.06); the CLM scan apart."""
    rows = []
    for mu, points in series.items():
        phi_J = fitted.get(f"{mu:g}", {}).get("phi_J", math.nan)
        for kind, keep in [("near (phi_J - phi < 0.02)", lambda d: d < 0.02),
                           ("mid (0.02-0.06)", lambda d: 0.02 <= d <= 0.06),
                           ("far (> 0.06)", lambda d: d > 0.06)]:
            chosen = [p for p in points if phi_J == phi_J and keep(phi_J - p["phi"])]
            if chosen:
                rows.append({"mu": f"{mu:g}", "kind": kind, "points": len(chosen),
                             "stiffness": [min(p["stiffness"] for p in chosen), max(p["stiffness"] for p in chosen)],
                             "steps": sum(p["steps"] for p in chosen) / len(chosen),
                             "wall_seconds": sum(p["wall_seconds"] for p in chosen) / len(chosen)})
    if clm:
        rows.append({"mu": "0.5, CLM", "kind": "all", "points": len(clm),
                     "stiffness": [min(p["stiffness"] for p in clm), max(p["stiffness"] for p in clm)],
                     "steps": sum(p["steps"] for p in clm) / len(clm),
                     "wall_seconds": sum(p["wall_seconds"] for p in clm) / len(clm)})
    everything = [p for points in series.values() for p in points] + clm
    total = {"points": len(everything), "steps": sum(p["steps"] for p in everything),
             "wall_seconds": sum(p["wall_seconds"] for p in everything)}
    return {"rows": rows, "total": total}


def near_fit(entry):
    if not entry.get("near_points") == entry.get("near_points"):
        return "-"
    return f"{fmt((entry['phi_J_near'], entry['phi_J_near_err']), 4)} ({entry['near_points']} points)"


def write_tables(out, results):
    t1 = ["| | a | b | c | beta | chi2/dof | note |", "|---|---|---|---|---|---|---|"]
    for mu, t in results["table1"].items():
        f = t["full"]
        t1.append(f"| thicket, mu = {mu} | {fmt(f['a'])} | {fmt(f['b'])} | {fmt(f['c'])} | {fmt(f['beta'])} | "
                  f"{t['chi2_dof_full']:.2f} | {eq3_note(f, t['full_at_bound'])} |")
    for mu, t in results["table1"].items():
        f = t["unconstrained"]
        if f["b"][0] < 0:  # shown where the unconstrained minimum is not the dip above
            t1.append(f"| thicket, mu = {mu}, b free | {fmt(f['a'])} | {fmt(f['b'])} | {fmt(f['c'])} | "
                      f"{fmt(f['beta'])} | {t['chi2_dof_unconstrained']:.2f} | {eq3_note(f)} |")
    for mu, t in results["table1"].items():
        f = t.get("contact_force")
        if f:
            t1.append(f"| thicket, mu = {mu}, contact force only | {fmt(f['a'])} | {fmt(f['b'])} | {fmt(f['c'])} | "
                      f"{fmt(f['beta'])} | {t['chi2_dof_contact']:.2f} | {eq3_note(f, t['contact_at_bound'])} |")
    for mu, t in results["table1"].items():
        f = t["pure_exponential"]
        t1.append(f"| thicket, mu = {mu}, b = 0 | {fmt(f['a'])} | 0 | - | {fmt(f['beta'])} | {t['chi2_dof_pure']:.2f} | |")
    for mu, t in results["table1"].items():
        f = t.get("run_normalised")
        if f:
            t1.append(f"| thicket, mu = {mu}, run-normalised | {fmt(f['a'])} | {fmt(f['b'])} | {fmt(f['c'])} | "
                      f"{fmt(f['beta'])} | {t['chi2_dof_run']:.2f} | {eq3_note(f, t['run_at_bound'])} |")
    labels = []
    for t in results["table1"].values():
        labels += [label for label in t.get("variants", {}) if label not in labels]
    for label in labels:
        for mu, t in results["table1"].items():
            v = t.get("variants", {}).get(label)
            if v:
                f = v["fit"]
                # chi2/dof of an unweighted fit is the mean squared residual, not comparable.
                quality = f"{v['chi2_dof']:.2f}" if "unweighted" not in label else "-"
                t1.append(f"| thicket, mu = {mu}, {label} | {fmt(f['a'])} | {fmt(f['b'])} | {fmt(f['c'])} | "
                          f"{fmt(f['beta'])} | {quality} | {eq3_note(f, v['at_bound'])} |")
    for mu, t in results["table1"].items():
        f = t.get("run_pure_exponential")
        if f:
            t1.append(f"| thicket, mu = {mu}, run-normalised, b = 0 | {fmt(f['a'])} | 0 | - | {fmt(f['beta'])} | "
                      f"{t['chi2_dof_run_pure']:.2f} | |")
    for name, (a, b, c, beta) in PAPER["table1"].items():
        t1.append(f"| paper, {name} | {a} | {b} | {c if c is not None else '-'} | {beta} | | |")
    with open(os.path.join(out, "table1.md"), "w") as f:
        f.write("Table 1: fit parameters of Eq. 3 for P(theta) near jamming (the point nearest phi_J of "
                "each friction coefficient; errors: one standard error). Rows without a qualifier keep Eq. 3 a dip "
                "(0 <= b <= 1, `thicket fit force-distribution --dip`), as Table 1's values are, with theta "
                "normalised by each snapshot's mean force; `run-normalised` rows by the mean over the run; "
                "`pairs within h_min` rows over the touching pairs and those closer than the lubrication's "
                "h_min. Fits are weighted by the standard error of each bin's mean, `unweighted` rows weigh "
                "every bin alike (chi2/dof then has no scale).\n\n" + "\n".join(t1) + "\n")

    lines = [f"Measurements from {results['points']} points of {results['particles']} spheres.", "",
             "| mu | points | phi_J (Eq. 1, p = -2; error scaled by sqrt(chi2/dof) when > 1) | chi2/dof | phi_J (p free) | p | "
             f"phi_J (p = -2, points within {NEAR_FIT_WINDOW:g} of it) | alpha | Z_J | Z_J from |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for mu, e in results["mu"].items():
        scaled = e["phi_J_err"] * math.sqrt(max(e["viscosity_chi2_dof"], 1.0))
        lines.append(f"| {mu} | {e['points']} | {fmt((e['phi_J'], e['phi_J_err']), 4)} (± {scaled:.2g} scaled) | "
                     f"{e['viscosity_chi2_dof']:.1f} | "
                     f"{fmt((e['phi_J_free_p'], e['phi_J_free_p_err']), 4)} | {fmt((e['p_free'], e['p_free_err']))} | "
                     f"{near_fit(e)} | "
                     f"{fmt((e['alpha'], e['alpha_err']))} | {fmt((e['Z_J'], e['Z_J_err']))} | {e['Z_J_source']} |")
    if results.get("jammed"):
        lines += ["", "Left out of every fit, as jammed (the stiffness rule found overlaps that did not fall with "
                  "k_n) or not in the hard-sphere limit (k_n at the rule's bound, the overlap off its target): " +
                  ", ".join(f"mu = {j['mu']:g} at phi = {j['phi']:g} (k_n {j['stiffness']:.3g}: {j['why']})"
                            for j in results["jammed"]) + "."]
    if results.get("instead"):
        by_index = {}
        for r in results["instead"]:
            by_index.setdefault(r["index"], []).append(r)
        for index, rows in by_index.items():
            lines += ["", f"From {index} (--instead), in the place of the "
                      "points of the same friction and volume fraction: " +
                      ", ".join(f"mu = {r['mu']:g} at phi = {r['phi']:g}" + ("" if r["replaces"] else " (added)")
                                for r in sorted(rows, key=lambda r: (r["mu"], r["phi"]))) + "."]
    lines += ["", "| quantity | thicket | paper |", "|---|---|---|"]
    mus = list(results["mu"].values())
    if mus:
        lines.append(f"| phi_J, lowest mu ({mus[0]['mu']:g}) | {fmt((mus[0]['phi_J'], mus[0]['phi_J_err']), 4)} | "
                     f"{PAPER['phi_J_low_mu']} |")
        lines.append(f"| phi_J, highest mu ({mus[-1]['mu']:g}) | {fmt((mus[-1]['phi_J'], mus[-1]['phi_J_err']), 4)} | "
                     f"{PAPER['phi_J_high_mu']} |")
    lines.append(f"| q (Eq. 2) | {fmt((results['q'], results['q_err']), 4)} | {PAPER['q']} |")
    if "within_gap_min" in results:
        w = results["within_gap_min"]
        for mu, e in w["mu"].items():
            lines.append(f"| Z_J, mu = {mu}, Z counted within h_min | {fmt((e['Z_J'], e['Z_J_err']))} | |")
        lines.append(f"| q (Eq. 2), Z counted within h_min | {fmt(tuple(w['q']), 4)} | {PAPER['q']} |")
    chain = results.get("near_jamming_fit")
    if chain:
        for mu, e in chain.items():
            if mu == "q":
                continue
            cells = ", ".join(f"{fmt(tuple(e[name]))} ({label})" for name, label in
                              (("touching", "touching"), ("within_gap_min", "within h_min")) if name in e)
            lines.append(f"| Z_J, mu = {mu}, at the phi_J of the near-jamming fit ({e['phi_J']:.4g}; "
                         f"window {e['window']:.3f}) | {cells} | |")
        for name, label in (("touching", "touching"), ("within_gap_min", "within h_min")):
            if name in chain.get("q", {}):
                lines.append(f"| q (Eq. 2), near-jamming phi_J, Z {label} | {fmt(tuple(chain['q'][name]), 4)} | "
                             f"{PAPER['q']} |")
    for deficits, count in ((results["deficit"], ""), (results.get("deficit_within_gap_min", {}), ", Z within h_min")):
        for key, d in deficits.items():
            paper = PAPER["n_low"] if "below" in key else PAPER["n_high"]
            lo, hi = d["delta_phi_range"]
            lines.append(f"| n{count}, {key.replace('_', ' ')} ({d['rows']} rows, delta phi {lo:.3g}-{hi:.3g}) | "
                         f"{fmt((d['n'], d['n_err']))} | ~{paper} |")
    for key, shape in (("alpha_low_mu_fit", "low-mu P(theta)"), ("alpha_high_mu_fit", "high-mu P(theta)"),
                       ("alpha_paper_low_mu_fit", "the paper's Table 1 P(theta) at mu = 1e-4"),
                       ("alpha_paper_high_mu_fit", "the paper's Table 1 P(theta) at mu -> infinity")):
        if key in results["clm"]:
            lines.append(f"| alpha (Eq. 4, {shape}) | {fmt(tuple(results['clm'][key]))} | {PAPER['alpha_clm']} |")
    cost = results.get("cost")
    if cost and cost["rows"]:
        lines += ["", "What the points cost (mean per point; wall time of a one-thread run, which depends on what "
                  "else the machine ran; steps do not):", "",
                  "| mu | points by distance to phi_J | points | k_n held | steps | wall s |", "|---|---|---|---|---|---|"]
        for r in cost["rows"]:
            lo, hi = r["stiffness"]
            held = f"{lo:.2g}" if lo == hi else f"{lo:.2g}-{hi:.2g}"
            lines.append(f"| {r['mu']} | {r['kind']} | {r['points']} | {held} | {r['steps']:.3g} | {r['wall_seconds']:.0f} |")
        t = cost["total"]
        lines.append(f"| all | | {t['points']} | | {t['steps']:.3g} in all | {t['wall_seconds']:.0f} in all |")
    with open(os.path.join(out, "measurements.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(out, "measurements.json"), "w") as f:
        json.dump(results, f, indent=1, default=float)


if __name__ == "__main__":
    sys.exit(main())
