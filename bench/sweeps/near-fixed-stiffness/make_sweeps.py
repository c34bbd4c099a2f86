#!/usr/bin/python3
"""Writes single-step.yaml and substeps.yaml: the near points of configs/paper-small (k_n >= 3.5e7
held by the stiffness rule, no critical load) at the k_n the committed run's rule held
(docs/reproduction/data/paper-small), with the single step and with the contacts on substeps.

    /usr/bin/python3 bench/sweeps/near-fixed-stiffness/make_sweeps.py
"""
import json
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
DATA = HERE.parents[2] / "docs" / "reproduction" / "data" / "paper-small"


def near_points():
    index = yaml.safe_load((DATA / "index.yaml").read_text())
    points = []
    for entry in index["points"]:
        summary = yaml.safe_load((DATA / entry["summary"]).read_text())
        data = json.loads((DATA / entry["data"]).read_text())
        stiffness = float(summary["physics"]["contact_stiffness"])
        if data["critical_load"] == 0.0 and stiffness >= 3.5e7:
            points.append((data["mu"], data["phi"], stiffness))
    return points


def write(name, extra, comment):
    lines = [f"# {comment}", "# Written by make_sweeps.py from docs/reproduction/data/paper-small; bench/sweeps/README.md.",
             "base: base.yaml", f"output: results-{Path(name).stem}", "grid:"]
    for mu, phi, stiffness in near_points():
        lines.append(f"- {{forces.contact.friction: [{mu!r}], volume_fraction: [{phi!r}], "
                     f"forces.contact.stiffness: [{stiffness!r}]{extra}}}")
    (HERE / name).write_text("\n".join(lines) + "\n")


write("single-step.yaml", "", "The near points at the committed run's k_n, one step (configs/paper-small's integrator).")
write("substeps.yaml", ", integrator.multiple_timestep.inner: [contact]",
      "The same points with the contacts on substeps (integrator.multiple_timestep, touching_pairs: inner).")
