#!/usr/bin/env python3
"""Rewrites a ROS 2 bag's Velodyne packets with independent writers, for lidarfuse's bag tests.

    make-bags.py BAG_DIR OUT_DIR

BAG_DIR is a rosbag2 directory (metadata.yaml and .db3) with a velodyne_msgs/msg/VelodyneScan
topic. Written in OUT_DIR, each holding the same packets with the same stamps:

* rosbags-mcap/      rosbag2 with MCAP storage, by rosbags' rosbag2 writer;
* mcap-zstd.mcap     by the mcap package's writer, zstd chunks (its default), with a summary;
* mcap-lz4.mcap      the same, lz4 chunks;
* mcap-none.mcap     the same, uncompressed chunks, and no summary section;
* mcap-overlap.mcap  zstd chunks of two messages each, written 0 2 1 3: chunks overlap in time;
* mcap-loose.mcap    no chunks at all (messages in the data section);
* ros1-none.bag, ros1-bz2.bag, ros1-lz4.bag   ROS 1 bags by rosbags' rosbag1 writer (the
                     messages converted CDR to ROS 1 by rosbags' typestore).

The mcap package writes raw CDR bytes (no serialisation of its own); rosbags re-serialises.
"""

import sys
from pathlib import Path

from rosbags.rosbag1 import Writer as Writer1
from rosbags.rosbag2 import Reader as Reader2
from rosbags.rosbag2 import Writer as Writer2
from rosbags.rosbag2.enums import StoragePlugin
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

VELODYNE_MSGS = {
    "velodyne_msgs/msg/VelodynePacket": "builtin_interfaces/Time stamp\nuint8[1206] data\n",
    "velodyne_msgs/msg/VelodyneScan": "std_msgs/Header header\nvelodyne_msgs/VelodynePacket[] packets\n",
}

ROS2MSG = (
    "std_msgs/Header header\nVelodynePacket[] packets\n"
    "================================================================================\n"
    "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"
    "================================================================================\n"
    "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"
    "================================================================================\n"
    "MSG: velodyne_msgs/VelodynePacket\nbuiltin_interfaces/Time stamp\nuint8[1206] data\n"
)


def typestore(store):
    ts = get_typestore(store)
    types = {}
    for name, text in VELODYNE_MSGS.items():
        types.update(get_types_from_msg(text, name))
    ts.register(types)
    return ts


def main():
    src, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    ts2 = typestore(Stores.ROS2_HUMBLE)
    ts1 = typestore(Stores.ROS1_NOETIC)
    with Reader2(src) as r:
        conns = [c for c in r.connections if c.msgtype == "velodyne_msgs/msg/VelodyneScan"]
        msgs = [(c.topic, t, raw) for c, t, raw in r.messages(connections=conns)]
    topic = msgs[0][0]

    w = Writer2(out / "rosbags-mcap", version=9, storage_plugin=StoragePlugin.MCAP)
    with w:
        c = w.add_connection(topic, "velodyne_msgs/msg/VelodyneScan", typestore=ts2)
        for _, t, raw in msgs:
            w.write(c, t, raw)

    from mcap.writer import CompressionType, IndexType, Writer as McapWriter

    one = len(msgs[0][2])
    bare = dict(index_types=IndexType.NONE, use_summary_offsets=False, use_statistics=False,
                repeat_channels=False, repeat_schemas=False)
    for name, comp, summary, chunk, order, extra in [
        ("mcap-zstd.mcap", CompressionType.ZSTD, True, 512 * 1024, [0, 1, 2, 3], {}),
        ("mcap-lz4.mcap", CompressionType.LZ4, True, 512 * 1024, [0, 1, 2, 3], {}),
        ("mcap-none.mcap", CompressionType.NONE, False, 512 * 1024, [0, 1, 2, 3], bare),
        ("mcap-overlap.mcap", CompressionType.ZSTD, True, one + one // 2, [0, 2, 1, 3], {}),
        ("mcap-loose.mcap", CompressionType.NONE, True, 512 * 1024, [0, 1, 2, 3],
         dict(use_chunking=False)),
    ]:
        with open(out / name, "wb") as f:
            mw = McapWriter(f, compression=comp, chunk_size=chunk, **extra)
            mw.start(profile="ros2", library="make-bags.py")
            sid = mw.register_schema("velodyne_msgs/msg/VelodyneScan", "ros2msg", ROS2MSG.encode())
            cid = mw.register_channel(topic, "cdr", sid)
            for i in order:
                _, t, raw = msgs[i]
                mw.add_message(cid, log_time=t, publish_time=t, data=raw, sequence=i)
            mw.finish()
        if name == "mcap-overlap.mcap":
            from mcap.reader import make_reader
            with open(out / name, "rb") as f:
                chunks = make_reader(f).get_summary().chunk_indexes
            spans = sorted((c.message_start_time, c.message_end_time) for c in chunks)
            assert any(b[0] < a[1] for a, b in zip(spans, spans[1:])), spans
        if not summary:
            # Cut the summary section off as a recorder that died would: keep the data section
            # up to its Data End record, then the footer magic is gone too.
            data = (out / name).read_bytes()
            end = data.rfind(b"\x0f\x04\x00\x00\x00\x00\x00\x00\x00")
            (out / name).write_bytes(data[: end + 13])

    for name, comp in [("ros1-none.bag", None), ("ros1-bz2.bag", Writer1.CompressionFormat.BZ2),
                       ("ros1-lz4.bag", Writer1.CompressionFormat.LZ4)]:
        path = out / name
        path.unlink(missing_ok=True)
        w = Writer1(path)
        if comp is not None:
            w.set_compression(comp)
        with w:
            c = w.add_connection(topic, "velodyne_msgs/msg/VelodyneScan", typestore=ts1)
            for _, t, raw in msgs:
                w.write(c, t, ts2.cdr_to_ros1(raw, "velodyne_msgs/msg/VelodyneScan"))


if __name__ == "__main__":
    main()
