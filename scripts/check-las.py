#!/usr/bin/env python3
"""Reads a LAS/LAZ file with laspy (an independent reader) and prints what the tests check, as
JSON: header version and point format, global encoding bits, the WKT record, counts, header
bounds, scales and offsets, the points' own bounds, counts by return and GPS time range, and
the first and last points with every field lidarfuse writes.

Usage: check-las.py FILE.las|FILE.laz   (needs laspy with lazrs: pip install "laspy[lazrs]")
"""
import json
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
    }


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
