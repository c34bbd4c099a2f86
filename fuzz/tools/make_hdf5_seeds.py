#!/usr/bin/python3
"""Writes the HDF5 seeds of fuzz/corpus/readers/: a tiny run output in thicket's layout
(docs/output-format.md: the root attributes, /scene, /final/ with its contacts, and a
force_network observer with one kept contact snapshot), and damaged copies of it.

    /usr/bin/python3 fuzz/tools/make_hdf5_seeds.py fuzz/corpus/readers

h5py's default (earliest) file format has no checksums in the object headers, so the fuzzer's
byte mutations reach the readers instead of stopping at a checksum."""
import sys
from pathlib import Path

import h5py
import numpy as np

out = Path(sys.argv[1])
text = h5py.string_dtype("utf-8")


def write_output(path, n=4, k=2):
    with h5py.File(path, "w") as f:
        f.attrs.create("format", "thicket-run", dtype=text)
        f.attrs["format_version"] = np.int64(1)
        f.attrs.create("status", "complete", dtype=text)
        f.create_dataset("scene", data="seed: 1\nrun: {steps: 10}\n", dtype=text)
        final = f.create_group("final")
        final["id"] = np.arange(n, dtype=np.int64)
        final["position"] = np.linspace(0.5, 3.5, 3 * n).reshape(n, 3)
        final["velocity"] = np.zeros((n, 3))
        final["angular_velocity"] = np.zeros((n, 3))
        final["diameter"] = np.array([1.0, 1.4] * (n // 2))
        final["box_size"] = np.array([4.0, 4.0, 4.0])
        for name, value in (("shear_offset", 0.25), ("shear_rate", 1.0), ("strain", 0.5), ("time", 0.5)):
            final.attrs[name] = value
        final.attrs["step"] = np.int64(10)
        contacts = final.create_group("contacts")
        contacts["id_i"] = np.array([0, 1][:k], dtype=np.int64)
        contacts["id_j"] = np.array([1, 2][:k], dtype=np.int64)
        contacts["stretch"] = np.full((k, 3), 1e-3)
        network = f.create_group("observers/force_network")
        network.attrs["snapshots_kept"] = np.int64(1)
        grains = network.create_group("grains")
        grains["id"] = np.arange(n, dtype=np.int64)
        grains["radius"] = np.array([0.5, 0.7] * (n // 2))
        grains["species"] = np.array([0, 1] * (n // 2), dtype=np.int64)
        snap = network.create_group("snapshot_0")
        for name, value in (("strain", 0.5), ("step", 10.0), ("time", 0.5), ("shear_offset", 0.25), ("shear_rate", 1.0)):
            snap.attrs[name] = value
        snap["box_size"] = np.array([4.0, 4.0, 4.0])
        snap["position"] = np.linspace(0.5, 3.5, 3 * n).reshape(n, 3)
        snap["i"] = np.array([0, 1][:k], dtype=np.int64)
        snap["j"] = np.array([1, 2][:k], dtype=np.int64)
        snap["state"] = np.array([1, 2][:k], dtype=np.int64)
        snap["normal_contact"] = np.array([0.5, 1.5][:k])
        snap["normal_lubrication"] = np.array([0.1, 0.2][:k])
        snap["tangential"] = np.full((k, 3), 0.1)
        snap["branch"] = np.full((k, 3), 0.55)
        snap["image"] = np.zeros((k, 3), dtype=np.int64)


write_output(out / "run-output.h5")
data = (out / "run-output.h5").read_bytes()
# Damaged copies: cut short (a killed writer), a zeroed stretch in the middle, flipped bytes.
(out / "run-output-truncated.h5").write_bytes(data[: len(data) // 2])
middle = len(data) // 2
(out / "run-output-zeroed.h5").write_bytes(data[:middle] + bytes(256) + data[middle + 256:])
flipped = bytearray(data)
for at in range(600, len(flipped), 997):
    flipped[at] ^= 0xFF
(out / "run-output-flipped.h5").write_bytes(bytes(flipped))
# A file whose /final/ lacks the velocities (optional) and whose contacts disagree in length.
with h5py.File(out / "run-output-odd.h5", "w") as f:
    final = f.create_group("final")
    final["id"] = np.array([0, -1], dtype=np.int64)
    final["position"] = np.zeros((2, 3))
    final["diameter"] = np.array([1.0, 1.0])
    final["box_size"] = np.array([2.0, 2.0])
    final["shear_offset"] = np.zeros(0)
    final.create_group("contacts")["id_i"] = np.array([0.5])
for path in sorted(out.glob("run-output*.h5")):
    print(path, path.stat().st_size)


# The same layout as a structured input (fuzz/hdf5_spec.hpp), and variants of it.
def spec_of(path):
    lines = ["#--hdf5"]

    def attributes(name, obj):
        for key, value in obj.attrs.items():
            if isinstance(value, (bytes, str)):
                lines.append(f"s {name} {key} {value.decode() if isinstance(value, bytes) else value}")
            else:
                lines.append(f"a {name} {key} {'i' if np.issubdtype(np.asarray(value).dtype, np.integer) else 'f'} {value}")

    def visit(name, obj):
        full = "/" + name
        if isinstance(obj, h5py.Dataset):
            if obj.dtype.kind in "OSU":
                lines.append(f"t {full} " + obj[()].decode().replace("\n", "\\n"))
            else:
                shape = "x".join(str(d) for d in obj.shape) or "-"
                values = " ".join(repr(float(v)) for v in np.asarray(obj[()]).ravel())
                lines.append(f"d {full} {'i' if obj.dtype.kind == 'i' else 'f'} {shape} {values}")
        attributes(full, obj)

    with h5py.File(path, "r") as f:
        attributes("/", f)
        f.visititems(visit)
    return "\n".join(lines) + "\n"


spec = spec_of(out / "run-output.h5")
(out / "spec-run-output.txt").write_text(spec)
(out / "spec-final-only.txt").write_text("\n".join(l for l in spec.splitlines() if "/observers" not in l) + "\n")
(out / "spec-odd-shapes.txt").write_text(
    "#--hdf5\nd /final/id i 3 0 1 2\nd /final/position f 3x2 1 2\nd /final/diameter i 3 1\n"
    "d /final/box_size f 1x3 4\nd /final/velocity f 3x3x1\nd /final/shear_offset f -\n"
    "d /final/contacts/id_i f 1 0.5\nd /final/contacts/id_j i 1 -1\nd /final/contacts/stretch f 1x3\n"
    "d /observers/force_network/grains/id i 2\nd /observers/force_network/snapshot_0/image i 0\n")
