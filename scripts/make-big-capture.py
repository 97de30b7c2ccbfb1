#!/usr/bin/env python3
"""Makes a large Velodyne capture by repeating a real one with shifted times.

Each repetition of the source capture is shifted by the source's duration plus one packet
period, in both the pcap record times and the sensor timestamps inside data (byte 1200) and
position (byte 198) packets; the sensor clock is also moved so that the output crosses the top
of an hour. Payload bytes are otherwise unchanged. Deterministic: no randomness.

usage: make-big-capture.py SOURCE.pcap OUTPUT.pcap [--bytes N]   (default N = 1.1e9)
"""
import argparse
import struct
import sys

HOUR_US = 3_600_000_000


def records(data):
    pos = 24
    while pos + 16 <= len(data):
        sec, usec, cap, orig = struct.unpack_from("<IIII", data, pos)
        yield sec * 1_000_000 + usec, data[pos + 16 : pos + 16 + cap], orig
        pos += 16 + cap


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("source")
    ap.add_argument("output")
    ap.add_argument("--bytes", type=float, default=1.1e9)
    args = ap.parse_args()
    data = open(args.source, "rb").read()
    if struct.unpack_from("<I", data, 0)[0] != 0xA1B2C3D4:
        sys.exit("source must be a little-endian microsecond pcap")
    recs = list(records(data))
    tohs = [struct.unpack_from("<I", f, 42 + 1200)[0] for _, f, _ in recs if len(f) == 42 + 1206]
    toh0 = tohs[0]
    # Sensor span of the data packets plus one VLP-16 packet period: the repetitions follow
    # each other without a time gap.
    step_us = tohs[-1] - tohs[0] + 1327
    # Place the sensor clock 10 minutes before the top of an hour at the start.
    clock_shift = (HOUR_US - 600_000_000 - toh0) % HOUR_US
    written = 0
    rep = 0
    with open(args.output, "wb") as out:
        out.write(data[:24])
        written += 24
        while written < args.bytes:
            shift = rep * step_us
            for t, frame, orig in recs:
                f = bytearray(frame)
                for at, size in ((42 + 1200, 1206), (42 + 198, 512)):
                    if len(f) == 42 + size:
                        ts = struct.unpack_from("<I", f, at)[0]
                        struct.pack_into("<I", f, at, (ts + clock_shift + shift) % HOUR_US)
                t2 = t + shift
                out.write(struct.pack("<IIII", t2 // 1_000_000, t2 % 1_000_000, len(f), orig))
                out.write(f)
                written += 16 + len(f)
            rep += 1
    print(f"{args.output}: {written} bytes, {rep} repetitions of {args.source}")


if __name__ == "__main__":
    main()
