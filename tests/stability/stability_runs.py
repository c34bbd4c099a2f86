#!/usr/bin/python3
"""Stability at the extremes of parameter space (ctest label `stability`; the long cases also `validation`).

  stability_runs.py CASE --thicket BIN --workdir DIR

Each case writes a scene, runs `thicket run SCENE -o OUT.h5 --summary S.yaml --quiet`, reads the
HDF5 file (h5py) and the summary (yaml), prints the figures it checked (they go into
docs/stability.md) and fails when the run is not stable, or, for a scene thicket must refuse, when
the refusal does not name the key and the limit.

"Stable" means (check_stable below):
  1. the run completes (summary run.status: complete, exit code 0);
  2. no NaN or infinity in the rheology series and in /final/ (mean_overlap alone may be NaN: it
     is undefined for a snapshot without contacts, docs/observers.md);
  3. the largest overlap of every snapshot is below the blow-up bound, 0.1 of the smaller
     diameter (docs/physics.md, "Blow-up protection"; max_overlap is delta/d_s, and d_s <= the
     pair's smaller diameter, so max_overlap < 0.1 is at least as strict), and the mean overlap
     is in the hard-sphere regime, <= 0.02 d_s (the paper's target is ~1%; twice that leaves room
     for the fluctuations of the mean);
  4. the fluctuation kinetic energy (1/V) sum m |v - u_inf|^2 / 2 = -tr(sigma_kinetic)/2 does not
     grow: its mean over the last third of the post-warm-up series is not above that of the first
     third by more than 3 combined standard errors;
  5. the stress is stationary: the means of eta_s over the first and second halves of the
     post-warm-up series agree within 3 combined standard errors.
The standard errors are blocked (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461 (1989)), as the
observers do it (docs/observers.md), but taking the largest error over the levels that still
have >= 8 blocks instead of the first plateau: the series here are short (100-300 points per
half), the plateau is often not reached, and the largest level is then the least biased (too
small errors would make these checks fail on honest fluctuations). 3 standard errors: a false
alarm for an honest Gaussian mean in 0.3% (two-sided) or 0.1% (one-sided) of the cases.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import time

import h5py
import numpy as np
import yaml

OVERLAP_BOUND = 0.1      # blow-up guard: delta <= 0.1 x the smaller diameter (docs/physics.md)
HARD_SPHERE_MEAN = 0.02  # mean overlap / d_s of the hard-sphere regime (paper ~0.01, x2 margin)
SIGMAS = 3.0             # combined standard errors allowed in the drift and stationarity checks

# Jamming points from the paper's Eq. 2, phi_J = Z_J / (Z_J + 2q) with q = 1.676, at the
# isostatic contact numbers Z_J = 6 (frictionless, mu -> 0) and Z_J = 4 (mu -> infinity).
Q = 1.676
PHI_J_FRICTIONLESS = 6 / (6 + 2 * Q)  # 0.6416
PHI_J_INFINITE_FRICTION = 4 / (4 + 2 * Q)  # 0.5441


# ----------------------------------------------------------------------------------------- running

def run(thicket, workdir, name, scene, extra=()):
    """Run a scene (a dict), return (summary, output file path, process wall seconds)."""
    path = os.path.join(workdir, f"{name}.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(scene, f, sort_keys=False)
    out, summary = os.path.join(workdir, f"{name}.h5"), os.path.join(workdir, f"{name}.summary.yaml")
    command = [thicket, "run", path, "-o", out, "--overwrite", "--summary", summary, "--quiet", *extra]
    print("$", " ".join(command), flush=True)
    started = time.monotonic()
    result = subprocess.run(command, capture_output=True, text=True)
    wall = time.monotonic() - started
    sys.stdout.write(result.stdout)
    sys.stderr.write(result.stderr)
    assert result.returncode == 0, f"{name}: thicket run exited with {result.returncode}: {result.stderr.strip()}"
    with open(summary) as f:
        return yaml.safe_load(f), out, wall


def refused(thicket, workdir, name, scene, must_name):
    """Run a scene thicket must refuse; return its message. must_name: strings stderr must hold."""
    path = os.path.join(workdir, f"{name}.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(scene, f, sort_keys=False)
    out, summary = os.path.join(workdir, f"{name}.h5"), os.path.join(workdir, f"{name}.summary.yaml")
    command = [thicket, "run", path, "-o", out, "--summary", summary, "--quiet"]
    print("$", " ".join(command), flush=True)
    result = subprocess.run(command, capture_output=True, text=True)
    message = result.stderr.strip()
    print(f"{name}: exit code {result.returncode}, message:\n  {message}")
    assert result.returncode != 0, f"{name}: expected a refusal, the run exited with 0"
    # Refused before any work: no output file and no summary were written.
    assert not os.path.exists(out), f"{name}: refused, but {out} was written"
    assert not os.path.exists(summary), f"{name}: refused, but {summary} was written"
    for text in must_name:
        assert text in message, f"{name}: the refusal does not name {text!r}: {message}"
    return message


# ------------------------------------------------------------------------------------- statistics

def blocked_mean(x):
    """Mean and blocked standard error (largest over the levels with >= 8 blocks; module doc)."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    mean = float(np.mean(x))
    if n < 8:
        return mean, float(np.std(x, ddof=1) / math.sqrt(n)) if n > 1 else math.nan
    error = 0.0
    blocks = x
    while len(blocks) >= 8:
        c0 = np.mean((blocks - mean) ** 2)
        error = max(error, math.sqrt(c0 / (len(blocks) - 1)))
        even = len(blocks) // 2 * 2
        blocks = 0.5 * (blocks[0:even:2] + blocks[1:even:2])
    return mean, error


def compare(name, series, parts, label):
    """Split `series` into `parts` equal pieces; return (first, last) blocked means with errors."""
    pieces = np.array_split(np.asarray(series), parts)
    (m1, e1), (m2, e2) = blocked_mean(pieces[0]), blocked_mean(pieces[-1])
    combined = math.hypot(e1, e2)
    print(f"  {label}: first {m1:.5g} +- {e1:.2g}, last {m2:.5g} +- {e2:.2g} "
          f"(difference {(m2 - m1) / combined if combined > 0 else 0.0:+.2f} combined errors)")
    return (m1, e1), (m2, e2), combined


# ----------------------------------------------------------------------------------------- checks

def read_rheology(out):
    with h5py.File(out, "r") as f:
        assert f.attrs["status"] == "complete", f"{out}: status {f.attrs['status']}"
        group = f["observers/rheology"]
        series = {key: group[key][()] for key in group if isinstance(group[key], h5py.Dataset)
                  and group[key].dtype.kind == "f"}
        final = {key: f["final"][key][()] for key in ("position", "velocity", "angular_velocity")}
        facts = dict(f["facts"].attrs)
    return series, final, facts


def kinetic_energy(stress_kinetic):
    """(1/V) sum m |v - u_inf|^2 / 2 = -tr(sigma_kinetic)/2 (columns xx, yy, zz, xy, xz, yz)."""
    return -0.5 * (stress_kinetic[:, 0] + stress_kinetic[:, 1] + stress_kinetic[:, 2])


def check_finite(name, series, final):
    for key, values in series.items():
        if key.startswith("mean_overlap") or key.endswith("_mean") or key.endswith("_stderr"):
            continue
        assert np.all(np.isfinite(values)), f"{name}: non-finite values in rheology/{key}"
    for key, values in final.items():
        assert np.all(np.isfinite(values)), f"{name}: non-finite values in /final/{key}"


def check_stable(name, summary, out, wall, flow=True):
    """The checks 1-5 of the module doc; returns the figures for docs/stability.md."""
    assert summary["run"]["status"] == "complete", f"{name}: run.status {summary['run']['status']}"
    series, final, facts = read_rheology(out)
    check_finite(name, series, final)
    r = summary["run"]
    print(f"{name}: {r['particles']} particles, {r['steps']} steps, dt {r['dt']:.4g}, strain {r['final_strain']:.4g}, "
          f"{len(series['strain'])} snapshots, run {r['wall_seconds']:.1f} s, process {wall:.1f} s")
    print(f"  timestep_rule: {facts.get('timestep_rule')}")
    max_overlap = float(np.max(series["max_overlap"]))
    defined = series["mean_overlap"][np.isfinite(series["mean_overlap"])]
    mean_overlap = float(np.mean(defined)) if len(defined) else 0.0
    print(f"  max overlap {max_overlap:.4g} d_s (bound {OVERLAP_BOUND}: {max_overlap / OVERLAP_BOUND:.1%} of it), "
          f"mean overlap {mean_overlap:.4g} d_s (hard-sphere target <= {HARD_SPHERE_MEAN})")
    assert max_overlap < OVERLAP_BOUND, f"{name}: max overlap {max_overlap} beyond the bound {OVERLAP_BOUND}"
    assert mean_overlap <= HARD_SPHERE_MEAN, f"{name}: mean overlap {mean_overlap} above {HARD_SPHERE_MEAN}"

    energy = kinetic_energy(series["stress_kinetic"])
    (e1, _), (e3, _), combined = compare(name, energy, 3, "kinetic energy density, thirds")
    assert e3 <= e1 + SIGMAS * combined, f"{name}: kinetic energy grows: {e1} -> {e3} (> {SIGMAS} errors)"
    figures = {"max_overlap": max_overlap, "mean_overlap": mean_overlap, "energy": (e1, e3, combined)}
    if flow:
        (s1, _), (s2, _), combined = compare(name, series["eta_s"], 2, "eta_s, halves")
        assert abs(s2 - s1) <= SIGMAS * combined, f"{name}: eta_s not stationary: {s1} vs {s2} (> {SIGMAS} errors)"
        figures["eta_s"] = (s1, s2, combined)
        eta = summary["rheology"]["eta_s"]
        print(f"  eta_s = {eta['mean']:.4g} +- {eta['stderr']:.2g} (summary)")
    return figures


# ------------------------------------------------------------------------------------------ scenes

def suspension(count, phi, friction, *, stokes=0.1, stiffness=1.0e5, gap_min=1.0e-2, diameters=(1.0, 1.4),
               strain=4.0, warmup=1.0, every=0.01, seed=3, timestep="auto", threads=1):
    """A dense suspension like configs/dense-frictional.yaml: contact + drag + lubrication `normal`.

    Defaults and why: St = 0.1 is the paper's reference Stokes number (docs/physics.md); k_n = 1e5
    keeps k_n / (sigma d_s) > 1000 for the stresses of these runs (docs/validation.md: 1e4 gave
    overlap shear thinning at phi = 0.55); gap_min = 1e-2 as in configs/dense-frictional.yaml
    (the auto step is 0.1 tau_v = 0.1 St gap_min / 9 and 1e-3 would cost 10x more); `timestep:
    auto`, the step a user gets. Warm-up strain 1 covers the start-up transient from the packed,
    affine initial state (the stress overshoot is over by strain ~0.5 at these phi).
    """
    return {
        "seed": seed,
        "particles": {"count": count, "diameters": list(diameters)},
        "volume_fraction": phi,
        "flow": {"shear_rate": 1.0, "stokes_number": stokes},
        "forces": {
            "contact": {"stiffness": stiffness, "friction": friction},
            "lubrication": {"model": "normal", "gap_min": gap_min, "gap_max": 0.05},
            "drag": {},
        },
        "integrator": {"timestep": timestep, "threads": threads},
        "run": {"strain": strain},
        "observers": [{"type": "rheology", "every": {"strain": every}, "after": {"strain": warmup}}],
    }


def restarted(scene, from_file, strain, warmup, every):
    """The same scene continued from an earlier run's /final/ state, for a short window."""
    scene = dict(scene)
    particles = {"from": from_file}
    scene["particles"] = particles
    del scene["volume_fraction"]
    scene["run"] = {"strain": strain}
    scene["observers"] = [{"type": "rheology", "every": {"strain": every}, "after": {"strain": warmup}}]
    return scene


def stable_case(thicket, workdir, name, scene):
    summary, out, wall = run(thicket, workdir, name, scene)
    return check_stable(name, summary, out, wall)


# ------------------------------------------------------------------------------------------- cases
# Fast cases (label `stability`, default suite): each well under 40 s on one core.

def friction_small(thicket, workdir):
    """mu = 1e-4 (practically frictionless) at phi = 0.50, 0.14 below phi_J(mu -> 0) = 0.642."""
    stable_case(thicket, workdir, "friction_small", suspension(250, 0.50, 1.0e-4, strain=5.0, warmup=2.0))


def friction_large(thicket, workdir):
    """mu = 10 at phi = 0.50, 0.044 below phi_J(mu -> infinity) = 0.544 (paper's Eq. 2)."""
    stable_case(thicket, workdir, "friction_large", suspension(250, 0.45, 10.0, strain=5.0, warmup=2.0))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("case")
    parser.add_argument("--thicket", required=True)
    parser.add_argument("--workdir", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.workdir, ignore_errors=True)
    os.makedirs(args.workdir)
    started = time.monotonic()
    globals()[args.case](os.path.abspath(args.thicket), args.workdir)
    print(f"{args.case}: passed ({time.monotonic() - started:.1f} s)")


if __name__ == "__main__":
    main()
