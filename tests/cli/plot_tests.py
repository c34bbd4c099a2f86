#!/usr/bin/python3
"""scripts/plot.py on real run outputs: it writes the PNGs it announces and skips what is missing.

Same calling convention as cli_tests.py: `plot_tests.py CASE --thicket BIN --source DIR --workdir DIR`.
"""
import case_runner
import os
import shutil
import subprocess
import sys

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"

SCENE = """\
seed: 2
particles: {{count: 100, diameters: [1.0, 1.4]}}
volume_fraction: 0.3
flow: {{shear_rate: 1.0, stokes_number: 0.1}}
forces:
  contact: {{stiffness: 1.0e4, friction: {friction}}}
  drag: {{}}
run: {{strain: 0.3}}
observers:
{observers}
"""


def check(condition, message):
    if not condition:
        raise AssertionError(message)


class Context:
    def __init__(self, thicket, source, workdir):
        self.thicket, self.source, self.workdir = thicket, source, workdir

    def path(self, name):
        return os.path.join(self.workdir, name)

    def run_scene(self, name, friction, observers):
        scene = self.path(f"{name}.yaml")
        with open(scene, "w") as f:
            f.write(SCENE.format(friction=friction, observers="".join(f"  - {o}\n" for o in observers)))
        out = self.path(f"{name}.h5")
        result = subprocess.run([self.thicket, "run", scene, "-o", out, "--quiet"], capture_output=True, text=True,
                                timeout=280)
        check(result.returncode == 0, f"thicket run failed:\n{result.stderr}")
        return out

    def plot(self, *args):
        script = os.path.join(self.source, "scripts", "plot.py")
        result = subprocess.run([script, *args], cwd=self.workdir, capture_output=True, text=True, timeout=280)
        check(result.returncode == 0, f"plot.py {' '.join(args)} exited {result.returncode}:\n{result.stderr}")
        return result


def check_pngs(stdout, expected):
    written = stdout.split()
    check(sorted(os.path.basename(p) for p in written) == sorted(expected), f"plot.py wrote {written}, expected {expected}")
    for path in written:
        check(os.path.isfile(path) and os.path.getsize(path) > 1000, f"{path} missing or empty")
        with open(path, "rb") as f:
            check(f.read(8) == PNG_MAGIC, f"{path} is not a PNG")


def plots_every_figure_of_a_full_run(ctx):
    every = "every: {strain: 0.02}"
    out = ctx.run_scene("full", 0.5, [f"{{type: rheology, {every}}}", f"{{type: coordination, {every}}}",
                                      f"{{type: force_distribution, {every}}}"])
    folder = ctx.path("figures")
    result = ctx.plot(out, "-o", folder)
    check_pngs(result.stdout, ["rheology_eta_s.png", "coordination_Z.png", "force_distribution_p_theta.png",
                               "force_distribution_p_tangential.png"])
    check(all(os.path.dirname(p) == folder for p in result.stdout.split()), "PNGs not in the -o folder")
    # Without -o the figures go beside the file, in <stem>_plots/.
    result = ctx.plot(out)
    check(all(os.path.dirname(p) == ctx.path("full_plots") for p in result.stdout.split()), result.stdout)


def skips_what_the_file_does_not_have(ctx):
    # A frictionless run with a named coordination observer and no rheology or force distribution.
    out = ctx.run_scene("partial", 0.0, ["{type: coordination, name: contacts, every: {strain: 0.05}}",
                                         "{type: force_distribution, every: {strain: 0.05}}"])
    result = ctx.plot(out, "-o", ctx.path("partial_figures"))
    check_pngs(result.stdout, ["contacts_Z.png", "force_distribution_p_theta.png"])
    check("no rheology observer" in result.stderr, f"no message about the missing rheology:\n{result.stderr}")
    check("tangential" in result.stderr, f"no message about the missing tangential distribution:\n{result.stderr}")


if __name__ == "__main__":
    case_runner.main(globals(), Context)
