#!/usr/bin/python3
"""Open3D 0.16 peer for `plumb bench registration`: the same scan and pack clouds, with the same
FPFH descriptors, registered with Open3D's tutorial pipeline (RANSAC on feature matching with the
edge-length and distance checkers, then point-to-plane ICP), or with FGR.

Usage: open3d_registration.py PACK_FOLDER SCAN_FOLDER ransac|fgr
PACK_FOLDER (written once by plumb): index.json, and float32 little-endian arrays
  ws<i>_points.f32 / ws<i>_normals.f32 / ws<i>_fpfh.f32        per workspace, fine level
  ws<i>_base_points.f32 / ws<i>_base_normals.f32               per workspace, base level
SCAN_FOLDER (per trial):
  scan_points.f32 / scan_normals.f32 / scan_fpfh.f32           (N x 3, N x 3, N x 33), fine level
  scan_base_points.f32                                          the base scan, for ICP
Every workspace is tried (Open3D has no notion of rooms); the one with the best fitness wins.
Prints one JSON object: method, workspace, T (16 numbers, row-major, target <- source), fitness,
seconds (registration only, loading excluded).
"""
import json
import sys
import time

import numpy as np
import open3d as o3d

reg = o3d.pipelines.registration


def cloud(folder, prefix, with_normals=True):
    points = np.fromfile(f"{folder}/{prefix}_points.f32", dtype="<f4").reshape(-1, 3)
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points.astype(np.float64)))
    if with_normals:
        normals = np.fromfile(f"{folder}/{prefix}_normals.f32", dtype="<f4").reshape(-1, 3)
        pc.normals = o3d.utility.Vector3dVector(normals.astype(np.float64))
    return pc


def feature(folder, prefix):
    f = o3d.pipelines.registration.Feature()
    data = np.fromfile(f"{folder}/{prefix}_fpfh.f32", dtype="<f4").reshape(-1, 33)
    f.data = data.T.astype(np.float64)
    return f


def peak_rss_mb():
    """VmHWM: this process's own peak (ru_maxrss would include the parent it was forked from)."""
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    return 0


def main():
    folder, scan_folder, method = sys.argv[1], sys.argv[2], sys.argv[3]
    index = json.load(open(f"{folder}/index.json"))
    voxel = index["fineVoxelM"]
    iterations = index.get("ransacIterations", 100000)
    scan = cloud(scan_folder, "scan")
    scan_f = feature(scan_folder, "scan")
    scan_base = cloud(scan_folder, "scan_base", with_normals=False)
    targets = []
    for w in range(index["workspaces"]):
        targets.append((cloud(folder, f"ws{w}"), feature(folder, f"ws{w}"), cloud(folder, f"ws{w}_base")))
    o3d.utility.random.seed(1)
    start = time.perf_counter()
    best = None
    distance = 1.5 * voxel
    for w, (target, target_f, target_base) in enumerate(targets):
        if len(target.points) < 3:
            continue
        if method == "fgr":
            result = reg.registration_fgr_based_on_feature_matching(
                scan, target, scan_f, target_f,
                reg.FastGlobalRegistrationOption(maximum_correspondence_distance=0.5 * voxel))
        else:
            result = reg.registration_ransac_based_on_feature_matching(
                scan, target, scan_f, target_f, False, distance,
                reg.TransformationEstimationPointToPoint(False), 3,
                [reg.CorrespondenceCheckerBasedOnEdgeLength(0.9),
                 reg.CorrespondenceCheckerBasedOnDistance(distance)],
                reg.RANSACConvergenceCriteria(iterations, 0.999))
        if best is None or result.fitness > best[1].fitness:
            best = (w, result)
    w, result = best
    target_base = targets[w][2]
    icp = reg.registration_icp(scan_base, target_base, 0.4 * voxel, result.transformation,
                               reg.TransformationEstimationPointToPlane())
    seconds = time.perf_counter() - start
    print(json.dumps({"method": method, "workspace": w,
                      "T": np.asarray(icp.transformation).reshape(-1).tolist(),
                      "fitness": icp.fitness, "seconds": seconds,
                      "peak_rss_mb": peak_rss_mb()}))


if __name__ == "__main__":
    main()
