#!/usr/bin/python3
"""End-to-end tests of scripts/paper_figures.py on a tiny real sweep (docs/reproduction.md).

  paper_figures_tests.py CASE --thicket BIN --source DIR --workdir DIR

The sweep is far too small and short for physics (60 spheres, 0.4 strain units): the cases check
that the script reads a sweep as `thicket sweep` writes it, draws every figure, and that its
tables hold what the points measured, not that the numbers agree with the paper.
"""
import json
import os
import subprocess

import case_runner
import yaml

BASE = """\
accuracy: fast
seed: 3
particles: {count: 60, diameters: [1.0, 1.4], density: 0.04}
volume_fraction: 0.55
flow: {shear_rate: 1.0}
forces:
  contact: {friction: 0.5}
  lubrication: {gap_min: 1.0e-2}
  drag: {}
integrator: {timestep: auto}
run: {strain: 0.4}
observers:
  - {type: rheology, every: {strain: 0.02}, after: {strain: 0.1}}
  - {type: coordination, every: {strain: 0.02}, after: {strain: 0.1}}
  - {type: force_distribution, every: {strain: 0.05}, after: {strain: 0.1}, bins: 12, theta_max: 4.0,
     run_normalised: true}
  - {type: force_distribution, name: contact_only, normal_force: contact, every: {strain: 0.05},
     after: {strain: 0.1}, bins: 12, theta_max: 4.0}
  - {type: mobilization, every: {strain: 0.05}, after: {strain: 0.1}}
"""

SWEEP = """\
base: base.yaml
output: points
grid:
  - {forces.contact.friction: [1.0e-4, 10.0], volume_fraction: [0.50, 0.53, 0.55, 0.56]}
  - {volume_fraction: [0.54], forces.contact.critical_load: [1.0, 10.0, 100.0]}
"""

FIGURES = ["fig1a.png", "fig1b.png", "fig2.png", "fig3.png", "fig4a.png", "fig4b.png", "fig4c.png", "figS6.png"]


class Context:
    def __init__(self, thicket, source, workdir):
        self.thicket = thicket
        self.script = os.path.join(source, "scripts", "paper_figures.py")
        self.workdir = workdir

    def path(self, *names):
        return os.path.join(self.workdir, *names)

    def sweep(self, sweep=SWEEP):
        for name, text in [("base.yaml", BASE), ("sweep.yaml", sweep)]:
            with open(self.path(name), "w") as f:
                f.write(text)
        result = subprocess.run([self.thicket, "sweep", self.path("sweep.yaml"), "--jobs", "2"],
                                capture_output=True, text=True, timeout=280)
        check(result.returncode == 0, result.stdout + result.stderr)
        return self.path("points", "index.yaml")

    def figures(self, *args):
        return subprocess.run(["/usr/bin/python3", self.script, *args, "--thicket", self.thicket],
                              capture_output=True, text=True, timeout=280)


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def draws_every_figure_and_tables_of_what_the_points_measured(ctx):
    index = ctx.sweep()
    result = ctx.figures(index, "-o", ctx.path("figures"))
    print(result.stdout, result.stderr)
    # Fits of so short a sweep may fail (exit 2, said on stderr); the figures are drawn anyway.
    check(result.returncode in (0, 2), f"exit {result.returncode}")
    for name in FIGURES + ["table1.md", "measurements.md", "measurements.json"]:
        path = ctx.path("figures", name)
        check(os.path.isfile(path) and os.path.getsize(path) > 0, f"{name} missing or empty")
        check(path in result.stdout, f"{name} not announced")
    with open(ctx.path("figures", "fig1a.png"), "rb") as f:
        check(f.read(8) == b"\x89PNG\r\n\x1a\n", "fig1a.png is not a PNG")
    results = json.load(open(ctx.path("figures", "measurements.json")))
    check(results["points"] == 11 and results["particles"] == [60], results)
    check(sorted(results["mu"]) == ["0.0001", "10"], sorted(results["mu"]))
    check(len(results["clm"]["rows"]) == 3, results["clm"])

    # The viscosity fit's input is the points' own summaries: compare with the sweep's table as
    # `thicket fit` reads it from the index, an independent path through the same outputs.
    listing = yaml.safe_load(open(index))
    expected = {}
    for point in listing["points"]:
        s = point["set"]
        if "forces.contact.critical_load" in s or s.get("forces.contact.friction") != 10.0:
            continue
        summary = yaml.safe_load(open(ctx.path("points", point["summary"])))
        expected[float(s["volume_fraction"])] = summary["rheology"]["eta_s"]["mean"]
    rows = [line.split(",") for line in open(ctx.path("figures", "fits", "viscosity_mu10.csv")).read().split()[1:]]
    got = {float(r[0]): float(r[1]) for r in rows}
    check(got.keys() == expected.keys(), (got, expected))
    check(all(abs(got[k] - expected[k]) <= 1e-12 * abs(expected[k]) for k in got), (got, expected))
    fitted = results["mu"]["10"]
    if fitted["phi_J"] == fitted["phi_J"]:
        direct = yaml.safe_load(subprocess.run(
            [ctx.thicket, "fit", "viscosity", ctx.path("figures", "fits", "viscosity_mu10.csv")],
            capture_output=True, text=True, check=True).stdout)
        check(abs(direct["phi_J"]["value"] - fitted["phi_J"]) <= 1e-9, (direct, fitted))
    # The CLM rows: sigma* = F_CLM / (1.5 pi d^2) with d = 1 and sigma the measured shear stress.
    for row in results["clm"]["rows"]:
        check(abs(row["sigma_over_sigma_star"] * row["critical_load"] / (1.5 * 3.141592653589793) - row["sigma"])
              <= 1e-9 * abs(row["sigma"]), row)
    table = open(ctx.path("figures", "table1.md")).read()
    check("| thicket, mu = 0.0001, contact force only |" in table, table)
    check("| thicket, mu = 0.0001 |" in table and "| paper, mu = 1e-4 | 1.12 | 0.54 | 33.0 | 1.0 |" in table, table)


def exported_data_redraws_the_same_tables(ctx):
    """--export writes the points as data (summaries and P(theta) means, no HDF5 file), and the
    script run on that data alone writes the same tables and numbers as on the sweep."""
    index = ctx.sweep()
    first = ctx.figures(index, "-o", ctx.path("from_sweep"), "--export", ctx.path("data"))
    check(first.returncode in (0, 2), first.stderr)
    exported = os.listdir(ctx.path("data"))
    check("index.yaml" in exported and not any(name.endswith(".h5") for name in exported), exported)
    check(sum(name.endswith(".json") for name in exported) == 11, exported)
    second = ctx.figures(ctx.path("data", "index.yaml"), "-o", ctx.path("from_data"))
    check(second.returncode == first.returncode, second.stderr)
    for name in ("table1.md", "measurements.md", "measurements.json"):
        a = open(ctx.path("from_sweep", name)).read()
        b = open(ctx.path("from_data", name)).read()
        check(a == b, f"{name} differs between the sweep and its exported data")
    check(os.path.isfile(ctx.path("from_data", "fig4a_run.png")), "no run-normalised Fig. 4a")
    check("run-normalised" in open(ctx.path("from_data", "table1.md")).read(), "no run-normalised rows in Table 1")


def a_point_its_rule_stopped_is_named_among_those_left_out(ctx):
    """A point whose stiffness rule ended the warm-up at its bound (off_target: stop) has nothing
    averaged: it is in no fit, but named with its k_n among the points left out, as one that ran
    on would be; its exported entry keeps its status, and the data redraws the same tables."""
    # k_n held at 1e8, far stiffer than the rule of `accuracy: fast` (a mean overlap of 1e-3 d_s) wants here.
    stopped = ("  - {forces.contact.friction: [10.0], volume_fraction: [0.52], forces.contact.auto_stiffness.initial: [1.0e8],\n"
               "     forces.contact.auto_stiffness.smallest: [1.0e8], forces.contact.auto_stiffness.off_target: [stop]}\n")
    index = ctx.sweep(SWEEP + stopped)
    listing = yaml.safe_load(open(index))
    status = listing["points"][-1]["status"]
    check(status.startswith("stopped: ") and "at its bound 1e+08" in status, status)
    first = ctx.figures(index, "-o", ctx.path("from_sweep"), "--export", ctx.path("data"))
    check(first.returncode in (0, 2), first.stderr)
    results = json.load(open(ctx.path("from_sweep", "measurements.json")))
    check(results["points"] == 11, results["points"])
    left_out = [j for j in results["jammed"] if j["mu"] == 10.0 and j["phi"] == 0.52]
    check(len(left_out) == 1 and left_out[0]["stiffness"] == 1e8 and "stopped" in left_out[0]["why"], results["jammed"])
    check("phi = 0.52 (k_n 1e+08: k_n at its bound" in open(ctx.path("from_sweep", "measurements.md")).read(),
          "the stopped point is not named in measurements.md")
    exported = yaml.safe_load(open(ctx.path("data", "index.yaml")))["points"]
    check(exported[-1]["status"] == status, exported[-1])
    second = ctx.figures(ctx.path("data", "index.yaml"), "-o", ctx.path("from_data"))
    check(second.returncode == first.returncode, second.stderr)
    for name in ("measurements.md", "measurements.json"):
        check(open(ctx.path("from_sweep", name)).read() == open(ctx.path("from_data", name)).read(),
              f"{name} differs between the sweep and its exported data")


def same_points_as_keeps_only_the_points_another_index_repeats(ctx):
    """--same-points-as keeps the points of the same friction, volume fraction, critical load and
    Stokes number as a point of the other index (e.g. the 500-sphere counterparts of a finite-size
    set), and no others; with nothing in common it stops."""
    index = ctx.sweep()
    listing = yaml.safe_load(open(index))
    plain = [p for p in listing["points"] if "forces.contact.critical_load" not in p["set"]]
    at_055 = [p for p in plain if p["set"]["volume_fraction"] == 0.55]
    check(len(at_055) == 2, at_055)
    # A point at 0.56 whose summary says another Stokes number: the same grid values, not the same point.
    other = next(p for p in plain if p["set"]["volume_fraction"] == 0.56)
    summary = yaml.safe_load(open(ctx.path("points", other["summary"])))
    summary["physics"]["stokes_number"] = "0.0025"
    with open(ctx.path("points", "other-st.summary.yaml"), "w") as f:
        yaml.safe_dump(summary, f)
    like = at_055 + [dict(other, name="other-st", summary="other-st.summary.yaml")]
    with open(ctx.path("points", "like.yaml"), "w") as f:
        yaml.safe_dump({"points": like}, f)
    result = ctx.figures(index, "--same-points-as", ctx.path("points", "like.yaml"), "-o", ctx.path("same"))
    check(result.returncode in (0, 2), result.stderr)
    results = json.load(open(ctx.path("same", "measurements.json")))
    check(results["points"] == 2 and sorted(results["mu"]) == ["0.0001", "10"], results)
    with open(ctx.path("points", "unlike.yaml"), "w") as f:
        yaml.safe_dump({"points": like[2:]}, f)
    result = ctx.figures(index, "--same-points-as", ctx.path("points", "unlike.yaml"), "-o", ctx.path("none"))
    check(result.returncode == 1 and "no point in common" in result.stderr, result.stderr)


def refuses_what_is_not_a_sweep_index(ctx):
    result = ctx.figures(ctx.path("missing.yaml"))
    check(result.returncode == 1 and "no such sweep index" in result.stderr, result.stderr)
    with open(ctx.path("scene.yaml"), "w") as f:
        f.write(BASE)
    result = ctx.figures(ctx.path("scene.yaml"))
    check(result.returncode == 1 and "not a sweep index" in result.stderr, result.stderr)


if __name__ == "__main__":
    case_runner.main(globals(), Context)
