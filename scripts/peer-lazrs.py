#!/usr/bin/env python3
"""Peer for LAZ compression: laspy + lazrs (parallel) compressing a LAS file. Usage: peer-lazrs.py IN.las OUT.laz"""
import sys, time, laspy
t=time.time(); las=laspy.read(sys.argv[1]); t1=time.time()
las.write(sys.argv[2], laz_backend=laspy.LazBackend.LazrsParallel); t2=time.time()
print(f"read {t1-t:.1f} s, compress+write {t2-t1:.1f} s, {len(las.points)} points")
