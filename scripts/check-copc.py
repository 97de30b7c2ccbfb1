#!/usr/bin/env python3
"""A COPC file read by two independent readers, printed as JSON for the Rust tests.

  check-copc.py CLOUD.copc.laz CLOUD.laz

laspy's CopcReader (which places nodes by the COPC info VLR's cube, as the spec says):
every point (compared with the plain LAZ of the same run), a bounds query (the middle third
of the cloud in x and y) against a count of the LAZ's points in the same box, and level
queries. copclib (the reference implementation's bindings): the hierarchy, points per
depth, and every node's points decoded by its own LAZ decoder and checked against the
node's cube computed here from the info VLR.
"""
import json
import sys

import copclib
import laspy
import numpy as np


def fields(p):
    return np.stack([p.X, p.Y, p.Z, p.intensity, p.classification,
                     (np.asarray(p.gps_time) * 1e6).round().astype(np.int64)], axis=1)


def sorted_rows(a):
    return a[np.lexsort(a.T[::-1])]


copc_path, laz_path = sys.argv[1], sys.argv[2]
laz = laspy.read(laz_path)
out = {}

with laspy.CopcReader.open(copc_path) as r:
    info = r.copc_info
    everything = r.query()
    h = r.header
    lo, hi = np.asarray(h.mins), np.asarray(h.maxs)
    box_lo = lo + (hi - lo) * np.array([1 / 3, 1 / 3, 0.0])
    box_hi = lo + (hi - lo) * np.array([2 / 3, 2 / 3, 1.0])
    box = r.spatial_query(laspy.copc.Bounds(box_lo, box_hi))
    # laspy's own rule: the box rounded to the integer grid, ends included.
    lo_i = np.round((box_lo - h.offsets) / h.scales).astype(np.int64)
    hi_i = np.round((box_hi - h.offsets) / h.scales).astype(np.int64)
    inside = np.ones(len(laz.X), dtype=bool)
    for axis, v in enumerate([laz.X, laz.Y, laz.Z]):
        v = np.asarray(v, dtype=np.int64)
        inside &= (lo_i[axis] <= v) & (v <= hi_i[axis])
    out["laspy"] = {
        "center": [float(v) for v in info.center],
        "halfsize": float(info.halfsize),
        "spacing": float(info.spacing),
        "header_points": int(h.point_count),
        "points": len(everything),
        "same_points_as_laz": bool(np.array_equal(sorted_rows(fields(everything)),
                                                  sorted_rows(fields(laz)))),
        "ring_and_sweep_kept": bool(
            np.array_equal(np.sort(np.asarray(everything["ring"])), np.sort(np.asarray(laz["ring"])))
            and np.array_equal(np.sort(np.asarray(everything["sweep"])),
                               np.sort(np.asarray(laz["sweep"])))),
        "box_points": len(box),
        "box_points_in_laz": int(inside.sum()),
        "levels_0_to": [len(r.level_query(range(0, d + 1))) for d in range(4)],
    }

c = copclib.FileReader(copc_path)
ci = c.copc_config.copc_info
center = np.array([ci.center_x, ci.center_y, ci.center_z])
hd = c.copc_config.las_header
scale = np.array([hd.scale.x, hd.scale.y, hd.scale.z])
by_depth = {}
outside = 0
counted = 0
for n in c.GetAllNodes():
    d = n.key.d
    by_depth[d] = by_depth.get(d, 0) + n.point_count
    if n.point_count == 0:
        continue
    p = c.GetPoints(n)
    counted += len(p)
    side = 2 * ci.halfsize / 2 ** d
    nlo = center - ci.halfsize + side * np.array([n.key.x, n.key.y, n.key.z])
    nhi = nlo + side
    xyz = np.stack([np.asarray(p.x), np.asarray(p.y), np.asarray(p.z)], axis=1)
    outside += int(np.sum(np.any((xyz < nlo - scale / 2) | (xyz > nhi + scale / 2), axis=1)))
out["copclib"] = {
    "nodes": len(c.GetAllNodes()),
    "points": sum(by_depth.values()),
    "decoded": counted,
    "by_depth": [by_depth.get(d, 0) for d in range(max(by_depth) + 1)],
    "max_depth": c.GetMaxDepth(),
    "outside_their_node": outside,
    "spacing": ci.spacing,
}
print(json.dumps(out))
