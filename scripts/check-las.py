#!/usr/bin/env python3
"""Reads a LAS/LAZ file with laspy (an independent reader) and prints what the tests check, as
JSON: header version and point format, global encoding bits, GUID and creation date, the legacy
counts (read from the header's bytes), the WKT record, counts, header bounds, scales and
offsets, the points' own bounds, counts by return and by class, the extra bytes' names and GPS
time range, and the first and last points with every field lidarfuse writes (extra bytes by
name).

Usage: check-las.py FILE.las|FILE.laz   (needs laspy with lazrs: pip install "laspy[lazrs]")
"""
import json

import numpy
import struct
import sys

import laspy


def point(las, i):
    return {
        "x": float(las.x[i]),
        "y": float(las.y[i]),
        "z": float(las.z[i]),
        "gps_time": float(las.gps_time[i]),
        "intensity": int(las.intensity[i]),
        "return_number": int(las.return_number[i]),
        "number_of_returns": int(las.number_of_returns[i]),
        "user_data": int(las.user_data[i]),
        "scan_angle_deg": float(las.scan_angle[i]) * 0.006,
        "point_source_id": int(las.point_source_id[i]),
        "classification": int(las.classification[i]),
        **{name: float(numpy.asarray(las[name])[i]) for name in extra_names(las)},
    }


def extra_names(las):
    return list(las.point_format.extra_dimension_names)


def legacy_counts(path):
    with open(path, "rb") as f:
        head = f.read(131)
    return list(struct.unpack_from("<6I", head, 107))


def main(path):
    las = laspy.read(path)
    h = las.header
    wkt = None
    for v in list(h.vlrs) + list(getattr(las, "evlrs", None) or []):
        if v.user_id == "LASF_Projection" and v.record_id == 2112:
            raw = v.record_data_bytes() if hasattr(v, "record_data_bytes") else v.string.encode()
            wkt = raw.decode("utf-8", "replace").rstrip("\x00")
    n = len(las.points)
    out = {
        "version": f"{h.version.major}.{h.version.minor}",
        "point_format": h.point_format.id,
        "global_encoding_gps_standard": bool(h.global_encoding.gps_time_type.value),
        "global_encoding_wkt": bool(h.global_encoding.wkt),
        "wkt": wkt,
        "count": n,
        "header_count": int(h.point_count),
        "mins": [float(v) for v in h.mins],
        "maxs": [float(v) for v in h.maxs],
        "scales": [float(v) for v in h.scales],
        "offsets": [float(v) for v in h.offsets],
        "file_source_id": int(h.file_source_id),
        "guid": str(h.uuid),
        "creation_date": h.creation_date.isoformat() if h.creation_date else None,
        "legacy_counts": legacy_counts(path),
        "extra_bytes": extra_names(las),
        "by_class": {str(c): int((las.classification == c).sum()) for c in sorted(set(int(v) for v in las.classification))} if n else {},
        "data_mins": [float(min(c)) for c in (las.x, las.y, las.z)] if n else None,
        "data_maxs": [float(max(c)) for c in (las.x, las.y, las.z)] if n else None,
        "points_by_return": [int(v) for v in h.number_of_points_by_return],
        "gps_time_range": [float(min(las.gps_time)), float(max(las.gps_time))] if n else None,
        "first": point(las, 0) if n else None,
        "last": point(las, n - 1) if n else None,
    }
    print(json.dumps(out))


if __name__ == "__main__":
    main(sys.argv[1])
