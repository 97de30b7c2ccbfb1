#!/usr/bin/env python3
"""Times the peer decoder velodyne_decoder (PyPI `velodyne-decoder`) on a capture, on one thread.

Prints points per second decoding (a) from the pcap file with `read_pcap` and (b) from memory:
data-packet payloads read into a list first, then fed to `StreamDecoder.decode`. Run it in a
venv with `pip install velodyne-decoder==3.1.0 numpy`.

usage: peer-velodyne-decoder.py CAPTURE.pcap [--model VLP-16] [--repeat 3]
"""
import argparse
import struct
import time

import velodyne_decoder as vd


def payloads(path):
    data = open(path, "rb").read()
    pos, out = 24, []
    while pos + 16 <= len(data):
        sec, usec, cap, _ = struct.unpack_from("<IIII", data, pos)
        frame = data[pos + 16 : pos + 16 + cap]
        if len(frame) == 42 + 1206 and struct.unpack_from(">H", frame, 36)[0] == 2368:
            out.append((sec + usec * 1e-6, frame[42:]))
        pos += 16 + cap
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("capture")
    ap.add_argument("--model", default="VLP16", help="a velodyne_decoder.Model name")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    config = vd.Config(model=vd.Model.__members__[a.model], min_range=0.0)
    best_file = best_mem = 0.0
    for _ in range(a.repeat):
        t0 = time.perf_counter()
        n = sum(len(cloud) for _, cloud in vd.read_pcap(a.capture, config))
        best_file = max(best_file, n / (time.perf_counter() - t0))
    packets = payloads(a.capture)
    for _ in range(a.repeat):
        dec = vd.StreamDecoder(config)
        t0 = time.perf_counter()
        m = 0
        for stamp, p in packets:
            r = dec.decode(stamp, p)
            if r is not None:
                m += len(r[1])
        best_mem = max(best_mem, m / (time.perf_counter() - t0))
    print(f"velodyne_decoder {getattr(vd, '__version__', '?')}: {n} points")
    print(f"  from file:   {best_file / 1e6:.1f} M points/s")
    print(f"  from memory: {best_mem / 1e6:.1f} M points/s ({len(packets)} packets, {m} points in whole scans)")


if __name__ == "__main__":
    main()
