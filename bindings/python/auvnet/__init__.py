"""auvnet: aligned UV maps for a category of textured 3D shapes (AUV-Net, Chen et al., CVPR 2022).

The C++ library from Python, with NumPy arrays in and out:

geometry    load_mesh, normalise, sample_surface, voxelize, neighbours, prior, simplify_and_bake,
            write_obj, write_glb; Mesh (V float64 #V x 3, F int32 #F x 3, UV, FUV: libigl's
            layout), PointCloud, Material (textures as H x W x 4 uint8 RGBA)
datasets    preprocess (as auv-preprocess), Dataset (a dataset's shapes and their arrays)
training    fit (as auv-fit; Ctrl-C writes a checkpoint, then raises KeyboardInterrupt)
a run       Run.open(folder): map_points (chart and aligned texture coordinate of surface
            points), export (as auv-export); transfer, transfer_grid (as auv-transfer);
            evaluate (the report of auv-eval --json)

Every library error is an auvnet.Error, raised as the layer's subclass (GeometryError,
LearnError, TextureError, EvalError) with the library's message, which names the file or shape
and the problem. Long calls release the GIL; callbacks run with it held.

    import auvnet
    mesh = auvnet.load_mesh("data/samples/cars/M8/model.obj")
    mesh, transform = auvnet.normalise(mesh, up="z", front="y")
    cloud = auvnet.sample_surface(mesh, 20000, seed=0)
"""

from ._auvnet import (
    Dataset,
    EvalError,
    Error,
    GeometryError,
    LearnError,
    Material,
    Mesh,
    PointCloud,
    Run,
    TextureError,
    evaluate,
    exported_shapes,
    fit,
    load_mesh,
    neighbours,
    normalise,
    preprocess,
    prior,
    prior_names,
    sample_surface,
    shape_seed,
    simplify_and_bake,
    transfer,
    transfer_grid,
    voxelize,
    write_glb,
    write_obj,
)

__all__ = [
    "Error", "GeometryError", "LearnError", "TextureError", "EvalError",
    "Mesh", "Material", "PointCloud", "load_mesh", "normalise", "sample_surface", "shape_seed", "voxelize",
    "neighbours", "prior", "prior_names", "simplify_and_bake", "write_obj", "write_glb",
    "preprocess", "Dataset",
    "fit",
    "Run", "exported_shapes", "transfer", "transfer_grid", "evaluate",
]
