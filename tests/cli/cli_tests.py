#!/usr/bin/python3
"""End-to-end tests of the thicket command line, run as a user would run it.

Each test case is one function; ctest runs `cli_tests.py CASE --thicket BIN --source DIR --workdir DIR`.
A case passes by returning and fails by raising (AssertionError with a message).
"""
import case_runner
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np
import yaml

ERROR_LINE = re.compile(r"^(?P<file>[^:\n]+):(?P<line>\d+):(?P<column>\d+): (?P<key>[^:]+): expected (?P<expected>.+), got (?P<got>.+)$")

SMALL_SCENE = """\
seed: {seed}
particles: {{count: 100, diameters: [1.0, 1.4]}}
volume_fraction: 0.3
flow: {{shear_rate: 1.0, stokes_number: 0.1}}
forces:
  contact: {{stiffness: 1.0e4}}
  drag: {{}}
run: {{strain: {strain}}}
observers:
{observers}
"""
DEFAULT_OBSERVERS = """\
  - {type: rheology, every: {strain: 0.02}}
  - {type: coordination, every: {strain: 0.02}}
"""


class Context(case_runner.CommandContext):
    def small_scene(self, name, seed=1, strain=0.2, observers=DEFAULT_OBSERVERS):
        return self.scene(name, SMALL_SCENE.format(seed=seed, strain=strain, observers=observers or "  []"))


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def line_of(text, token, occurrence=1):
    """1-based line number of the `occurrence`-th line containing token, and 1-based column of it."""
    seen = 0
    for number, line in enumerate(text.splitlines(), start=1):
        if token in line:
            seen += 1
            if seen == occurrence:
                return number, line.index(token) + 1
    raise AssertionError(f"{token!r} not in scene")


def first_error(stderr):
    line = stderr.strip().splitlines()[0] if stderr.strip() else ""
    match = ERROR_LINE.match(line)
    check(match is not None, f"error is not 'FILE:LINE:COLUMN: key: expected ..., got ...':\n{stderr}")
    return match


# --------------------------------------------------------------------------------------------

def quickstart_scene_runs(ctx):
    scene = os.path.join(ctx.source, "configs", "quickstart.yaml")
    out = ctx.path("quickstart.h5")
    result = ctx.run("run", scene, "-o", out, "--set", "run.strain=0.7")
    check("output:" in result.stdout and out in result.stdout, f"no output path in summary:\n{result.stdout}")
    with h5py.File(out, "r") as f:
        check(f.attrs["status"] == "complete", f"status {f.attrs['status']}")
        check(f.attrs["format"] == "thicket-run", "format attribute")
        scene_text = f["scene"][()].decode()
        check(yaml.safe_load(scene_text)["run"]["strain"] == 0.7, "resolved scene lacks the override")
        rheology = f["observers/rheology"]
        strains = rheology["strain"][:]
        check(len(strains) >= 3, f"too few observations: {strains}")
        check(np.all(strains >= 0.5 - 1e-9), f"observations before the warm-up: {strains}")
        # Observations land on the first step at or after each multiple of 0.05.
        check(np.allclose(np.diff(strains), 0.05, atol=2e-3), f"uneven spacing {np.diff(strains)}")
        check(len(rheology["eta_s"]) == len(strains), "eta_s length differs from strain axis")
        check(np.all(np.isfinite(rheology["eta_s"][:])), "eta_s not finite")
        check(f["final/position"].shape == (500, 3), f"final positions {f['final/position'].shape}")


def summary_has_run_figures_and_means(ctx):
    scene = ctx.small_scene("s.yaml", strain=0.3)
    out, summary_path = ctx.path("s.h5"), ctx.path("summary.yaml")
    ctx.run("run", scene, "-o", out, "--summary", summary_path, "--quiet")
    with open(summary_path) as f:
        summary = yaml.safe_load(f)
    run = summary["run"]
    for key in ("steps", "dt", "wall_seconds", "particle_steps_per_second", "final_strain"):
        check(key in run, f"summary run.{key} missing: {run}")
    check(abs(run["final_strain"] - 0.3) <= run["dt"] * 1.0 + 1e-12, f"final strain {run['final_strain']}")
    with h5py.File(out, "r") as f:
        z_series = f["observers/coordination/Z"][:]
        eta_series = f["observers/rheology/eta_s"][:]
    z = summary["coordination"]["Z"]
    check(np.isclose(z["mean"], z_series.mean(), rtol=1e-12), f"Z mean {z['mean']} vs series {z_series.mean()}")
    eta = summary["rheology"]["eta_s"]
    check(np.isclose(eta["mean"], eta_series.mean(), rtol=1e-12), "eta_s mean differs from its series")
    check(eta["stderr"] > 0 and np.isfinite(eta["stderr"]), f"eta_s stderr {eta['stderr']}")
    # The blocked error is never below the naive standard error of a positively correlated series
    # by more than a factor that blocking could explain; it must at least be of the right size.
    naive = eta_series.std(ddof=1) / np.sqrt(len(eta_series))
    check(0.3 * naive <= eta["stderr"] <= 10 * naive, f"stderr {eta['stderr']} vs naive {naive}")
    check(eta["samples"] == len(eta_series), "samples count")


BAD_SCENES = [
    # (name, scene text, token to locate, key path, fragment of the message)
    ("typo", SMALL_SCENE.format(seed=1, strain=0.1, observers="  []").replace("stiffness", "stifness"),
     "stifness", "forces.contact.stifness", "did you mean 'stiffness'"),
    ("type", SMALL_SCENE.format(seed=1, strain=0.1, observers="  []").replace("1.0e4", "stiff"),
     "stiff}", "forces.contact.stiffness", "got 'stiff'"),
    ("range", SMALL_SCENE.format(seed=1, strain=0.1, observers="  []").replace("0.3", "-0.3"),
     "-0.3", "volume_fraction", "got -0.3"),
    ("observer_type", SMALL_SCENE.format(seed=1, strain=0.1, observers="  - {type: rheolgy, every: {steps: 10}}"),
     "rheolgy", "observers[0].type", "did you mean 'rheology'"),
    ("plugin", SMALL_SCENE.format(seed=1, strain=0.1, observers="  []") + "plugins: [no-such-plugin.so]\n",
     "no-such-plugin.so", "plugins[0]", "no-such-plugin.so"),
]


def bad_input_is_reported_before_any_work(ctx):
    for name, text, token, key, fragment in BAD_SCENES:
        scene = ctx.scene(f"{name}.yaml", text)
        out = ctx.path(f"{name}.h5")
        result = ctx.run("run", scene, "-o", out, expect=1)
        match = first_error(result.stderr)
        line, column = line_of(text, token)
        check(match["file"] == scene, f"{name}: file {match['file']}")
        check(int(match["line"]) == line, f"{name}: line {match['line']} != {line}: {result.stderr}")
        check(int(match["column"]) == column, f"{name}: column {match['column']} != {column}: {result.stderr}")
        check(match["key"] == key, f"{name}: key {match['key']} != {key}")
        check(fragment in result.stderr, f"{name}: {fragment!r} not in {result.stderr}")
        check(not os.path.exists(out), f"{name}: output file created by a failed validation")
    # Malformed YAML: an unclosed flow map; the parser's position is reported.
    scene = ctx.scene("malformed.yaml", "seed: 1\nparticles: {count: 10\nrun: {steps: 1}\n")
    result = ctx.run("run", scene, "-o", ctx.path("malformed.h5"), expect=1)
    match = first_error(result.stderr)
    check(match["file"] == scene and int(match["line"]) >= 2, f"malformed: {result.stderr}")
    check(not os.path.exists(ctx.path("malformed.h5")), "malformed: output created")
    # Missing required key: no `run` section; reported at the document (line 1).
    text = SMALL_SCENE.format(seed=1, strain=0.1, observers="  []").replace("run: {strain: 0.1}\n", "")
    result = ctx.run("validate", ctx.scene("missing.yaml", text), expect=1)
    match = first_error(result.stderr)
    check(match["key"] == "run", f"missing: {result.stderr}")
    # A strain-based run without flow cannot end.
    text = SMALL_SCENE.format(seed=1, strain=0.1, observers="  []").replace("shear_rate: 1.0, stokes_number: 0.1",
                                                                              "shear_rate: 0")
    result = ctx.run("validate", ctx.scene("noflow.yaml", text), expect=1)
    match = first_error(result.stderr)
    check(match["key"] == "run.strain", f"noflow: {result.stderr}")


def overrides_are_validated_like_the_file(ctx):
    scene = ctx.small_scene("o.yaml", strain=0.2, observers="  []")
    result = ctx.run("run", scene, "-o", ctx.path("bad.h5"), "--set", "forces.contact.stiffness=abc", expect=1)
    match = first_error(result.stderr)
    check(match["file"] == "--set" and match["key"] == "forces.contact.stiffness", result.stderr)
    result = ctx.run("run", scene, "-o", ctx.path("bad.h5"), "--set", "forces.contact.stifness=2", expect=1)
    check("did you mean 'stiffness'" in result.stderr, result.stderr)
    check(not os.path.exists(ctx.path("bad.h5")), "failed override created output")
    out = ctx.path("good.h5")
    ctx.run("run", scene, "-o", out, "--quiet", "--set", "run.strain=0.05", "--set", "forces.contact.stiffness=2e4")
    with h5py.File(out, "r") as f:
        resolved = yaml.safe_load(f["scene"][()].decode())
        check(resolved["forces"]["contact"]["stiffness"] == 2e4, f"override lost: {resolved['forces']}")
        check(resolved["run"]["strain"] == 0.05, "run.strain override lost")


def existing_output_is_not_overwritten(ctx):
    scene = ctx.small_scene("e.yaml", strain=0.05, observers="  []")
    out = ctx.path("precious.h5")
    with open(out, "w") as f:
        f.write("precious")
    result = ctx.run("run", scene, "-o", out, expect=1)
    check("exist" in result.stderr, result.stderr)
    with open(out) as f:
        check(f.read() == "precious", "existing file was modified")
    ctx.run("run", scene, "-o", out, "--overwrite", "--quiet")
    with h5py.File(out, "r") as f:
        check(f.attrs["status"] == "complete", "overwrite run incomplete")


def a_refused_overwrite_leaves_a_running_file_alone(ctx):
    """`--overwrite` on a file that another run is writing is refused before it touches it: the
    first run's file keeps growing and stays readable, and nothing is left beside it."""
    scene = ctx.small_scene("w.yaml", strain=1000.0, observers="  - {type: rheology, every: {strain: 0.002}}\n")
    out = ctx.path("shared.h5")
    first = subprocess.Popen([ctx.thicket, "run", scene, "-o", out, "--quiet"], cwd=ctx.workdir)
    try:
        for _ in range(200):
            if os.path.exists(out) and os.path.getsize(out) > 0:
                break
            time.sleep(0.05)
        check(first.poll() is None and os.path.exists(out), "the first run did not start writing")
        size = os.path.getsize(out)
        second = ctx.run("run", ctx.small_scene("w2.yaml", strain=0.05, observers="  []"), "-o", out,
                         "--overwrite", "--quiet", expect=1)
        check("is open in another process" in second.stderr and "nothing was changed" in second.stderr,
              second.stderr)
        check(os.path.getsize(out) >= size, f"the file shrank from {size} to {os.path.getsize(out)} bytes")
        time.sleep(1.0)
        check(first.poll() is None, "the first run stopped")
    finally:
        first.send_signal(signal.SIGKILL)
        first.wait()
    with h5py.File(out, "r") as f:
        check(f.attrs["status"] == "running", f"status {f.attrs['status']}")  # killed by the test
        check(len(f["observers/rheology/strain"]) >= 1, "the first run's observations are gone")
        check(float(yaml.safe_load(f["scene"][()].decode())["run"]["strain"]) == 1000.0, "not the first run's file")
    leftovers = [name for name in os.listdir(ctx.workdir) if name.endswith(".new")]
    check(not leftovers, f"left beside the output: {leftovers}")


def no_command_writes_over_its_inputs_or_an_unasked_file(ctx):
    """An export, a summary or an output that is one of the command's own inputs is refused
    before any work; an existing summary or export is replaced only with --overwrite; and a
    summary that cannot be written makes the run exit non-zero, its output complete."""
    observers = "  - {type: force_network, every: {strain: 0.05}}\n"
    text = SMALL_SCENE.format(seed=4, strain=0.1, observers=observers).replace("volume_fraction: 0.3",
                                                                              "volume_fraction: 0.5")
    scene = ctx.scene("own.yaml", text)
    out = ctx.path("own.h5")
    ctx.run("run", scene, "-o", out, "--quiet")

    def contents(path):
        with open(path, "rb") as f:
            return f.read()

    run_file, scene_text = contents(out), contents(scene)
    refused = ctx.run("graph", out, "--format", "graphml", "-o", out, expect=1)
    check("is the run file" in refused.stderr, refused.stderr)
    for args, why in (((scene, "-o", ctx.path("x.h5"), "--summary", scene), "is the scene"),
                      ((scene, "-o", ctx.path("y.h5"), "--summary", ctx.path("y.h5")), "is the output"),
                      ((scene, "-o", scene, "--overwrite"), "is the scene"),
                      ((scene, "-o", ctx.path("z.h5"), "--summary", out), "exists; pass --overwrite")):
        refused = ctx.run("run", *args, "--quiet", expect=1)
        check(why in refused.stderr, refused.stderr)
    check(contents(out) == run_file and contents(scene) == scene_text, "an input was changed")
    check(not any(os.path.exists(ctx.path(name)) for name in ("x.h5", "y.h5", "z.h5")), "a refused run wrote output")

    export = ctx.path("own.graphml")
    ctx.run("graph", out, "--format", "graphml", "-o", export)
    refused = ctx.run("graph", out, "--format", "dot", "-o", export, expect=1)
    check("exists; pass --overwrite" in refused.stderr and contents(export).startswith(b"<?xml"), refused.stderr)
    ctx.run("graph", out, "--format", "dot", "-o", export, "--overwrite")
    check(not contents(export).startswith(b"<?xml") and b"graph" in contents(export)[:200], "not replaced by the DOT export")

    lost = ctx.run("run", scene, "-o", ctx.path("w.h5"), "--quiet", "--summary", ctx.path("no/such/folder/s.yaml"),
                   expect=2)
    check("the summary is lost" in lost.stderr and "no folder" in lost.stderr, lost.stderr)
    with h5py.File(ctx.path("w.h5"), "r") as f:
        check(f.attrs["status"] == "complete", f"status {f.attrs['status']}")
    leftovers = [name for name in os.listdir(ctx.workdir) if name.endswith(".new")]
    check(not leftovers, f"left beside the outputs: {leftovers}")


def a_run_that_would_do_nothing_is_refused(ctx):
    """A strain shorter than one step (or a step longer than the run) would run 0 steps and say
    `complete`; a step so small that the count overflows likewise: both are located errors at
    run.strain before any output exists."""
    scene = ctx.small_scene("nothing.yaml", strain=0.05, observers="  []")
    for override, expected in (("run.strain=1e-11", "at least one time step"),
                               ("integrator.timestep=1e-25", "at most 1e+15 time steps")):
        out = ctx.path("nothing.h5")
        refused = ctx.run("run", scene, "-o", out, "--set", override, "--quiet", expect=1)
        check("run.strain: expected a" in refused.stderr and expected in refused.stderr, refused.stderr)
        check(not os.path.exists(out), f"{override}: an output file was made")


LIBRARY_TEXTS = ("stoll", "stoull", "stod", "_M_", "std::", "bad_alloc", "filesystem error", "basic_string")


def no_library_text_reaches_the_user(ctx):
    """Bad input of every kind is one message in the user's terms (the key or option, what was
    expected, what was found), exit 1, and no output file: never a C++ library's what()."""
    scene = ctx.small_scene("lib.yaml", strain=0.05, observers="  - {type: rheology, every: {strain: 0.01}}\n")
    scene_cases = [
        # (--set, key of the located error, fragment of the message)
        ("particles.diameters=[1.0e-320, 1.4]", "particles.diameters", "finite, nonzero"),
        ("particles.diameters=[1, 10]", "particles.count", "at least one sphere of each diameter"),
        ("particles.volume_ratio=[1.0e307, 1]", "particles.volume_ratio", "0 spheres of d = 1.4"),
        ("particles.count=100000000000", "particles.count", "got 100000000000"),
        ("observers[0].name=a/b", "observers[0].name", "letters, digits, '_' and '-'"),
        ("observers[0].name=a.b", "observers[0].name", "letters, digits, '_' and '-'"),
        ("observers[99999999999999999999999].name=x", "observers[99999999999999999999999].name", "a key path"),
    ]
    for override, key, fragment in scene_cases:
        for command in ("validate", "run"):
            out = ctx.path("lib.h5")
            args = (command, scene, "--set", override) + (("-o", out, "--quiet") if command == "run" else ())
            result = ctx.run(*args, expect=1)
            match = first_error(result.stderr)
            check(match["key"] == key and fragment in result.stderr, f"{command} --set {override}: {result.stderr}")
            check(not any(text in result.stderr for text in LIBRARY_TEXTS), result.stderr)
            check(not os.path.exists(out), f"{command} --set {override}: an output file was made")

    # A second YAML document is not ignored: an error at its start.
    text = SMALL_SCENE.format(seed=1, strain=0.05, observers="  []") + "---\nrun: {strain: 5}\n"
    two = ctx.scene("two.yaml", text)
    result = ctx.run("validate", two, expect=1)
    line, _ = line_of(text, "run: {strain: 5}")
    check(result.stderr.startswith(f"{two}:{line}:1: expected one YAML document"), result.stderr)

    ctx.run("run", scene, "-o", ctx.path("done.h5"), "--quiet")
    for snapshot in ("abc", "99999999999999999999", "1.5"):
        result = ctx.run("graph", ctx.path("done.h5"), "--snapshot", snapshot, "--stats", expect=1)
        check("--snapshot expects a snapshot number" in result.stderr and f"got '{snapshot}'" in result.stderr,
              result.stderr)
    for bad in (ctx.workdir,):
        result = ctx.run("graph", bad, "--stats", expect=1)
        check("a folder, not an HDF5 file" in result.stderr and "errno" not in result.stderr, result.stderr)
    # A sweep whose output folder cannot be made (under a file) says so before any point runs.
    ctx.scene("sweep.yaml", "base: lib.yaml\noutput: lib.yaml/points\ngrid: {seed: [1, 2]}\n")
    result = ctx.run("sweep", ctx.path("sweep.yaml"), expect=1)
    check("cannot make the output folder" in result.stderr and "lib.yaml/points" in result.stderr, result.stderr)
    for result_text in (result.stderr,):
        check(not any(text in result_text for text in LIBRARY_TEXTS), result_text)


def final(path, name):
    with h5py.File(path, "r") as f:
        return f["final"][name][:]


def observers_do_not_change_the_trajectory(ctx):
    many = ("  - {type: rheology, every: {steps: 7}}\n  - {type: coordination, every: {steps: 3}}\n"
            "  - {type: rheology, name: late, every: {strain: 0.01}, after: {strain: 0.1}}\n")
    ctx.run("run", ctx.small_scene("none.yaml", strain=0.2, observers=None), "-o", ctx.path("none.h5"), "--quiet")
    ctx.run("run", ctx.small_scene("all.yaml", strain=0.2, observers=many), "-o", ctx.path("all.h5"), "--quiet")
    for name in ("position", "velocity", "angular_velocity"):
        a, b = final(ctx.path("none.h5"), name), final(ctx.path("all.h5"), name)
        check(np.array_equal(a, b), f"{name} differs with observers on (max diff {np.abs(a - b).max()})")
    with h5py.File(ctx.path("all.h5"), "r") as f:
        check(len(f["observers/late/strain"]) > 0, "named second rheology observer wrote nothing")


def same_seed_same_result(ctx):
    for name, seed in (("a", 7), ("b", 7), ("c", 8)):
        ctx.run("run", ctx.small_scene(f"{name}.yaml", seed=seed, strain=0.1), "-o", ctx.path(f"{name}.h5"), "--quiet")
    a, b, c = (final(ctx.path(f"{n}.h5"), "position") for n in "abc")
    check(np.array_equal(a, b), "same seed gave different results")
    check(not np.array_equal(a, c), "different seeds gave the same result")
    with h5py.File(ctx.path("a.h5"), "r") as f:
        check(int(f.attrs["seed"]) == 7, "seed attribute")


def sigkill_leaves_a_readable_file(ctx):
    scene = ctx.small_scene("k.yaml", strain=1000.0, observers="  - {type: rheology, every: {strain: 0.002}}\n")
    out = ctx.path("killed.h5")
    process = subprocess.Popen([ctx.thicket, "run", scene, "-o", out, "--quiet"], cwd=ctx.workdir)
    time.sleep(4.0)
    check(process.poll() is None, "the long run ended before it could be killed")
    process.send_signal(signal.SIGKILL)
    process.wait()
    with h5py.File(out, "r") as f:
        check(f.attrs["status"] == "running", f"status {f.attrs['status']}")
        group = f["observers/rheology"]
        # docs/output-format.md: the complete observations are the first n entries, n the
        # shortest series of the group; a kill mid-event leaves at most one entry more.
        lengths = {name: len(group[name]) for name in ("strain", "step", "time", "eta_s", "N1")}
        n = min(lengths.values())
        check(n >= 1, "no event written before the kill")
        check(max(lengths.values()) - n <= 1, f"series lengths differ by more than one event: {lengths}")
        for name in lengths:
            check(np.all(np.isfinite(group[name][:n])), f"non-finite data in {name}")
        check(np.all(np.diff(group["strain"][:n]) > 0), "strain axis not increasing")
        check("scene" in f, "scene missing")


def restart_from_final_state(ctx):
    # One run of 2n steps against a run of n steps restarted from the first one's /final/ for n
    # more: the restart restores positions, velocities, spins and the Lees-Edwards offset, so the
    # two trajectories agree to round-off over this short stretch.
    base = SMALL_SCENE.format(seed=3, strain=0.1, observers="  []")
    ctx.run("run", ctx.scene("full.yaml", base.replace("run: {strain: 0.1}", "run: {steps: 400}")),
            "-o", ctx.path("full.h5"), "--quiet")
    ctx.run("run", ctx.scene("half.yaml", base.replace("run: {strain: 0.1}", "run: {steps: 200}")),
            "-o", ctx.path("half.h5"), "--quiet")
    restart = base.replace("particles: {count: 100, diameters: [1.0, 1.4]}", "particles: {from: half.h5}")
    restart = restart.replace("volume_fraction: 0.3\n", "").replace("run: {strain: 0.1}", "run: {steps: 200}")
    ctx.run("run", ctx.scene("restart.yaml", restart), "-o", ctx.path("restart.h5"), "--quiet")
    check(np.array_equal(final(ctx.path("full.h5"), "id"), final(ctx.path("restart.h5"), "id")), "ids differ")
    a, b = final(ctx.path("full.h5"), "position"), final(ctx.path("restart.h5"), "position")
    check(np.abs(a - b).max() < 1e-8, f"restart diverged by {np.abs(a - b).max()}")


def blow_up_stops_with_a_message(ctx):
    text = SMALL_SCENE.format(seed=1, strain=5.0, observers="  - {type: rheology, every: {steps: 5}}")
    text += "integrator: {timestep: 0.05, allow_unstable: true}\n"
    scene = ctx.scene("blow.yaml", text)
    out = ctx.path("blow.h5")
    result = ctx.run("run", scene, "-o", out, "--quiet", expect=2)
    check(re.search(r"particle", result.stderr) and re.search(r"step", result.stderr), result.stderr)
    check("timestep" in result.stderr or "stiffness" in result.stderr, f"no parameter to change named: {result.stderr}")
    with h5py.File(out, "r") as f:
        check(str(f.attrs["status"]).startswith("failed"), f"status {f.attrs['status']}")
        check("final" not in f, "a blown-up state was stored as /final/")
        check("failed_state" in f, "no /failed_state/")
    # A fixed step above the stability estimate is refused up front without allow_unstable.
    text = text.replace(", allow_unstable: true", "")
    result = ctx.run("validate", ctx.scene("refused.yaml", text), expect=1)
    match = first_error(result.stderr)
    check(match["key"] == "integrator.timestep", result.stderr)


def config_reference_is_up_to_date(ctx):
    result = ctx.run("list", "--markdown")
    with open(os.path.join(ctx.source, "docs", "config-reference.md")) as f:
        committed = f.read()
    check(result.stdout == committed,
          "docs/config-reference.md is stale: regenerate with `thicket list --markdown > docs/config-reference.md`")


def list_explains_every_key(ctx):
    listing = ctx.run("list").stdout
    resolved = ctx.run("validate", os.path.join(ctx.source, "configs", "quickstart.yaml")).stdout
    document = yaml.safe_load(resolved.split("\n", 1)[1])

    def keys(node):
        if isinstance(node, dict):
            for k, v in node.items():
                yield k
                yield from keys(v)
        elif isinstance(node, list):
            for item in node:
                yield from keys(item)

    missing = sorted({k for k in keys(document) if not re.search(rf"\b{re.escape(str(k))}\b", listing)})
    check(not missing, f"`thicket list` does not explain: {missing}")


def version_and_help(ctx):
    with open(os.path.join(ctx.source, "CMakeLists.txt")) as f:
        version = re.search(r"project\(thicket VERSION ([0-9.]+)", f.read()).group(1)
    printed = ctx.run("--version").stdout
    check(version in printed, "version missing")
    # The commit is stamped at build time, so it is the source tree's HEAD even when commits were
    # made after the build tree was configured (it once kept the commit of the configure step).
    head = subprocess.run(["git", "-C", ctx.source, "rev-parse", "HEAD"], capture_output=True, text=True)
    if head.returncode == 0:
        check(f"(git {head.stdout.strip()}" in printed, f"--version says {printed.strip()!r}, HEAD is {head.stdout.strip()}")
    text = ctx.run("--help").stdout
    for word in ("run", "validate", "list", "--set", "--summary"):
        check(word in text, f"help lacks {word}")
    ctx.run("frobnicate", expect=1)


def graph_command_exports_and_analyses(ctx):
    """`thicket graph` on a finished run: the export and the statistics agree with what the run stored."""
    observers = ("  - {type: force_network, every: {strain: 0.05}, frictional: true}\n"
                 "  - {type: coordination, every: {strain: 0.05}}\n")
    text = SMALL_SCENE.format(seed=4, strain=0.2, observers=observers).replace("volume_fraction: 0.3",
                                                                              "volume_fraction: 0.5")
    out = ctx.path("net.h5")
    ctx.run("run", ctx.scene("net.yaml", text), "-o", out, "--quiet")
    with h5py.File(out, "r") as f:
        group = f["observers/force_network"]
        kept = sum(1 for name in group if name.startswith("snapshot_"))
        check(kept == len(group["strain"]) and kept >= 3, f"{kept} snapshots kept, {len(group['strain'])} observed")
        last = group[f"snapshot_{kept - 1}"]
        stored_i, stored_j = last["i"][:], last["j"][:]
        contacts_series = f["observers/coordination/contacts"][:]
        edges_series = group["all/edges"][:]
        n = len(f["final/id"])
    check(np.array_equal(edges_series, contacts_series), "force_network edges differ from coordination contacts")

    graphml = ctx.path("net.graphml")
    ctx.run("graph", out, "--snapshot", "last", "--format", "graphml", "-o", graphml)
    import xml.etree.ElementTree as ET
    ns = {"g": "http://graphml.graphdrawing.org/xmlns"}
    root = ET.parse(graphml).getroot()
    nodes = root.findall(".//g:node", ns)
    edges = root.findall(".//g:edge", ns)
    check(len(nodes) == n, f"GraphML has {len(nodes)} nodes, the run {n} grains")
    check(len(edges) == len(stored_i), f"GraphML has {len(edges)} edges, the snapshot {len(stored_i)} contacts")
    keys = {k.get("attr.name") for k in root.findall("g:key", ns)}
    for name in ("id", "radius", "species", "normal_force", "theta", "state", "image_x", "branch_x"):
        check(name in keys, f"GraphML lacks the property {name}: {sorted(keys)}")

    # NetworkX (Debian's python3-networkx) reads the export: the docs' three lines.
    import networkx as nx
    graph = nx.read_graphml(graphml)
    check(graph.number_of_nodes() == n and graph.number_of_edges() == len(stored_i), "NetworkX read other counts")
    strong_edges = graph.edge_subgraph(e for e, d in graph.edges.items() if d["theta"] > 1).number_of_edges()

    stats = yaml.safe_load(ctx.run("graph", out, "--stats").stdout)
    for key in ("edges", "vertices_in_contact", "components", "largest_cluster_fraction", "triangles",
                "clustering", "cycle_rank", "max_core", "percolates"):
        check(key in stats, f"--stats lacks {key}: {stats}")
    check(stats["edges"] == len(stored_i) == edges_series[-1], f"--stats edges {stats['edges']}")
    in_contact = len(set(stored_i) | set(stored_j))
    check(stats["vertices_in_contact"] == in_contact, f"vertices_in_contact {stats['vertices_in_contact']} != {in_contact}")
    check(set(stats["percolates"]) == {"x", "y", "z"}, "percolates keys")
    strong = yaml.safe_load(ctx.run("graph", out, "--stats", "--subnetwork", "strong", "--snapshot", "0").stdout)
    with h5py.File(out, "r") as f:
        check(strong["edges"] == f["observers/force_network/strong/edges"][0], "strong edges differ from the run's")
    last_strong = yaml.safe_load(ctx.run("graph", out, "--stats", "--subnetwork", "strong").stdout)
    check(last_strong["edges"] == strong_edges, f"strong edges: thicket {last_strong['edges']}, NetworkX {strong_edges}")
    result = ctx.run("graph", out, "--snapshot", "999", "--stats", expect=1)
    check("not stored" in result.stderr, result.stderr)


AUTO_STIFFNESS_SCENE = SMALL_SCENE.replace("contact: {{stiffness: 1.0e4}}",
                                           "contact: {{stiffness: auto, auto_stiffness: {{overlap: 2.0e-3, window: 0.05}}}}")
WARMED_UP_OBSERVERS = """\
  - {type: rheology, every: {strain: 0.02}, after: {strain: 0.3}}
  - {type: coordination, every: {strain: 0.02}, after: {strain: 0.3}}
"""


def auto_stiffness_settles_before_the_averages_and_is_reported(ctx):
    text = AUTO_STIFFNESS_SCENE.format(seed=1, strain=0.5, observers=WARMED_UP_OBSERVERS)
    scene = ctx.scene("auto.yaml", text)
    out, summary_path = ctx.path("auto.h5"), ctx.path("auto.summary.yaml")
    ctx.run("run", scene, "-o", out, "--summary", summary_path, "--quiet")
    with open(summary_path) as f:
        summary = yaml.safe_load(f)
    physics = summary["physics"]
    stiffness = physics["contact_stiffness"]
    check(isinstance(stiffness, (int, float)) and stiffness != 1e5, f"physics.contact_stiffness {stiffness!r}")
    check("holds the mean overlap at 0.002" in physics["contact_stiffness_rule"], physics["contact_stiffness_rule"])
    check("until strain 0.3" in physics["contact_stiffness_rule"], "the default until is the observers' warm-up")
    with h5py.File(out, "r") as f:
        group = f["final/stiffness"]
        check(group.attrs["stiffness"] == stiffness and group.attrs["settled"] == 1, dict(group.attrs))
        check(group.attrs["until_strain"] == 0.3, f"until {group.attrs['until_strain']}")
        strains = group["strain"][:]
        check(len(strains) == group.attrs["count"] >= 1 and np.all(strains < 0.3), f"changes at {strains}")
        check(group["to"][-1] == stiffness and np.all(group["timestep"][:] > 0), "history")
        check(f["facts"].attrs["contact_stiffness"] == stiffness, "the /facts stiffness is not the final one")
        # The observers averaged only at the final k_n: their first event is at or after 0.3.
        check(f["observers/rheology/strain"][0] >= 0.3 - 1e-9, "an observation before the stiffness settled")
        resolved = yaml.safe_load(f["scene"][()].decode())
        check(resolved["forces"]["contact"]["stiffness"] == "auto", f"/scene {resolved['forces']['contact']}")

    # Mistakes, each located at the key responsible, before any work.
    cases = [
        # auto without its rule
        (SMALL_SCENE.replace("{{stiffness: 1.0e4}}", "{{stiffness: auto}}").format(
            seed=1, strain=0.5, observers=WARMED_UP_OBSERVERS), "auto}", "forces.contact.stiffness",
         "auto_stiffness: {overlap: TARGET}"),
        # an observer averaging while k_n still changes
        (AUTO_STIFFNESS_SCENE.format(seed=1, strain=0.5, observers=WARMED_UP_OBSERVERS).replace(
            "{overlap: 2.0e-3, window: 0.05}", "{overlap: 2.0e-3, until: 0.4}"), "0.3}}",
         "observers[0].after.strain", "auto_stiffness changes k_n until then"),
        # no warm-up at all: nothing to settle in
        (AUTO_STIFFNESS_SCENE.format(seed=1, strain=0.5, observers=DEFAULT_OBSERVERS), "{overlap",
         "forces.contact.auto_stiffness.until", "an observer without a warm-up"),
        # a rule for a fixed stiffness
        (SMALL_SCENE.replace("{{stiffness: 1.0e4}}", "{{stiffness: 1.0e4, auto_stiffness: {{overlap: 1.0e-3}}}}").format(
            seed=1, strain=0.5, observers=WARMED_UP_OBSERVERS), "{overlap", "forces.contact.auto_stiffness",
         "no auto_stiffness with a given stiffness"),
    ]
    for number, (bad, token, key, fragment) in enumerate(cases):
        path = ctx.scene(f"bad{number}.yaml", bad)
        result = ctx.run("run", path, "-o", ctx.path(f"bad{number}.h5"), expect=1)
        match = first_error(result.stderr)
        line, column = line_of(bad, token)
        check(match["key"] == key and int(match["line"]) == line, f"case {number}: {result.stderr}")
        check(fragment in result.stderr, f"case {number}: {fragment!r} not in {result.stderr}")
        check(not os.path.exists(ctx.path(f"bad{number}.h5")), f"case {number}: output created")


def a_rule_off_target_at_its_bound_stops_the_run_with_its_reason(ctx):
    # At phi 0.3 the rule of AUTO_STIFFNESS_SCENE settles near k_n 1e4-1e5; held at 1e6, the overlap ends
    # far below its target 2e-3 d_s. With off_target: stop the run ends when the warm-up does.
    rule = "{{overlap: 2.0e-3, window: 0.05}}"
    stopping = rule.replace("}}", ", initial: 1.0e6, smallest: 1.0e6, off_target: stop}}")
    scene = ctx.scene("bound.yaml", AUTO_STIFFNESS_SCENE.replace(rule, stopping).format(
        seed=1, strain=0.5, observers=WARMED_UP_OBSERVERS))
    out, summary_path = ctx.path("bound.h5"), ctx.path("bound.summary.yaml")
    result = ctx.run("run", scene, "-o", out, "--summary", summary_path, "--quiet", expect=3)
    check("lower forces.contact.auto_stiffness.smallest" in result.stderr, result.stderr)
    with open(summary_path) as f:
        run = yaml.safe_load(f)["run"]
    check(run["status"] == "stopped" and "at its bound 1e+06" in run["stopped_because"], run)
    check(run["final_strain"] < 0.3, f"it went on to strain {run['final_strain']}")
    with h5py.File(out, "r") as f:
        status = f.attrs["status"]
        check(status.startswith("stopped: the contact stiffness rule ended its warm-up") and "step" in status, status)
        check(f["final/stiffness"].attrs["stiffness"] == 1e6, dict(f["final/stiffness"].attrs))
        check(len(f["final/position"]) == 100, "no final state")
        # Nothing averaged: the observers start at the end of the warm-up.
        check(all("strain" not in g or len(g["strain"]) == 0 for g in f["observers"].values()), list(f["observers"]))
    check(not os.path.exists(out.replace(".h5", ".checkpoint.h5")), "a checkpoint was left")
    refused = ctx.run("run", scene, "-o", out, "--resume", expect=1)
    check("its scene's rule ended it" in refused.stderr, refused.stderr)
    # The same scene told to continue runs to its end (the default).
    kept = ctx.scene("bound-continue.yaml", AUTO_STIFFNESS_SCENE.replace(rule, stopping.replace("stop", "continue")).format(
        seed=1, strain=0.5, observers=WARMED_UP_OBSERVERS))
    ctx.run("run", kept, "-o", ctx.path("bound-continue.h5"), "--quiet")


COMPRESSED_SCENE = SMALL_SCENE.replace("volume_fraction: 0.3", "volume_fraction: 0.4\ncompression: {{start: 0.3, rate: 0.5}}")


def compression_reaches_the_volume_fraction_before_the_averages(ctx):
    observers = WARMED_UP_OBSERVERS.replace("0.3}", "0.2}")
    text = COMPRESSED_SCENE.format(seed=2, strain=0.3, observers=observers)
    scene = ctx.scene("compressed.yaml", text)
    out, summary_path = ctx.path("compressed.h5"), ctx.path("compressed.summary.yaml")
    ctx.run("run", scene, "-o", out, "--summary", summary_path, "--quiet")
    with h5py.File(out, "r") as f:
        diameters = f["final/diameter"][:]
        box = f["final/box_size"][:]
        phi = np.pi / 6 * np.sum(diameters ** 3) / np.prod(box)
        check(abs(phi - 0.4) < 1e-12, f"final volume fraction {phi}")
        check("reached at strain 0.2" in f["facts"].attrs["compression"], f["facts"].attrs["compression"])
    with open(summary_path) as f:
        summary = yaml.safe_load(f)
    check(float(summary["physics"]["volume_fraction"]) == 0.4, f"summary phi {summary['physics']['volume_fraction']}")
    cases = [
        (COMPRESSED_SCENE.format(seed=2, strain=0.3, observers=WARMED_UP_OBSERVERS.replace("0.3}", "0.1}")),
         "0.1}}", "observers[0].after.strain", "the compression to volume_fraction 0.4 ends there"),
        (COMPRESSED_SCENE.format(seed=2, strain=0.15, observers=observers), "strain: 0.15", "run.strain",
         "a run at least as long as the compression"),
        (COMPRESSED_SCENE.format(seed=2, strain=0.3, observers=observers).replace("start: 0.3", "start: 0.45"),
         "0.45", "compression.start", "a start below volume_fraction 0.4"),
    ]
    for number, (bad, token, key, fragment) in enumerate(cases):
        path = ctx.scene(f"bad{number}.yaml", bad)
        result = ctx.run("validate", path, expect=1)
        match = first_error(result.stderr)
        line, column = line_of(bad, token)
        check(match["key"] == key and int(match["line"]) == line, f"case {number}: {result.stderr}")
        check(fragment in result.stderr, f"case {number}: {fragment!r} not in {result.stderr}")


if __name__ == "__main__":
    case_runner.main(globals(), Context)
