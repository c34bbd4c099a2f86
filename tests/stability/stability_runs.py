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
observers do it (docs/observers.md), with two choices made for short series:
  - the error of a piece (a half, a third) is that of the whole post-warm-up series times
    sqrt(pieces): under the hypothesis tested (stationarity) the pieces are samples of the same
    process, and blocking the whole series reaches blocks twice or three times longer;
  - the error taken is the largest over the levels that still have >= 8 blocks, not the first
    plateau, because these series are too short to reach one. A 16-strain run (N = 250,
    phi = 0.5, mu = 1e-4) showed that eta_s is correlated over ~0.5-1 strain (the blocked error
    levels off only at blocks of 0.6-1.3 strain); with the 300-400 snapshots of a 3-4 strain
    window, the last level (blocks of 0.3-0.4 strain) is still ~25% short of the plateau. The 3
    combined errors are then effectively ~2.4: a false alarm in ~2% of honest runs (two-sided)
    per check. The validation cases observe 7-20 strain units and come closer to the plateau.
Two cases (gap_min_tiny, stokes_small) can afford only windows much shorter than that
correlation strain, where blocking sees only the fast noise. Their drifts are judged against the
drift of windows as long in a stationary reference run instead (compare_with_null, NULL_SIGMAS).
"""
import argparse
import copy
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
# ... and rms drifts of a stationary reference for the short windows (compare_with_null): 3, widened
# by 4/3 because the reference runs at the cheap parameters: over windows of 0.04 strain, a 0.3-strain
# run at St = 1e-3 drifted 1.4x more (rms 9.7% in eta_s) than the St = 0.1 pre-shear (6.8%).
NULL_SIGMAS = 4.0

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


def compare(series, parts, label):
    """Means of the first and last of `parts` equal pieces of `series`, and their combined error
    sqrt(e_first^2 + e_last^2) = sqrt(2 parts) x the blocked error of the whole (module doc)."""
    pieces = np.array_split(np.asarray(series), parts)
    first, last = float(np.mean(pieces[0])), float(np.mean(pieces[-1]))
    _, whole = blocked_mean(series)
    combined = math.sqrt(2 * parts) * whole
    print(f"  {label}: first {first:.5g}, last {last:.5g}, combined error {combined:.2g} "
          f"(difference {(last - first) / combined if combined > 0 else 0.0:+.2f} combined errors)")
    return first, last, combined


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


def check_stable(name, summary, out, wall, flow=True, null=None):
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
    figures = {"max_overlap": max_overlap, "mean_overlap": mean_overlap}
    checks = [("energy", energy, 3, "kinetic energy density, thirds")]
    if flow:
        checks.append(("eta_s", series["eta_s"], 2, "eta_s, halves"))
    window = series["strain"][-1] - series["strain"][0]
    allowed = SIGMAS if null is None else NULL_SIGMAS
    for key, values, parts, label in checks:
        if null is None:
            first, last, combined = compare(values, parts, label)
        else:
            first, last, combined = compare_with_null(values, parts, label, null[key], window)
        figures[key] = (first, last, combined)
        if key == "energy":  # one-sided: only growth is a failure
            assert last <= first + allowed * combined, f"{name}: kinetic energy grows: {first} -> {last}"
        else:
            assert abs(last - first) <= allowed * combined, f"{name}: eta_s not stationary: {first} vs {last}"
    if flow:
        eta = summary["rheology"]["eta_s"]
        print(f"  eta_s = {eta['mean']:.4g} +- {eta['stderr']:.2g} (summary)")
    return figures


def window_null(strain, values, window, parts):
    """The null distribution of a short window's drift, from a long stationary run: over every
    window of `window` strain in it, (mean of the last piece - mean of the first) / mean of the
    window, for `parts` pieces; returns the rms of these relative drifts."""
    strain, values = np.asarray(strain), np.asarray(values)
    spacing = np.median(np.diff(strain))
    length = int(round(window / spacing)) + 1
    # At least 10 disjoint windows, so that the rms is known to ~25% (1/sqrt(2 x 10)).
    assert length >= 2 * parts and len(values) >= 10 * length, "window_null: the reference run is too short"
    drifts = []
    for start in range(0, len(values) - length + 1):
        pieces = np.array_split(values[start:start + length], parts)
        drifts.append((np.mean(pieces[-1]) - np.mean(pieces[0])) / np.mean(values[start:start + length]))
    return float(np.sqrt(np.mean(np.square(drifts))))


def compare_with_null(series, parts, label, reference, window):
    """As compare(), with the error of a window much shorter than the stress's correlation strain
    (~0.5, module doc), where blocking cannot see the slow fluctuations: the rms relative drift
    of windows as long in a stationary reference run (window_null) times the window's mean."""
    pieces = np.array_split(np.asarray(series), parts)
    first, last = float(np.mean(pieces[0])), float(np.mean(pieces[-1]))
    combined = window_null(reference["strain"], reference["values"], window, parts) * float(np.mean(series))
    print(f"  {label}: first {first:.5g}, last {last:.5g}, rms drift of stationary windows as long "
          f"{combined:.2g} (difference {(last - first) / combined if combined > 0 else 0.0:+.2f} of it)")
    return first, last, combined


# ------------------------------------------------------------------------------------------ scenes

def suspension(count, phi, friction, *, stokes=0.1, stiffness=1.0e5, gap_min=1.0e-2, diameters=(1.0, 1.4),
               volume_ratio=None, strain=4.0, warmup=1.0, every=0.01, seed=3, timestep="auto", threads=1):
    """A dense suspension like configs/dense-frictional.yaml: contact + drag + lubrication `normal`.

    Defaults and why: St = 0.1 is the paper's reference Stokes number (docs/physics.md); k_n = 1e5
    keeps k_n / (sigma d_s) > 1000 for the stresses of these runs (docs/validation.md: 1e4 gave
    overlap shear thinning at phi = 0.55); gap_min = 1e-2 as in configs/dense-frictional.yaml
    (the auto step is 0.1 tau_v = 0.1 St gap_min / 9 and 1e-3 would cost 10x more); `timestep:
    auto`, the step a user gets. Warm-up strain 1: from the packed, affine start the trial runs
    at phi = 0.45-0.55 with mu <= 0.5 showed no drift of eta_s after strain 1 (a 16-strain run,
    module doc); at mu = 10 and phi = 0.5, eta_s was still falling at strain 2.5, so that case
    sits at phi = 0.45, and the near-jamming cases warm up for 3.
    """
    particles = {"count": count, "diameters": list(diameters)}
    if volume_ratio is not None:
        particles["volume_ratio"] = list(volume_ratio)
    return {
        "seed": seed,
        "particles": particles,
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
    """The same scene continued from an earlier run's /final/ state (docs/physics.md: the density
    and the force terms come from the new scene, the clock starts again at strain 0)."""
    scene = copy.deepcopy(scene)
    scene["particles"] = {"from": from_file}
    del scene["volume_fraction"]
    scene["run"] = {"strain": strain}
    scene["observers"] = [{"type": "rheology", "every": {"strain": every}, "after": {"strain": warmup}}]
    return scene


def presheared(thicket, workdir, scene, strain, warmup, every):
    """Shear `scene` for `strain` and return (its output file, the null reference of its
    post-warm-up rheology series for window_null). The start of a restarted case: its short
    window then begins in a sheared state, and this run tells how much a stationary suspension's
    stress and energy drift over a window as short."""
    scene = copy.deepcopy(scene)
    scene["run"] = {"strain": strain}
    scene["observers"] = [{"type": "rheology", "every": {"strain": every}, "after": {"strain": warmup}}]
    summary, out, wall = run(thicket, workdir, "preshear", scene)
    series, final, _ = read_rheology(out)
    check_finite("preshear", series, final)
    print(f"  pre-shear to strain {strain}: {summary['run']['steps']} steps, {wall:.1f} s; eta_s "
          f"{np.mean(series['eta_s']):.4g} after strain {warmup}")
    reference = {"energy": {"strain": series["strain"], "values": kinetic_energy(series["stress_kinetic"])},
                 "eta_s": {"strain": series["strain"], "values": series["eta_s"]}}
    return out, reference


def stable_case(thicket, workdir, name, scene, null=None):
    summary, out, wall = run(thicket, workdir, name, scene)
    return check_stable(name, summary, out, wall, null=null), summary


def small_pair_mass(density):
    """m_eff = m_s / 2 of two small spheres (d_s = 1): the mass of every time-step rule."""
    return density * math.pi / 6 / 2


def contact_step(density, stiffness):
    """The auto step of the contact term, t_c / 50, t_c = pi sqrt(m_eff / k_n) (docs/physics.md)."""
    return math.pi * math.sqrt(small_pair_mass(density) / stiffness) / 50


def lubrication_step(density, gap_min):
    """The auto step of `lubrication`, 0.1 tau_v, tau_v = m_eff / (6 pi eta (a/2)^2 / (gap_min a))
    = density gap_min / 9 for two small spheres (a = 1/2, eta = 1; docs/physics.md)."""
    resistance = 6 * math.pi * 0.25 ** 2 / (gap_min * 0.5)
    return 0.1 * small_pair_mass(density) / resistance


def check_timestep(name, summary, expected, rule):
    """The summary's dt is the independently computed auto step, and the facts name its rule."""
    dt = summary["run"]["dt"]
    print(f"  dt {dt:.6g}, expected {expected:.6g} ({rule}); rule: {summary['physics']['timestep_rule']}")
    # Both are the same formula in double precision: only rounding may differ.
    assert abs(dt / expected - 1) < 1e-9, f"{name}: dt {dt}, expected {expected} ({rule})"
    assert rule in summary["physics"]["timestep_rule"], f"{name}: the step is not set by the {rule}"


# ------------------------------------------------------------------------------------------- cases
# Fast cases (label `stability`, the default suite): each 1-40 s on one core of the 2-core VM
# of docs/stability.md. Validation cases (labels `validation;stability`): up to ~10 min each.
# Friction 0.5 (configs/dense-frictional.yaml) where the friction is not the extreme tested.

def below_jamming(phi, phi_j, at_most=None):
    """Print (and with at_most, check) the distance to the jamming point of the paper's Eq. 2."""
    print(f"  phi = {phi}: {phi_j - phi:.4f} below phi_J = {phi_j:.4f} (paper's Eq. 2)")
    assert phi < phi_j and (at_most is None or phi_j - phi <= at_most)


def friction_small(thicket, workdir):
    """mu = 1e-4 (practically frictionless) at phi = 0.54, 0.10 below phi_J(mu -> 0) = 0.642."""
    below_jamming(0.54, PHI_J_FRICTIONLESS)
    stable_case(thicket, workdir, "friction_small", suspension(200, 0.54, 1.0e-4, strain=5.0, warmup=1.0))


def friction_large(thicket, workdir):
    """mu = 10 at phi = 0.45, 0.094 below phi_J(mu -> infinity) = 0.544 (paper's Eq. 2)."""
    below_jamming(0.45, PHI_J_INFINITE_FRICTION)
    stable_case(thicket, workdir, "friction_large", suspension(200, 0.45, 10.0, strain=5.0, warmup=1.0))


def stiff_contacts(thicket, workdir):
    """k_n = 1e6, 100x the default 1e4: the auto step must be t_c / 50 at that stiffness.

    At St = 0.1 and gap_min = 1e-2, t_c/50 = 1.017e-5 is just below the lubrication's
    0.1 tau_v = 1.111e-5, so the contact sets the step (at the default k_n it would be 10x larger
    than that and lubrication would set it)."""
    _, summary = stable_case(thicket, workdir, "stiff_contacts",
                             suspension(200, 0.50, 0.5, stiffness=1.0e6, strain=5.0, warmup=1.0))
    check_timestep("stiff_contacts", summary, contact_step(0.1, 1.0e6), "contact time")


# The two cases below are too expensive for a window of several strain units (the stress of
# these suspensions is correlated over ~0.5-1 strain, module doc): they shear a cheap scene first
# (presheared, strain 2, of which the last 1 is sampled every 5e-4), restart from it with the
# extreme parameter, and judge the drift of the short window against the drift of windows as
# long in the cheap run (compare_with_null): a stationary suspension drifts that much anyway.
# What they test is stability on the scale of the step: an explicit integration that went
# unstable at a tiny viscous time would blow up within a few hundred steps, and the windows are
# 1e5-1e6 steps.

def gap_min_tiny(thicket, workdir, count=150, strain=0.006, preshear=(2.0, 5.0e-4)):
    """lubrication gap_min = 1e-5: tau_v = St gap_min / 9 = 1.1e-7 and the auto step 1.1e-8, so
    strain 0.006 already takes 5.4e5 steps. The first 20% of it (1.1e5 steps, 1e4 viscous
    times) is the warm-up in which the new squeeze resistance, 1000x stronger at contact, takes
    over."""
    base = suspension(count, 0.50, 0.5)
    start, null = presheared(thicket, workdir, base, preshear[0], 1.0, preshear[1])
    scene = restarted(base, start, strain, 0.2 * strain, strain / 250)
    scene["forces"]["lubrication"]["gap_min"] = 1.0e-5
    _, summary = stable_case(thicket, workdir, "gap_min_tiny", scene, null=null)
    check_timestep("gap_min_tiny", summary, lubrication_step(0.1, 1.0e-5), "viscous time")


def gap_min_tiny_implicit(thicket, workdir):
    """gap_min = 1e-5 again, with the implicit squeeze (docs/physics.md, "The implicit squeeze"):
    tau_v = 1.1e-7 now limits nothing and the contact's t_c/50 sets the step, 1e4 steps per
    strain instead of 9e7, so the case observes a window longer than stokes_large's (strain 12,
    warm-up 4) where gap_min_tiny affords 0.006. From a fresh packing the stress still rises
    slowly after strain 2 (eta_s 8.4 -> 9.7 over the halves of strain 2-10, +2.2 combined errors,
    and the kinetic energy +2.9: close to the 3 allowed), hence the longer warm-up."""
    scene = suspension(300, 0.50, 0.5, strain=12.0, warmup=4.0)
    scene["forces"]["lubrication"]["gap_min"] = 1.0e-5
    scene["forces"]["lubrication"]["squeeze"] = "implicit"
    _, summary = stable_case(thicket, workdir, "gap_min_tiny_implicit", scene)
    check_timestep("gap_min_tiny_implicit", summary, contact_step(0.1, 1.0e5), "contact time")


def stokes_small(thicket, workdir, count=150, strain=0.05, preshear=(2.0, 5.0e-4)):
    """St = 1e-3: the auto step is 0.1 tau_v = 1.1e-7 (tau_v = St gap_min / 9), 9e6 steps per
    strain. The velocities relax to the 100x lighter inertia within the drag time
    St/18 = 5.6e-5: the warm-up (the first 20% of the window, strain 0.01) is 180 of them."""
    base = suspension(count, 0.50, 0.5)
    start, null = presheared(thicket, workdir, base, preshear[0], 1.0, preshear[1])
    scene = restarted(base, start, strain, 0.2 * strain, strain / 250)
    scene["flow"]["stokes_number"] = 1.0e-3
    _, summary = stable_case(thicket, workdir, "stokes_small", scene, null=null)
    check_timestep("stokes_small", summary, lubrication_step(1.0e-3, 1.0e-2), "viscous time")


def stokes_large(thicket, workdir):
    """St = 1: inertia comparable to viscous forces. The step is set by the contact,
    t_c/50 = 1.02e-4 at k_n = 1e5 (0.1 tau_v = 1.1e-4), ~1e4 steps per strain, so the run can
    be long (strain 10, warm-up 2: inertial suspensions take longer to forget the start)."""
    _, summary = stable_case(thicket, workdir, "stokes_large",
                             suspension(300, 0.50, 0.5, stokes=1.0, strain=10.0, warmup=2.0))
    check_timestep("stokes_large", summary, contact_step(1.0, 1.0e5), "contact time")


def size_ratio_4(thicket, workdir):
    """Diameters 1 and 4, the large spheres holding 2/3 of the solid volume (volume_ratio [1, 2]:
    32 small per large, 320 + 10; at equal volumes 64:1 would need 2x the spheres for as many
    large ones), phi = 0.5. The neighbour cutoff is set by the large spheres (4 + reach + skin:
    the cell grid has 2 cells a side and is searched whole), the time step by the small pair,
    and the box (10.0) is only 1.2x the smallest allowed (8.5)."""
    stable_case(thicket, workdir, "size_ratio_4",
                suspension(330, 0.50, 0.5, diameters=(1.0, 4.0), volume_ratio=(1.0, 2.0), strain=4.0, warmup=1.0))


def pair_scene(speed, gap, forces, steps, every, box=10.0):
    """Two spheres (d = 1, density 1) in a box^3 box without flow, approaching head-on along x
    at +-speed from a gap `gap`, centred in the box."""
    left, right = box / 2 - 0.5 - gap / 2, box / 2 + 0.5 + gap / 2
    return {
        "seed": 1,
        "box": {"size": [box, box, box]},
        "particles": {"density": 1.0, "explicit": [
            {"position": [left, box / 2, box / 2], "diameter": 1.0, "velocity": [speed, 0.0, 0.0]},
            {"position": [right, box / 2, box / 2], "diameter": 1.0, "velocity": [-speed, 0.0, 0.0]},
        ]},
        "flow": {"shear_rate": 0.0},
        "forces": forces,
        "run": {"steps": steps},
        "observers": [{"type": "rheology", "every": {"steps": every}}],
    }


def pair_run(thicket, workdir, name, scene, speed, stiffness):
    """Run a pair scene; check completion, finiteness, momentum and symmetry; return the
    mechanical energy series (kinetic + k_n delta^2 / 2), its initial value, the overlaps, /final/."""
    summary, out, wall = run(thicket, workdir, name, scene)
    assert summary["run"]["status"] == "complete", f"{name}: run.status {summary['run']['status']}"
    series, final, _ = read_rheology(out)
    check_finite(name, series, final)
    volume = np.prod(scene["box"]["size"])
    overlap = series["max_overlap"]  # the one contact's delta / d_s (d_s = 1), 0 while apart
    energy = kinetic_energy(series["stress_kinetic"]) * volume + 0.5 * stiffness * overlap ** 2
    initial = 2 * 0.5 * (math.pi / 6) * speed ** 2  # two spheres of mass pi/6 at +-speed
    r = summary["run"]
    print(f"{name}: {r['steps']} steps, dt {r['dt']:.4g}, {len(energy)} snapshots, process {wall:.1f} s")
    print(f"  max overlap {overlap.max():.5g} d_s (bound {OVERLAP_BOUND}), in contact in "
          f"{np.count_nonzero(overlap > 0)} snapshots; energy initial {initial:.5g}, last {energy[-1]:.5g}, "
          f"largest rise between snapshots {np.diff(energy).max() / initial:+.2e} of the initial")
    velocity, position = final["velocity"], final["position"]
    print(f"  final x velocities {velocity[0, 0]:.6g}, {velocity[1, 0]:.6g}; |total momentum| / m "
          f"{abs(velocity.sum(axis=0)).max():.2e}; centre of mass x - box/2 {position[:, 0].mean() - volume ** (1 / 3) / 2:.2e}")
    assert 0 < overlap.max() < OVERLAP_BOUND, f"{name}: max overlap {overlap.max()}"
    # Equal spheres with opposite velocities: every force is antisymmetric, so the total momentum
    # and the displacement of the centre are round-off (1e-12 of the speed, of the box).
    assert abs(velocity.sum(axis=0)).max() <= 1e-12 * speed, f"{name}: momentum not conserved"
    assert abs(position[:, 0].mean() - scene["box"]["size"][0] / 2) <= 1e-12 * scene["box"]["size"][0], \
        f"{name}: the motion is not symmetric"
    return energy, initial, overlap, final


def two_spheres(thicket, workdir):
    """N = 2 explicit spheres (d = 1) in a 10^3 box, no flow, colliding head-on along x.

    (a) The suspension (contact k_n = 1e5 + drag + lubrication gap_min = 1e-3), from h0 = 0.02 at
    +-15. The squeeze film slows the approach by (3/2) pi eta a^2 / m_eff ln(h0/h) = 4.5 per unit
    of ln (docs/physics.md; a = 1/2, density 1): 16.6 down to h_min = 5e-4, so the pair still
    touches; in contact the lubrication at h_min damps on tau_v = 1.1e-4, 45x shorter than the
    contact time, so the contact is overdamped: the pair stops at contact and does not bounce.
    Checked: it touches within the bound, the mechanical energy never rises (drag and lubrication
    only dissipate) and ends below 1e-3 of the start, momentum zero, the motion symmetric.
    (b) A dry elastic pair (contact only, k_n = 1e4, no dashpot) at +-1 from h0 = 0.1: the
    spheres bounce back at +-1 (restitution 1), with the largest overlap v_rel sqrt(m_eff/k_n)
    = 0.0102, and the energy is conserved (velocity Verlet, 50 steps per contact time).
    """
    stiffness = 1.0e5
    forces = {"contact": {"stiffness": stiffness},
              "lubrication": {"model": "normal", "gap_min": 1.0e-3, "gap_max": 0.05}, "drag": {}}
    energy, initial, overlap, _ = pair_run(thicket, workdir, "two_spheres_suspension",
                                           pair_scene(15.0, 0.02, forces, 6000, 5), 15.0, stiffness)
    assert np.diff(energy).max() <= 0, "two_spheres_suspension: the energy rose"
    assert energy[-1] <= 1e-3 * initial, "two_spheres_suspension: the pair did not come to rest"

    stiffness = 1.0e4
    energy, initial, overlap, final = pair_run(thicket, workdir, "two_spheres_elastic",
                                               pair_scene(1.0, 0.1, {"contact": {"stiffness": stiffness}}, 1000, 1),
                                               1.0, stiffness)
    expected = 2.0 * math.sqrt(small_pair_mass(1.0) / stiffness)
    print(f"  elastic: largest overlap {overlap.max():.6g}, expected v_rel sqrt(m_eff/k_n) = {expected:.6g}; "
          f"energy between {energy.min() / initial:.6f} and {energy.max() / initial:.6f} of the initial")
    assert overlap[-1] == 0, "two_spheres_elastic: the spheres did not separate again"
    # Sampled every step at 50 steps per contact time (a half period of the spring), the peak is
    # missed by at most 1 - cos(pi/50 / 2) = 5e-4; Verlet's amplitude error is O((omega dt)^2) ~ 1e-3.
    assert abs(overlap.max() / expected - 1) <= 3e-3, "two_spheres_elastic: the largest overlap is not v sqrt(m/k)"
    # Verlet keeps a shadow energy; the true energy dips during the contact by up to
    # (omega dt)^2 / 4 = 9.9e-4 of it (omega dt = pi/50: t_c = pi/omega is 50 steps) and is
    # restored after it. Allowed: 2e-3.
    assert abs(energy / initial - 1).max() <= 2e-3, "two_spheres_elastic: the energy is not conserved"
    assert abs(final["velocity"][0, 0] + 1.0) <= 1e-3 and abs(final["velocity"][1, 0] - 1.0) <= 1e-3, \
        "two_spheres_elastic: the spheres did not bounce back at their speed"


def two_spheres_packed(thicket, workdir):
    """N = 2 packed in a cube is too small a box for the periodic pair forces: refused, with the
    key, the limit and what to change. At phi = 0.07 the cube (side 3.04) holds the two spheres
    (d = 1, 1.4) but not twice the neighbour cutoff (3.17); at phi = 0.5 not even the spheres."""
    base = {"seed": 1, "particles": {"count": 2}, "flow": {"shear_rate": 1.0},
            "forces": {"contact": {}, "lubrication": {}, "drag": {}}, "run": {"strain": 1.0}}
    refused(thicket, workdir, "box", dict(base, volume_fraction=0.07),
            ["particles.count", "a box at least 3.17 wide", "smallest side 3.03", "more particles"])
    refused(thicket, workdir, "packing", dict(base, volume_fraction=0.5),
            ["volume_fraction", "smaller than two of the largest spheres", "lower volume_fraction"])


# ------------------------------------------------------------------------------ validation cases
# Labels `validation;stability`: minutes each.

def friction_small_jamming(thicket, workdir):
    """mu = 1e-4 at phi = 0.638, 0.004 below phi_J(mu -> 0) = 0.642 (paper's Eq. 2 with Z_J = 6),
    near where the packer's 2% growth steps jam (it starts with overlaps of up to 1%). k_n = 1e6, 10x the other
    cases, because the stress is ~10x larger (eta_s ~ 100 at k_n = 1e5 gave overlaps of 3%): the
    step t_c/50 = 1.02e-5 is then still about the lubrication's 1.11e-5, so it costs nothing."""
    below_jamming(0.638, PHI_J_FRICTIONLESS, at_most=0.005)
    stable_case(thicket, workdir, "friction_small_jamming",
                suspension(500, 0.638, 1.0e-4, stiffness=1.0e6, strain=20.0, warmup=3.0))


def friction_large_jamming(thicket, workdir):
    """mu = 10 at phi = 0.540, 0.004 below phi_J(mu -> infinity) = 0.544 (Eq. 2 with Z_J = 4).
    The stress builds up over the first ~2 strain units (eta_s from 15 to ~200 at N = 300 in a
    trial), so the warm-up is 3; k_n = 1e6 as in friction_small_jamming."""
    below_jamming(0.540, PHI_J_INFINITE_FRICTION, at_most=0.005)
    stable_case(thicket, workdir, "friction_large_jamming",
                suspension(500, 0.540, 10.0, stiffness=1.0e6, strain=20.0, warmup=3.0))


def gap_min_tiny_long(thicket, workdir):
    """gap_min_tiny over strain 0.1 (9e6 steps), judged against the drift of such windows in a
    pre-shear of strain 5 (4 sampled every 5e-4)."""
    gap_min_tiny(thicket, workdir, count=150, strain=0.1, preshear=(5.0, 5.0e-4))


def stokes_small_long(thicket, workdir):
    """stokes_small over strain 0.5 (4.5e6 steps), against a pre-shear of strain 9 (8 sampled
    every 2e-3: twenty windows of 0.4)."""
    stokes_small(thicket, workdir, count=150, strain=0.5, preshear=(9.0, 2.0e-3))


def large_system(thicket, workdir):
    """N = 50 000 (36 645 + 13 355) at phi = 0.5, mu = 0.5, 2 threads. At St = 0.1 the step (1.1e-5) would need
    ~15 min per strain unit on the 2-core VM, so this case takes St = 1 and gap_min = 0.04:
    the step is then the contact's t_c/50 = 1.02e-4 at k_n = 1e5 (0.1 tau_v = 4.4e-4), ~1e4
    steps per strain; strain 1.5 with the last 1.0 observed every 0.01. The box is 42.5 d_s wide:
    the neighbour grid, the Lees-Edwards images and the spatial order at a size the other cases
    do not reach; at this N the stress fluctuates ~15x less than at N = 250, so the drift checks
    are the sharpest of all cases."""
    stable_case(thicket, workdir, "large_system",
                suspension(50000, 0.50, 0.5, stokes=1.0, gap_min=0.04, strain=1.5, warmup=0.5, threads=2))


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
