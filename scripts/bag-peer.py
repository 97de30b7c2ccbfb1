#!/usr/bin/env python3
"""Times the peers' readers over a recording's messages, for BENCHMARKS.md.

    bag-peer.py RECORDING.mcap [RUNS]

Reads every message of the file with the `mcap` package's reader (raw bytes, decompressed
chunks, log-time order) and with rosbags' AnyReader (raw bytes; then also `deserialize_cdr` of
each VelodyneScan),
RUNS times each (default 5), and prints the median seconds and MB/s of message bytes.
"""

import statistics
import sys
import time
from pathlib import Path


def mcap_raw(path):
    from mcap.reader import make_reader

    n = 0
    with open(path, "rb") as f:
        for _, _, message in make_reader(f).iter_messages(log_time_order=True):
            n += len(message.data)
    return n


def rosbags_raw(path, deserialize):
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS2_HUMBLE)
    types = {}
    for name, text in {
        "velodyne_msgs/msg/VelodynePacket": "builtin_interfaces/Time stamp\nuint8[1206] data\n",
        "velodyne_msgs/msg/VelodyneScan": "std_msgs/Header header\nvelodyne_msgs/VelodynePacket[] packets\n",
    }.items():
        types.update(get_types_from_msg(text, name))
    store.register(types)
    n = 0
    with AnyReader([Path(path)], default_typestore=store) as r:
        for conn, _, raw in r.messages():
            n += len(raw)
            if deserialize and conn.msgtype == "velodyne_msgs/msg/VelodyneScan":
                scan = store.deserialize_cdr(raw, conn.msgtype)
                assert len(scan.packets) > 0
    return n


def main():
    path = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    for name, f in [
        ("mcap (raw messages)", lambda: mcap_raw(path)),
        ("rosbags (raw messages)", lambda: rosbags_raw(path, False)),
        ("rosbags (deserialize_cdr)", lambda: rosbags_raw(path, True)),
    ]:
        times = []
        for _ in range(runs):
            t = time.perf_counter()
            n = f()
            times.append(time.perf_counter() - t)
        m = statistics.median(times)
        print(f"{name}: median {m * 1e3:.1f} ms of {runs}, {n / m / 1e6:.0f} MB/s of {n} message bytes")


if __name__ == "__main__":
    main()
