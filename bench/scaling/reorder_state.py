#!/usr/bin/python3
"""Copies a thicket output file's /final/ state with the particles in a new memory order.

The physical state (positions, velocities, box, shear offset, tangential springs) is unchanged;
only the order of the particles in the arrays changes, and the ids are renumbered 0..N-1 in the
new order (so ids still ascend with the index, which thicket's contact history relies on for its
sequential look-up). Starting a run from the copy (particles.from) and from the original measures
what memory locality alone costs the stepping loop:

  --order cells   sort by the cell of a grid of width --cell (default 1.7, the neighbour cutoff
                  of the scaling scene: largest diameter 1.4 + skin 0.3), cells numbered z-major,
                  then y, then x, as thicket's CellGrid numbers them
  --order morton  the same cells along a Morton (Z-order) curve: the bits of the three cell
                  indices interleaved, so that cells near in space are near in memory in all
                  three directions, not only along the fastest one
  --order random  a random permutation (the order random insertion produces anyway)
"""

import argparse
import sys

import h5py
import numpy as np


def cell_order(position: np.ndarray, box: np.ndarray, cell: float) -> np.ndarray:
    counts = np.maximum(1, np.floor(box / cell)).astype(np.int64)
    width = box / counts
    c = np.clip(np.floor(position / width).astype(np.int64), 0, counts - 1)
    flat = (c[:, 2] * counts[1] + c[:, 1]) * counts[0] + c[:, 0]
    return np.argsort(flat, kind="stable")


ORDERS = ["cells", "morton", "random"]


def spread_bits(value: np.ndarray) -> np.ndarray:
    """The bits of value (< 2^21) moved to every third position: b0 -> 0, b1 -> 3, b2 -> 6, ..."""
    v = value.astype(np.uint64) & np.uint64(0x1FFFFF)
    for shift, mask in ((32, 0x1F00000000FFFF), (16, 0x1F0000FF0000FF), (8, 0x100F00F00F00F00F),
                        (4, 0x10C30C30C30C30C3), (2, 0x1249249249249249)):
        v = (v | (v << np.uint64(shift))) & np.uint64(mask)
    return v


def morton_order(position: np.ndarray, box: np.ndarray, cell: float) -> np.ndarray:
    counts = np.maximum(1, np.floor(box / cell)).astype(np.int64)
    width = box / counts
    c = np.clip(np.floor(position / width).astype(np.int64), 0, counts - 1)
    key = spread_bits(c[:, 0]) | (spread_bits(c[:, 1]) << np.uint64(1)) | (spread_bits(c[:, 2]) << np.uint64(2))
    return np.argsort(key, kind="stable")


def reorder(source_path, target_path, order_name: str = "cells", cell: float = 1.7, seed: int = 1) -> int:
    """Writes source_path's /final/ state to target_path in the memory order order_name; returns N."""
    with h5py.File(source_path, "r") as source, h5py.File(target_path, "w") as target:
        for key, value in source.attrs.items():
            target.attrs[key] = value
        if "scene" in source:
            source.copy("scene", target)
        final = source["final"]
        position = final["position"][...]
        box = final["box_size"][...]
        if order_name == "cells":
            order = cell_order(position, box, cell)
        elif order_name == "morton":
            order = morton_order(position, box, cell)
        else:
            order = np.random.default_rng(seed).permutation(len(position))
        old_ids = final["id"][...]
        new_id_of_old = np.empty(old_ids.max() + 1, dtype=np.int64)
        new_id_of_old[old_ids[order]] = np.arange(len(order), dtype=np.int64)

        out = target.create_group("final")
        for key, value in final.attrs.items():
            out.attrs[key] = value
        out["box_size"] = box
        out["id"] = np.arange(len(order), dtype=np.int64)
        for name in ("position", "velocity", "angular_velocity", "diameter"):
            if name in final:
                out[name] = final[name][...][order]
        if "contacts" in final:
            contacts = final["contacts"]
            i = new_id_of_old[contacts["id_i"][...]]
            j = new_id_of_old[contacts["id_j"][...]]
            stretch = contacts["stretch"][...]
            # Canonical form id_i < id_j with the stretch seen from id_i (-s seen from the other).
            swap = i > j
            i[swap], j[swap] = j[swap], i[swap]
            stretch[swap] = -stretch[swap]
            group = out.create_group("contacts")
            group["id_i"], group["id_j"], group["stretch"] = i, j, stretch
    return len(order)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("source", help="thicket output file with a /final/ group")
    parser.add_argument("target", help="file to write (only /final/ and the root attributes are copied)")
    parser.add_argument("--order", choices=ORDERS, default="cells")
    parser.add_argument("--cell", type=float, default=1.7, help="cell width for --order cells and morton (default %(default)s)")
    parser.add_argument("--seed", type=int, default=1, help="seed for --order random")
    args = parser.parse_args()
    count = reorder(args.source, args.target, args.order, args.cell, args.seed)
    print(f"reorder_state: {count} particles, order {args.order}, written to {args.target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
