#!/usr/bin/python3
"""Validation runs of the physics against known rheology (ctest label `validation`).

  validation_runs.py CASE --thicket BIN --workdir DIR

Each case runs real scenes through the `thicket` command, reads the summary, prints the figures
(they go into docs/validation.md) and fails if they miss the target.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys

import yaml


def run(thicket, workdir, name, scene_text, extra=()):
    scene = os.path.join(workdir, f"{name}.yaml")
    with open(scene, "w") as f:
        f.write(scene_text)
    out, summary = os.path.join(workdir, f"{name}.h5"), os.path.join(workdir, f"{name}.summary.yaml")
    command = [thicket, "run", scene, "-o", out, "--overwrite", "--summary", summary, "--quiet", *extra]
    print("$", " ".join(command), flush=True)
    subprocess.run(command, check=True)
    with open(summary) as f:
        return yaml.safe_load(f)


def report(name, summary, keys):
    run = summary["run"]
    print(f"{name}: {run['steps']} steps, dt {run['dt']:.3g}, {run['wall_seconds']:.1f} s, "
          f"{run['particle_steps_per_second']:.3g} particle-steps/s")
    for key in keys:
        group, quantity = key.split(".", 1)
        value = summary[group][quantity]
        print(f"  {key} = {value['mean']:.5g} +- {value['stderr']:.2g} ({value['samples']} samples)")


DILUTE = """\
seed: 11
particles: {count: 400, diameters: [1.0, 1.4]}
volume_fraction: 0.05
flow: {shear_rate: 1.0, stokes_number: 0.05}
forces:
  contact: {stiffness: 1.0e4}
  lubrication: {model: normal, gap_min: 1.0e-3, gap_max: 0.05}
  drag: {}
run: {strain: 4.0}
observers:
  - {type: rheology, every: {strain: 0.02}, after: {strain: 1.0}}
"""


def dilute_viscosity(thicket, workdir):
    """Einstein: eta_s = 1 + 2.5 phi for a dilute suspension (phi = 0.05), within 3%."""
    summary = run(thicket, workdir, "dilute", DILUTE)
    report("dilute phi=0.05", summary, ["rheology.eta_s", "rheology.eta_s_contact", "rheology.eta_s_lubrication"])
    eta = summary["rheology"]["eta_s"]["mean"]
    expected = 1 + 2.5 * 0.05
    print(f"  Einstein 1 + 2.5 phi = {expected}; relative difference {abs(eta / expected - 1):.2%}")
    assert abs(eta / expected - 1) <= 0.03, f"eta_s = {eta}, Einstein {expected}: beyond 3%"


# Dense frictional suspension at two shear rates 4x apart, same particles (density, stiffness):
# St = rho gdot d^2 / eta_f is 0.04 and 0.01. Lubrication regularised at gap_min = 0.01 (the
# explicit step at gap_min = 1e-3 would cost 10x more; see docs/validation.md), fixed step at
# 0.5 tau_v. Rate independence of eta_s within 10% is the target. It needs hard spheres,
# k_n >> sigma d_s at both rates: with k_n = 1e4 (k_n / sigma d_s = 200 at gdot = 1) eta_s was
# 42% lower at the higher rate, the overlap shear thinning the paper warns of; k_n = 1e5 keeps
# k_n / (sigma d_s) above 1000, and t_c/50 = 2e-5 stays near the lubrication step.
DENSE = """\
seed: 5
particles: {{count: 500, diameters: [1.0, 1.4], density: 0.04}}
volume_fraction: 0.55
flow: {{shear_rate: {rate}}}
forces:
  contact: {{stiffness: 1.0e5, friction: 1.0}}
  lubrication: {{model: normal, gap_min: 1.0e-2, gap_max: 0.05}}
  drag: {{}}
integrator: {{timestep: {dt}}}
run: {{strain: {strain}}}
observers:
  - {{type: rheology, every: {{strain: 0.01}}, after: {{strain: {warmup}}}}}
  - {{type: coordination, every: {{strain: 0.01}}, after: {{strain: {warmup}}}}}
"""


def tau_v_small_pair(density, gap_min, eta=1.0):
    """m_eff / squeeze coefficient at h_min for two small spheres (d = 1): physics.md."""
    a = 0.5
    m = density * 4.0 / 3.0 * math.pi * a ** 3
    coefficient = 6 * math.pi * eta * (a * a / (2 * a)) ** 2 / (gap_min * a)
    return (m / 2) / coefficient


def rate_independence(thicket, workdir):
    tau = tau_v_small_pair(0.04, 1e-2)
    results = {}
    for rate in (1.0, 0.25):
        summary = run(thicket, workdir, f"dense_rate{rate}",
                      DENSE.format(rate=rate, dt=0.5 * tau, strain=8.0, warmup=2.0))
        report(f"dense phi=0.55 mu=1 gdot={rate}", summary,
               ["rheology.eta_s", "rheology.eta_s_contact", "rheology.eta_s_lubrication", "coordination.Z"])
        results[rate] = summary["rheology"]["eta_s"]
    a, b = results[1.0], results[0.25]
    difference = abs(a["mean"] / b["mean"] - 1)
    combined = math.hypot(a["stderr"] / a["mean"], b["stderr"] / b["mean"])
    print(f"  eta_s(gdot=1) / eta_s(gdot=0.25) - 1 = {difference:.2%} (combined relative error {combined:.2%})")
    assert difference <= 0.10, f"eta_s differs by {difference:.1%} between rates 4x apart (> 10%)"


# Compression under shear (docs/physics.md, "Reaching jamming") against the same volume
# fraction packed directly: frictionless (mu = 1e-4), 500 spheres, phi = 0.62 (0.02-0.03 below
# jamming), k_n = 1e7 (mean overlap 7.7e-5 d_s there, max 4e-4). The compressed
# run starts from a packing at 0.57 and reaches 0.62 at strain 1 (0.05 per strain); both
# average over strain 2 to 8 (6 strain units, the reduced reproduction's averaging).
NEAR_JAMMING = """\
seed: 7
particles: {{count: 500, diameters: [1.0, 1.4], density: 0.04}}
volume_fraction: 0.62
{compression}flow: {{shear_rate: 1.0}}
forces:
  contact: {{stiffness: 1.0e7, friction: 1.0e-4}}
  lubrication: {{model: full, gap_min: 1.0e-2, gap_max: 0.1}}
  drag: {{}}
integrator: {{timestep: auto, safety: 5}}
run: {{strain: 8.0}}
observers:
  - {{type: rheology, every: {{strain: 0.02}}, after: {{strain: 2.0}}}}
  - {{type: coordination, every: {{strain: 0.02}}, after: {{strain: 2.0}}}}
  - {{type: force_distribution, every: {{strain: 0.1}}, after: {{strain: 2.0}}, bins: 60}}
"""


def compression_matches_direct_packing(thicket, workdir):
    """The compressed state has the asked-for phi and the statistics of the directly packed one:
    eta_s, Z, Z without rattlers and <theta^2> within 3 combined standard errors."""
    direct = run(thicket, workdir, "direct", NEAR_JAMMING.format(compression=""))
    compressed = run(thicket, workdir, "compressed",
                     NEAR_JAMMING.format(compression="compression: {start: 0.57, rate: 0.05}\n"))
    assert float(compressed["physics"]["volume_fraction"]) == 0.62, compressed["physics"]["volume_fraction"]
    keys = ["rheology.eta_s", "coordination.Z", "coordination.Z_without_rattlers",
            "force_distribution.theta_second_moment", "rheology.mean_overlap", "rheology.max_overlap"]
    report("direct phi=0.62", direct, keys)
    report("compressed 0.57 -> 0.62", compressed, keys)
    failures = []
    for key in keys[:4]:
        group, quantity = key.split(".", 1)
        a, b = direct[group][quantity], compressed[group][quantity]
        combined = math.hypot(a["stderr"], b["stderr"])
        print(f"  {key}: direct - compressed = {a['mean'] - b['mean']:.4g} ({(a['mean'] - b['mean']) / combined:+.2f} "
              f"combined standard errors)")
        if abs(a["mean"] - b["mean"]) > 3 * combined:
            failures.append(key)
    assert compressed["rheology"]["max_overlap"]["mean"] < 0.1, "overlaps beyond the guard's bound"
    assert not failures, f"compressed and direct differ beyond 3 combined standard errors in {failures}"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("case")
    parser.add_argument("--thicket", required=True)
    parser.add_argument("--workdir", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.workdir, ignore_errors=True)
    os.makedirs(args.workdir)
    globals()[args.case](os.path.abspath(args.thicket), args.workdir)
    print(f"{args.case}: passed")


if __name__ == "__main__":
    main()
