"""Reads a run's trajectory files with readers that are not lidarfuse's, and checks them
against its CSVs. Prints one JSON object of the worst disagreements (metres, degrees).

  check-trajectories.py STEM EPSG ROLL,PITCH,YAW

ROLL,PITCH,YAW is the run's boresight, degrees: the LiDAR's axes are the vehicle's turned by it.

STEM is the cloud's path without its extension (STEM.poses.tum, .poses.kitti, .poses.times,
.poses.csv, .trajectory.sbet and .trajectory.csv are read). The TUM and KITTI files are read
by evo (its file_interface) and the pose counts taken from `evo_traj`'s own summary; the SBET
by numpy with the record layout of the format's published description (Applanix's SBET: 17
little-endian doubles per record: time of week s, latitude rad, longitude rad, height m,
velocity x/y/z m/s, roll, pitch, platform heading rad, wander angle rad, accelerations x/y/z,
angular rates x/y/z), its positions taken into the CRS by pyproj.
"""
import csv, json, os, subprocess, sys

import numpy as np
import pyproj
from evo.tools import file_interface

stem, epsg = sys.argv[1], int(sys.argv[2])
b_roll, b_pitch, b_yaw = (float(v) for v in sys.argv[3].split(","))


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def attitude(heading_deg, pitch_deg, roll_deg):
    """Rz(-heading) Rx(pitch) Ry(roll): the vehicle's x right, y forward, z up into the CRS's."""
    h, p, r = np.radians([heading_deg, pitch_deg, roll_deg])
    rz = np.array([[np.cos(-h), -np.sin(-h), 0], [np.sin(-h), np.cos(-h), 0], [0, 0, 1]])
    rx = np.array([[1, 0, 0], [0, np.cos(p), -np.sin(p)], [0, np.sin(p), np.cos(p)]])
    ry = np.array([[np.cos(r), 0, np.sin(r)], [0, 1, 0], [-np.sin(r), 0, np.cos(r)]])
    return rz @ rx @ ry


def angle_deg(a, b):
    """The angle of the turn between two rotation matrices, degrees: atan2 of its sine (from
    the skew part) and cosine (from the trace), exact for small angles, where an arccos of the
    trace alone turns a 1e-9 rounding into 0.003 degrees."""
    m = a.T @ b
    sin = np.linalg.norm([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]]) / 2
    cos = (np.trace(m) - 1) / 2
    return float(np.degrees(np.arctan2(sin, cos)))


out = {}
poses = rows(stem + ".poses.csv")
xyz = np.array([[float(r[k]) for k in ("x_m", "y_m", "z_m")] for r in poses])
boresight = attitude(b_yaw, b_pitch, b_roll)
rot = [
    attitude(float(r["heading_deg"]), float(r["pitch_deg"]), float(r["roll_deg"])) @ boresight
    for r in poses
]
times = np.array([float(r["gps_time_s"]) for r in poses])

tum = file_interface.read_tum_trajectory_file(stem + ".poses.tum")
out["tum_poses"] = int(tum.num_poses)
out["tum_time_s"] = float(np.abs(tum.timestamps - times).max())
out["tum_position_m"] = float(np.abs(tum.positions_xyz - xyz).max())
out["tum_angle_deg"] = max(angle_deg(a[:3, :3], b) for a, b in zip(tum.poses_se3, rot))

kitti = file_interface.read_kitti_poses_file(stem + ".poses.kitti")
out["kitti_poses"] = int(kitti.num_poses)
out["kitti_position_m"] = float(np.abs(kitti.positions_xyz - xyz).max())
out["kitti_angle_deg"] = max(angle_deg(a[:3, :3], b) for a, b in zip(kitti.poses_se3, rot))
kitti_times = np.loadtxt(stem + ".poses.times", ndmin=1)
out["kitti_time_s"] = float(np.abs(kitti_times - times).max())

# evo's command line on each file: its summary names the poses it read.
bin_dir = os.path.dirname(sys.executable)
for kind, path in (("tum", ".poses.tum"), ("kitti", ".poses.kitti")):
    done = subprocess.run(
        [os.path.join(bin_dir, "evo_traj"), kind, stem + path],
        capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"),
    )
    out[f"evo_traj_{kind}"] = done.stdout.strip() if done.returncode == 0 else f"failed: {done.stderr}"

# The SBET, by the layout alone.
raw = np.fromfile(stem + ".trajectory.sbet", dtype="<f8")
sbet = raw.reshape(-1, 17)
traj = rows(stem + ".trajectory.csv")
out["sbet_records"] = int(sbet.shape[0])
out["csv_samples"] = len(traj)
crs = pyproj.CRS.from_epsg(epsg)
to_crs = pyproj.Transformer.from_crs(4979, crs, always_xy=True)
e, n = to_crs.transform(np.degrees(sbet[:, 2]), np.degrees(sbet[:, 1]))
t_xyz = np.array([[float(r[k]) for k in ("x_m", "y_m", "z_m")] for r in traj])
out["sbet_position_m"] = float(max(np.abs(e - t_xyz[:, 0]).max(), np.abs(n - t_xyz[:, 1]).max()))
out["sbet_height_m"] = float(np.abs(sbet[:, 3] - t_xyz[:, 2]).max())
week = np.array([float(r["gps_time_s"]) for r in traj]) % 604800.0
out["sbet_time_s"] = float(np.abs(sbet[:, 0] - week).max())
# Heading: the CSV's is from grid north, the SBET's from true north. PROJ's meridian
# convergence is Gauss-Bomford's (positive where grid north lies east of true north), so a
# true bearing is the grid bearing plus it.
factors = pyproj.Proj(crs).get_factors(np.degrees(sbet[:, 2]), np.degrees(sbet[:, 1]))
conv = np.asarray(factors.meridian_convergence)
grid_heading = np.array([float(r["vehicle_yaw_deg"] or r["heading_deg"]) for r in traj])
true_heading = np.degrees(sbet[:, 9])
d = (true_heading - (grid_heading + conv) + 180.0) % 360.0 - 180.0
out["sbet_heading_deg"] = float(np.abs(d).max())
out["convergence_deg"] = float(np.median(conv))
for name, k, col in (("roll", 7, "vehicle_roll_deg"), ("pitch", 8, "vehicle_pitch_deg")):
    want = np.array([float(r[col] or ("0" if name == "roll" else r["pitch_deg"])) for r in traj])
    out[f"sbet_{name}_deg"] = float(np.abs(np.degrees(sbet[:, k]) - want).max())
print(json.dumps(out))
