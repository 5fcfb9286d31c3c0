"""Checks that a dataset made by auv-preprocess reads, unchanged, the way the reference PyTorch
code reads its own: h5py, the dataset names and shapes, a contiguous slice of points, and the
voxel grid transposed to channels-first.

usage: read_with_h5py.py WORK_DIR SAMPLE_DATA_DIR (data/samples)   (env AUVNET_PREPROCESS: the tool)
"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

work, data = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
mesh = os.path.join(data, "cars", "M8", "model.obj")  # a bundled sample car: always there

points = 20000
subprocess.run([os.environ["AUVNET_PREPROCESS"], "--input", mesh, "--output", work,
                "--preset", "vdrift-cars", "--points", str(points), "--jobs", "1"], check=True)

shapes = os.path.join(work, "shapes")
names = sorted(os.listdir(shapes))  # the reference lists its data folder like this
assert names == ["model"], names
with h5py.File(os.path.join(shapes, names[0], "vertices_normals_colors_voxels.hdf5"), "r") as f:
    batch = 4096
    start = np.random.default_rng(0).integers(len(f["vertices"]) - batch + 1)
    vertices = f["vertices"][start:start + batch]
    normals = f["normals"][start:start + batch]
    colors = f["colors"][start:start + batch][:, :3]
    voxels = np.transpose(f["voxel_color"][:], (3, 0, 1, 2)).astype(np.float32)
    assert f["vertices"].shape == (points, 3) and f["vertices"].dtype == np.float32
    assert f["colors"].shape == (points, 4)
    assert voxels.shape == (5, 64, 64, 64), voxels.shape
    assert np.all(np.abs(vertices) <= 0.5 + 1e-6)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-4)
    assert colors.min() >= 0.0 and colors.max() <= 1.0
    assert set(np.unique(voxels[0])) <= {0.0, 1.0}
    # Occupancy agrees with the points: every point's voxel is occupied.
    cells = np.clip(((vertices + 0.5) * 64).astype(np.int32), 0, 63)
    assert np.all(voxels[0, cells[:, 0], cells[:, 1], cells[:, 2]] == 1.0)
    assert f["neighbours"].shape[0] == points and f["transform"].shape == (4, 4)
    assert f.attrs["name"].decode() == "model"  # fixed-length strings: h5py gives bytes
print("1 passed, 0 failed")
