#!/usr/bin/python3
"""Scaling benchmark of thicket: particle-steps per second and memory per particle against N.

For each N the script runs `thicket run` once (or --repeats times) in a fresh process on a dry
frictional scene (bidisperse d = 1 and 1.4, equal volumes, phi = 0.55, density 1, shear rate
0.05, Hookean contacts k_n = 1e4 with mu = 0.5, dt = 4e-4, no observers) and reports

  * particle-steps/s from the run's summary (run.wall_seconds times the stepping loop only),
  * the set-up time: from the process start to the first line thicket prints to stderr, which
    it prints once the physics (packing, first neighbour list) is ready and before stepping,
  * the peak RSS of that process (wait4's rusage, so each figure belongs to one run only), the
    peak RSS / N, and the marginal bytes per particle between consecutive N (the part of the RSS
    that grows with N, without the fixed cost of the executable and its libraries).

The goal (the project's issue): particle-steps/s flat within 20 % over N = 1e3 .. 1e6, i.e.
max/min <= 1.2. The table goes to stdout and to bench/scaling/results/<date>.md.

Packing 1e6 spheres takes minutes; --reuse-state packs each N once (one step), caches the file
under build/scaling-runs/cache/ and starts the timed runs from it (particles.from).
"""

from __future__ import annotations

import argparse
import datetime
import hashlib
import json
import os
import platform
import shlex
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]
DEFAULT_THICKET = REPO / "build" / "release" / "bin" / "thicket"
DEFAULT_WORK_DIR = REPO / "build" / "scaling-runs"
RESULTS_DIR = Path(__file__).resolve().parent / "results"

DEFAULT_SIZES = [1_000, 10_000, 100_000, 1_000_000]
# Particle-steps per run at --steps-scale 1: about 5 s of stepping at 1e7 particle-steps/s
# (what the snapshot does on one core at N = 1e3), so 50 000 steps at 1e3 and 50 at 1e6.
PARTICLE_STEPS_PER_RUN = 5.0e7
MIN_STEPS = 20
FLATNESS_GOAL = 1.2  # max/min of particle-steps/s across N
BUSY_CPU_SHARE = 0.9  # one thread getting less of its core than this: another process ran there

# Physics of the benchmark scene (the dry frictional scene). The packing part is what
# the cache key covers.
PACKING_KEYS = {
    "diameters": [1.0, 1.4],
    "volume_fraction": 0.55,
}
DYNAMICS = {
    "density": 1.0,
    "flow": {"shear_rate": 0.05},
    "forces": {"contact": {"stiffness": 1.0e4, "friction": 0.5}},
    "integrator": {"timestep": 4.0e-4},
}


@dataclass
class RunMeasurement:
    """What one thicket process reported and cost."""

    steps: int = 0
    loop_seconds: float = float("nan")
    particle_steps_per_second: float = float("nan")
    setup_seconds: float = float("nan")
    total_seconds: float = float("nan")
    peak_rss_bytes: int = 0
    cpu_seconds: float = float("nan")  # user + system of the whole process
    neighbour_builds: str = "?"
    load_before: float = float("nan")
    failure: str = ""

    @property
    def cpu_share(self) -> float:
        """CPU time / wall time of the process: below ~0.95 (one thread) it was not running alone."""
        return self.cpu_seconds / self.total_seconds


@dataclass
class SizeResult:
    """The runs at one N, and the packing time when the state was cached."""

    count: int
    runs: list[RunMeasurement] = field(default_factory=list)
    pack_seconds: float | None = None  # set-up of the run that made the cached state
    packed_by: str = ""  # the thicket that made the cached state, when not the one timed

    def ok_runs(self) -> list[RunMeasurement]:
        return [r for r in self.runs if not r.failure]

    def median(self, attribute: str) -> float:
        values = [getattr(r, attribute) for r in self.ok_runs()]
        return statistics.median(values) if values else float("nan")


def scene_text(count: int, steps: int, seed: int, from_file: Path | None) -> str:
    scene: dict = {"seed": seed}
    if from_file is None:
        scene["particles"] = {"count": count, "diameters": PACKING_KEYS["diameters"], "density": DYNAMICS["density"]}
        scene["volume_fraction"] = PACKING_KEYS["volume_fraction"]
    else:
        scene["particles"] = {"from": str(from_file), "density": DYNAMICS["density"]}
    scene["flow"] = DYNAMICS["flow"]
    scene["forces"] = DYNAMICS["forces"]
    scene["integrator"] = DYNAMICS["integrator"]
    scene["run"] = {"steps": steps}
    return "# written by bench/scaling/run_scaling.py\n" + yaml.safe_dump(scene, default_flow_style=None, sort_keys=False, width=1000)


def run_thicket(thicket: Path, scene: Path, output: Path, summary: Path, log: Path, env: dict) -> RunMeasurement:
    """Runs thicket in a fresh process; times the set-up from its first stderr line."""
    measurement = RunMeasurement(load_before=os.getloadavg()[0])
    # thicket takes its thread count from the scene (integrator.threads), not from OMP_NUM_THREADS.
    command = [str(thicket), "run", str(scene), "-o", str(output), "--overwrite", "--summary", str(summary),
               "--set", f"integrator.threads={env.get('OMP_NUM_THREADS', '1')}"]
    summary.unlink(missing_ok=True)
    started = time.monotonic()
    setup_done = None
    with open(log, "w") as log_file:
        process = subprocess.Popen(command, stdout=log_file, stderr=subprocess.PIPE, env=env, text=True)
        assert process.stderr is not None
        for line in process.stderr:
            if setup_done is None:
                setup_done = time.monotonic()
            log_file.write(line)
        # wait4, not getrusage(RUSAGE_CHILDREN): the latter is the largest over all children so far.
        _, status, usage = os.wait4(process.pid, 0)
        process.returncode = os.waitstatus_to_exitcode(status)
    ended = time.monotonic()
    measurement.total_seconds = ended - started
    measurement.peak_rss_bytes = usage.ru_maxrss * 1024  # Linux reports KiB
    measurement.cpu_seconds = usage.ru_utime + usage.ru_stime
    if setup_done is not None:
        measurement.setup_seconds = setup_done - started
    if process.returncode != 0 or not summary.exists():
        measurement.failure = f"exit code {process.returncode}, see {log}"
        return measurement
    figures = yaml.safe_load(summary.read_text())
    run = figures["run"]
    if run.get("status") != "complete":
        measurement.failure = f"status {run.get('status')}: {run.get('failure', '')}"
    measurement.steps = int(run["steps"])
    measurement.loop_seconds = float(run["wall_seconds"])
    measurement.particle_steps_per_second = float(run["particle_steps_per_second"])
    builds = str(figures.get("physics", {}).get("neighbour_list", ""))
    # "Verlet list, skin 0.3, built 5 times so far"
    words = builds.split()
    if "built" in words:
        measurement.neighbour_builds = words[words.index("built") + 1]
    return measurement


def ensure_thicket(path: Path, default: bool) -> Path:
    if path.exists():
        return path
    if not default:
        sys.exit(f"run_scaling: no thicket at {path}")
    print(f"run_scaling: {path} is missing; building it (cmake --preset release)", flush=True)
    subprocess.run(["cmake", "--preset", "release"], cwd=REPO, check=True)
    subprocess.run(["cmake", "--build", "--preset", "release", "--target", "thicket"], cwd=REPO, check=True)
    if not path.exists():
        sys.exit(f"run_scaling: the build did not produce {path}")
    return path


def cached_state(args, env: dict, count: int, result: SizeResult) -> Path:
    """The packed state for N = count: made once (pack + one step), then reused."""
    key = hashlib.sha1(yaml.safe_dump(PACKING_KEYS, sort_keys=True).encode()).hexdigest()[:10]
    cache_dir = args.work_dir / "cache"
    cache_dir.mkdir(parents=True, exist_ok=True)
    state = cache_dir / f"state-N{count}-seed{args.seed}-{key}.h5"
    # The packing's set-up time, measured when the state was made, so a later run still reports it.
    pack_time = state.with_suffix(".packing.json")
    if state.exists() and not args.refresh_cache:
        print(f"  using cached state {state}", flush=True)
        if pack_time.exists():
            packing = json.loads(pack_time.read_text())
            result.pack_seconds = float(packing["setup_seconds"])
            if packing.get("thicket") != str(args.thicket):
                result.packed_by = packing.get("thicket", "?")
        return state
    scene = cache_dir / f"state-N{count}.yaml"
    scene.write_text(scene_text(count, 1, args.seed, None))
    print(f"  packing N = {count} for the cache ...", flush=True)
    made = run_thicket(args.thicket, scene, state, cache_dir / f"state-N{count}.summary.yaml",
                       cache_dir / f"state-N{count}.log", env)
    if made.failure:
        sys.exit(f"run_scaling: packing N = {count} failed: {made.failure}")
    result.pack_seconds = made.setup_seconds
    pack_time.write_text(json.dumps({"setup_seconds": made.setup_seconds, "thicket": str(args.thicket)}) + "\n")
    print(f"  packed in {made.setup_seconds:.1f} s", flush=True)
    return state


def steps_for(count: int, scale: float) -> int:
    return max(MIN_STEPS, int(round(scale * PARTICLE_STEPS_PER_RUN / count)))


def format_rate(value: float) -> str:
    return f"{value:.3e}" if value == value else "failed"


def report_markdown(args, results: list[SizeResult], version: str, command: str) -> str:
    lines = []
    now = datetime.datetime.now()
    lines.append(f"## Scaling benchmark, {now:%Y-%m-%d %H:%M}")
    lines.append("")
    lines.append(f"- thicket: `{args.thicket}` ({version})")
    lines.append(f"- machine: {platform.node()}, {cpu_model()}, {os.cpu_count()} logical CPUs; "
                 f"OMP_NUM_THREADS={args.threads}")
    lines.append("- scene: dry frictional, bidisperse d = 1 and 1.4 (equal volumes), phi = 0.55, density 1, "
                 "shear rate 0.05, contact k_n = 1e4, mu = 0.5, dt = 4e-4, no observers; "
                 + ("state packed once per N and reused (particles.from)" if args.reuse_state
                    else "fresh packing (growth with FIRE relaxation) in every run"))
    lines.append(f"- command: `{command}`")
    if args.repeats > 1:
        lines.append(f"- {args.repeats} runs per N; the figures are the medians")
    lines.append("")
    lines.append("| N | steps | loop s | particle-steps/s | set-up s | set-up us/particle | NL builds "
                 "| peak RSS MiB | RSS/N bytes | marginal bytes/particle | CPU/wall | load avg |")
    lines.append("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    previous: tuple[int, float] | None = None
    rates = []
    busy = []
    for result in results:
        runs = result.ok_runs()
        if not runs:
            failure = result.runs[0].failure if result.runs else "not run"
            lines.append(f"| {result.count} | failed: {failure} ||||||||||")
            continue
        rate = result.median("particle_steps_per_second")
        rates.append(rate)
        cpu_share = result.median("cpu_share")
        mark = ""
        if args.threads == 1 and cpu_share < BUSY_CPU_SHARE:
            busy.append(result.count)
            mark = " *"
        rss = result.median("peak_rss_bytes")
        # The set-up column is the packing's: of this run, or of the run that made the cached state
        # (then the timed run's own start-up, reading the state, follows in brackets).
        setup = result.median("setup_seconds")
        if args.reuse_state:
            start = f" (read {setup:.2f})"
            setup = result.pack_seconds if result.pack_seconds is not None else float("nan")
            if result.packed_by:
                start += f" [packed by {result.packed_by}]"
        else:
            start = ""
        marginal = "-"
        if previous is not None and result.count != previous[0]:
            marginal = f"{(rss - previous[1]) / (result.count - previous[0]):.0f}"
        previous = (result.count, rss)
        lines.append(
            f"| {result.count} | {runs[0].steps} | {result.median('loop_seconds'):.2f} | {format_rate(rate)} "
            f"| {setup:.2f}{start} | {1e6 * setup / result.count:.1f} | {runs[0].neighbour_builds} "
            f"| {rss / 2**20:.1f} | {rss / result.count:.0f} | {marginal} | {cpu_share:.2f}{mark} "
            f"| {runs[0].load_before:.2f} |")
    lines.append("")
    if len(rates) >= 2:
        ratio = max(rates) / min(rates)
        verdict = "within" if ratio <= FLATNESS_GOAL else "NOT within"
        lines.append(f"max/min particle-steps/s across N: **{ratio:.3f}** ({verdict} the 20 % goal, "
                     f"max/min <= {FLATNESS_GOAL})")
    else:
        lines.append("max/min particle-steps/s: needs at least two sizes that ran")
    if busy:
        lines.append("")
        lines.append(f"\\* CPU/wall below {BUSY_CPU_SHARE} at N = {', '.join(str(n) for n in busy)}: those runs "
                     "shared their core with other processes, so their rates are low; rerun on a quiet machine.")
    lines.append("")
    lines.append("Set-up = process start to thicket's first stderr line (scene, packing, first neighbour "
                 "list; with --reuse-state: of the run that packed the cached state, and 'read' is the timed "
                 "run's own start from that file); loop = run.wall_seconds (stepping only). Peak RSS from wait4 of each run's process; "
                 "marginal bytes/particle = RSS difference / N difference to the previous row. "
                 "NL builds = neighbour-list builds in the run, the first included. "
                 "CPU/wall = the process's user + system time over its wall time: with one thread, "
                 "clearly below 1 means it shared its core (the rate is then too low); "
                 "load avg = 1-min load average before the run.")
    return "\n".join(lines) + "\n"


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def results_path() -> Path:
    RESULTS_DIR.mkdir(parents=True, exist_ok=True)
    stem = f"{datetime.date.today():%Y-%m-%d}"
    path = RESULTS_DIR / f"{stem}.md"
    suffix = 2
    while path.exists():  # never overwrite an earlier run of the same day
        path = RESULTS_DIR / f"{stem}-{suffix}.md"
        suffix += 1
    return path


def parse_arguments() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--thicket", type=Path, default=None,
                        help=f"thicket executable (default {DEFAULT_THICKET}, built if missing)")
    parser.add_argument("--sizes", default=",".join(str(n) for n in DEFAULT_SIZES),
                        help="comma-separated particle counts (default %(default)s; 1e5 and 1e6 notation accepted)")
    parser.add_argument("--threads", type=int, default=1, help="OMP_NUM_THREADS for thicket (default 1)")
    parser.add_argument("--steps", type=int, default=0,
                        help="the same number of steps at every N (default: --steps-scale's rule). The same "
                             "steps after the packing put every N in the same physical state (contact count), "
                             "so that the cost per particle-step compares like with like")
    parser.add_argument("--steps-scale", type=float, default=1.0,
                        help=f"multiplies the steps per run: round(scale * {PARTICLE_STEPS_PER_RUN:.0e} / N), "
                             f"at least {MIN_STEPS} (default 1: 5e4 steps at 1e3, 50 at 1e6)")
    parser.add_argument("--repeats", type=int, default=1, help="runs per N; the table shows medians (default 1)")
    parser.add_argument("--seed", type=int, default=1, help="scene seed (default 1)")
    parser.add_argument("--reuse-state", action="store_true",
                        help="pack each N once (one step), cache it under WORK_DIR/cache/ and start the timed "
                             "runs from it with particles.from")
    parser.add_argument("--refresh-cache", action="store_true", help="with --reuse-state: pack again")
    parser.add_argument("--work-dir", type=Path, default=DEFAULT_WORK_DIR,
                        help="scenes, outputs and logs (default %(default)s)")
    parser.add_argument("--keep-outputs", action="store_true",
                        help="keep each run's HDF5 output (deleted by default: 1e6 particles make ~100 MB)")
    parser.add_argument("--no-results-file", action="store_true", help="print the table only")
    args = parser.parse_args()
    args.default_thicket = args.thicket is None
    if args.thicket is None:
        args.thicket = DEFAULT_THICKET
    args.thicket = args.thicket.resolve()
    try:
        args.sizes = [int(float(s)) for s in args.sizes.split(",") if s.strip()]
    except ValueError:
        parser.error(f"--sizes: expected comma-separated counts, got '{args.sizes}'")
    if not args.sizes or min(args.sizes) < 1:
        parser.error("--sizes: every count must be >= 1")
    if args.threads < 1 or args.repeats < 1 or args.steps_scale <= 0:
        parser.error("--threads and --repeats must be >= 1 and --steps-scale > 0")
    args.work_dir = args.work_dir.resolve()
    return args


def main() -> int:
    args = parse_arguments()
    command = " ".join(shlex.quote(a) for a in [sys.argv[0], *sys.argv[1:]])
    args.thicket = ensure_thicket(args.thicket, args.default_thicket)
    version = subprocess.run([str(args.thicket), "--version"], capture_output=True, text=True).stdout.strip()
    env = dict(os.environ, OMP_NUM_THREADS=str(args.threads))
    args.work_dir.mkdir(parents=True, exist_ok=True)
    print(f"run_scaling: {version}; OMP_NUM_THREADS={args.threads}; runs in {args.work_dir}", flush=True)

    results = []
    for count in args.sizes:
        result = SizeResult(count)
        steps = args.steps if args.steps else steps_for(count, args.steps_scale)
        print(f"N = {count}: {steps} steps", flush=True)
        start_from = cached_state(args, env, count, result) if args.reuse_state else None
        scene = args.work_dir / f"scaling-N{count}.yaml"
        scene.write_text(scene_text(count, steps, args.seed, start_from))
        output = args.work_dir / f"scaling-N{count}.h5"
        for repeat in range(args.repeats):
            measurement = run_thicket(args.thicket, scene, output, args.work_dir / f"scaling-N{count}.summary.yaml",
                                      args.work_dir / f"scaling-N{count}.log", env)
            result.runs.append(measurement)
            if measurement.failure:
                print(f"  run {repeat + 1}: FAILED ({measurement.failure})", flush=True)
                break
            print(f"  run {repeat + 1}: {measurement.particle_steps_per_second:.3e} particle-steps/s, "
                  f"set-up {measurement.setup_seconds:.2f} s, loop {measurement.loop_seconds:.2f} s, "
                  f"peak RSS {measurement.peak_rss_bytes / 2**20:.1f} MiB", flush=True)
        if not args.keep_outputs:
            output.unlink(missing_ok=True)
        results.append(result)

    report = report_markdown(args, results, version, command)
    print()
    print(report)
    if not args.no_results_file:
        path = results_path()
        path.write_text(report)
        print(f"run_scaling: written to {path}")
    return 0 if all(r.ok_runs() for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
