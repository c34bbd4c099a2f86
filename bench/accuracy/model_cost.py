#!/usr/bin/python3
"""What modelling only what the scene requires saves: the cost of each force term and observer.

One pre-sheared state of the reference scene (N = 1872, 1372 x d = 1 and 500 x d = 1.4,
phi = 0.55, mu = 0.5, k_n = 1e4, density 1, shear rate 0.05) is run with one term or observer
added or taken away at a time, at the same fixed time step, and the script prints the
particle-steps per second of each variant (median of --repeats runs) and its cost relative to
the full suspension scene. The fixed step keeps the comparison per step; the last column gives
the step `timestep: auto` would take for the variant, which is what a term costs per strain unit.

    bench/accuracy/model_cost.py [--thicket PATH] [--repeats 3] [--steps 4000]

Writes the table to stdout and to bench/accuracy/results/model-cost-<date>.md.
"""
import argparse
import datetime
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]
RESULTS = Path(__file__).resolve().parent / "results"

BASE_FORCES = {
    "contact": {"stiffness": 1.0e4, "friction": 0.5},
    "drag": {},
    "lubrication": {"model": "normal", "gap_min": 1.0e-3, "gap_max": 0.05},
}
EVERY = {"strain": 0.0005}  # every 100 steps at dt 1e-4 and gdot 0.05: 200 times the paper's 0.1


def variants():
    """(name, forces, observers) of each run; the first is the reference."""
    full = dict(BASE_FORCES)
    yield "suspension: contact + drag + lubrication normal", full, []
    yield "lubrication full instead of normal", {**full, "lubrication": {**full["lubrication"], "model": "full"}}, []
    yield "without lubrication (contact + drag)", {"contact": full["contact"], "drag": {}}, []
    yield "without lubrication and drag (dry contact)", {"contact": full["contact"]}, []
    yield "frictionless (mu = 0: no history kept)", {**full, "contact": {"stiffness": 1.0e4, "friction": 0.0}}, []
    yield "with critical load model (F_CLM = 1)", {**full, "contact": {**full["contact"], "critical_load": 1.0}}, []
    for observer in ("rheology", "coordination", "force_distribution", "mobilization", "force_network"):
        yield f"+ observer {observer} every 0.0005 strain", full, [{"type": observer, "every": EVERY}]
    yield "+ all five observers every 0.0005 strain", full, [
        {"type": name, "every": EVERY}
        for name in ("rheology", "coordination", "force_distribution", "mobilization", "force_network")]


def thicket_binary(path: str | None) -> Path:
    binary = Path(path or os.environ.get("THICKET", REPO / "build/release/bin/thicket"))
    if not binary.exists():
        subprocess.run(["bash", str(REPO / "scripts/ensure_dependencies.sh")], check=True)
        subprocess.run(["cmake", "--preset", "release"], cwd=REPO, check=True)
        subprocess.run(["cmake", "--build", "--preset", "release", "--target", "thicket"], cwd=REPO, check=True)
    return binary


def run(thicket: Path, scene: dict, workdir: Path, name: str) -> dict:
    scene_path = workdir / f"{name}.yaml"
    summary_path = workdir / f"{name}.summary.yaml"
    scene_path.write_text(yaml.safe_dump(scene, sort_keys=False))
    command = [str(thicket), "run", str(scene_path), "-o", str(workdir / f"{name}.h5"), "--overwrite", "--quiet",
               "--summary", str(summary_path)]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"thicket failed: {' '.join(command)}\n{result.stderr}")
    return yaml.safe_load(summary_path.read_text())


def auto_timestep(thicket: Path, scene: dict, workdir: Path) -> str:
    """The step `timestep: auto` takes for these forces (from a one-step run's summary)."""
    probe = {**scene, "integrator": {"timestep": "auto"}, "run": {"steps": 1}, "observers": []}
    summary = run(thicket, probe, workdir, "auto_probe")
    return f"{summary['run']['dt']:.3g}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--thicket", help="thicket binary (default: $THICKET or build/release/bin/thicket)")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--steps", type=int, default=4000, help="steps per timed run, at dt 1e-4")
    parser.add_argument("--workdir", default=str(REPO / "build/model-cost"))
    parser.add_argument("--no-results-file", action="store_true")
    args = parser.parse_args()
    thicket = thicket_binary(args.thicket)
    workdir = Path(args.workdir)
    workdir.mkdir(parents=True, exist_ok=True)

    # The start: pack and pre-shear to strain 1 with contacts and drag (fast), once.
    start = workdir / "presheared.h5"
    if not start.exists():
        print("pre-shearing the reference packing to strain 1 ...", flush=True)
        run(thicket, {"seed": 3, "particles": {"count": 1872, "diameters": [1.0, 1.4], "density": 1.0},
                      "volume_fraction": 0.55, "flow": {"shear_rate": 0.05},
                      "forces": {"contact": BASE_FORCES["contact"], "drag": {}},
                      "integrator": {"timestep": 4.0e-4}, "run": {"strain": 1.0}}, workdir, "presheared")

    rows = []
    reference_rate = None
    for index, (name, forces, observers) in enumerate(variants()):
        # One fixed dt for every variant compares the cost per step; with lubrication 1e-4 is
        # 0.9 tau_v, above the accepted 0.5 tau_v, which only matters for accuracy here.
        scene = {"particles": {"from": str(start), "density": 1.0}, "flow": {"shear_rate": 0.05}, "forces": forces,
                 "integrator": {"timestep": 1.0e-4, "allow_unstable": True}, "run": {"steps": args.steps}, "observers": observers}
        rates = [run(thicket, scene, workdir, f"variant{index}")["run"]["particle_steps_per_second"]
                 for _ in range(args.repeats)]
        rate = statistics.median(rates)
        reference_rate = reference_rate or rate
        rows.append((name, rate, min(rates), max(rates), reference_rate / rate, auto_timestep(thicket, scene, workdir)))
        print(f"{name}: {rate:.3g} particle-steps/s", flush=True)

    lines = [f"# Cost of each force term and observer, {datetime.datetime.now():%Y-%m-%d %H:%M}", "",
             f"- machine: {platform.node()}, {os.cpu_count()} logical CPUs; load average at the end "
             f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}",
             f"- thicket: {thicket}; command: {' '.join(sys.argv)}",
             f"- scene: N = 1872, phi = 0.55, mu = 0.5, k_n = 1e4, gdot = 0.05, pre-sheared to strain 1; "
             f"dt = 1e-4 fixed, {args.steps} steps, 1 thread, median of {args.repeats}", "",
             "| variant | particle-steps/s [min, max] | time per step relative to the first row | "
             "auto time step of the variant |", "|---|---:|---:|---:|"]
    for name, rate, low, high, relative, auto in rows:
        lines.append(f"| {name} | {rate:.3g} [{low:.3g}, {high:.3g}] | {relative:.2f} | {auto} |")
    text = "\n".join(lines) + "\n"
    print("\n" + text)
    if not args.no_results_file:
        RESULTS.mkdir(exist_ok=True)
        out = RESULTS / f"model-cost-{datetime.date.today():%Y-%m-%d}.md"
        out.write_text(text)
        print(f"written: {out}")


if __name__ == "__main__":
    main()
