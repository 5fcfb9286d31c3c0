"""The geometry layer from Python: the same arrays as the C++ tools, NumPy in and out, errors."""

import json
import os
import pydoc
import unittest

import h5py
import numpy as np

import auvnet
import support

CAR = os.path.join(support.SAMPLES, "cars", "ATT", "model.obj")


class SameAsAuvPreprocess(unittest.TestCase):
    """Each step of auv-preprocess, redone from Python on one sample car, gives the arrays the tool
    wrote to its HDF5 file (read here with h5py, not through the bindings)."""

    @classmethod
    def setUpClass(cls):
        folder = support.scratch("geometry")
        support.tool("auv-preprocess", "--input", CAR, "--output", folder, "--up", "z", "--front", "y", "--prior",
                     "cars-sides", "--points", 2000, "--voxels", 16, "--seed", 7, "--jobs", 1)
        with h5py.File(os.path.join(folder, "shapes", "model", "vertices_normals_colors_voxels.hdf5")) as file:
            cls.stored = {name: file[name][()] for name in file}
            cls.settings = json.loads(file.attrs["settings"])
        cls.seed = auvnet.shape_seed(7, "model")
        mesh, cls.transform = auvnet.normalise(auvnet.load_mesh(CAR), up="z", front="y")
        cls.cloud = auvnet.sample_surface(mesh, 2000, seed=cls.seed)

    def test_normalisation_is_the_stored_transform(self):
        np.testing.assert_array_equal(self.transform, self.stored["transform"])

    def test_same_seed_same_points(self):
        np.testing.assert_array_equal(self.cloud.points, self.stored["vertices"])
        np.testing.assert_array_equal(self.cloud.normals, self.stored["normals"])
        np.testing.assert_array_equal(self.cloud.colors, self.stored["colors"])
        np.testing.assert_array_equal(self.cloud.face, self.stored["faces"])
        self.assertEqual(self.cloud.points.dtype, np.float32)

    def test_another_seed_other_points(self):
        mesh, _ = auvnet.normalise(auvnet.load_mesh(CAR), up="z", front="y")
        other = auvnet.sample_surface(mesh, 2000, seed=self.seed + 1)
        self.assertFalse(np.array_equal(other.points, self.cloud.points))

    def test_voxels_neighbours_prior(self):
        np.testing.assert_array_equal(auvnet.voxelize(self.cloud, 16), self.stored["voxel_color"])
        indices, counts = auvnet.neighbours(self.cloud.points, self.settings["neighbour_radius"], 16, seed=self.seed + 1)
        np.testing.assert_array_equal(indices, self.stored["neighbours"])
        np.testing.assert_array_equal(counts, self.stored["neighbour_counts"])
        masks, uv = auvnet.prior("cars-sides", self.cloud.points, self.cloud.normals)
        np.testing.assert_array_equal(masks, self.stored["prior_masks"])
        np.testing.assert_array_equal(uv, self.stored["prior_uv"])


class Meshes(unittest.TestCase):
    def setUp(self):
        self.folder = support.scratch("meshes")
        # A unit square of two triangles, textured by a 2 x 2 RGB image.
        self.V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float32)
        self.F = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int64)
        self.UV = self.V[:, :2].astype(np.float64)
        self.image = np.array([[[255, 0, 0], [0, 255, 0]], [[0, 0, 255], [255, 255, 255]]], dtype=np.uint8)
        self.mesh = auvnet.Mesh(self.V, self.F, self.UV, self.F, texture=self.image)

    def test_arrays_in_the_library_layout(self):
        self.assertEqual((self.mesh.V.dtype, self.mesh.V.shape), (np.float64, (4, 3)))
        self.assertEqual((self.mesh.F.dtype, self.mesh.F.shape), (np.int32, (2, 3)))
        self.assertEqual(self.mesh.materials[0].texture.shape, (2, 2, 4))
        np.testing.assert_array_equal(self.mesh.materials[0].texture[..., :3], self.image)
        np.testing.assert_array_equal(self.mesh.materials[0].texture[..., 3], 255)
        np.testing.assert_allclose(self.mesh.face_areas(), [0.5, 0.5])

    def test_attributes_are_copies(self):
        self.mesh.V[0, 0] = 99
        self.assertEqual(self.mesh.V[0, 0], 0)
        V = self.mesh.V
        V[0, 0] = -1
        self.mesh.V = V
        self.assertEqual(self.mesh.V[0, 0], -1)

    def test_obj_and_glb_read_back(self):
        for name in ("square.obj", "square.glb"):
            path = os.path.join(self.folder, name)
            (auvnet.write_obj if name.endswith(".obj") else auvnet.write_glb)(path, self.mesh)
            back = auvnet.load_mesh(path)
            self.assertEqual(back.F.shape, (2, 3), name)
            np.testing.assert_allclose(np.sort(back.V, axis=0), np.sort(self.mesh.V, axis=0), err_msg=name)
            np.testing.assert_array_equal(back.materials[0].texture, self.mesh.materials[0].texture, err_msg=name)
            # Each corner keeps its texture coordinate.
            np.testing.assert_allclose(back.UV[back.FUV], back.V[back.F][..., :2], atol=1e-6, err_msg=name)

    def test_normalise_into_the_unit_cube(self):
        mesh, transform = auvnet.normalise(self.mesh, up="z", front="x")
        extent = mesh.V.max(axis=0) - mesh.V.min(axis=0)
        np.testing.assert_allclose(extent, [1, 0, 1], atol=1e-12)  # the square's z = 0 plane is now y = 0
        np.testing.assert_allclose((mesh.V.max(axis=0) + mesh.V.min(axis=0)) / 2, 0, atol=1e-12)
        moved = (transform @ np.c_[self.mesh.V, np.ones(4)].T).T[:, :3]
        np.testing.assert_allclose(moved, mesh.V)

    def test_simplify_and_bake_makes_a_closed_textured_mesh(self):
        # A textured unit cube of 12 triangles (each side's square mapped onto the whole image).
        corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=np.float64)
        sides = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        faces = [[a, b, c] for a, b, c, d in sides] + [[a, c, d] for a, b, c, d in sides]
        uv_faces = [[0, 1, 2]] * 6 + [[0, 2, 3]] * 6
        cube = auvnet.Mesh(corners, faces, [[0, 0], [1, 0], [1, 1], [0, 1]], uv_faces, texture=self.image)
        # A coarse wrap (d / 10), so that it takes a fraction of a second.
        simple, info = auvnet.simplify_and_bake(cube, target_faces=200, texture_size=64, relative_alpha=10,
                                                relative_offset=100, threads=1)
        self.assertLessEqual(len(simple.F), 200)
        self.assertGreater(info["wrap_faces"], 0)
        self.assertEqual(simple.materials[0].texture.shape, (64, 64, 4))
        self.assertTrue(simple.has_uvs)
        # Closed: every edge is shared by exactly two faces.
        edges = np.sort(simple.F[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
        self.assertTrue((np.unique(edges, axis=0, return_counts=True)[1] == 2).all())

    def test_point_cloud_from_arrays(self):
        cloud = auvnet.PointCloud(np.zeros((5, 3)), np.tile([0.0, 1.0, 0.0], (5, 1)))
        self.assertEqual(len(cloud), 5)
        grid = auvnet.voxelize(cloud, 4)
        self.assertEqual(grid.shape, (4, 4, 4, 5))
        self.assertEqual(grid[2, 2, 2, 0], 1)  # the origin falls in voxel floor(0.5 * 4) = 2
        self.assertEqual(grid[..., 0].sum(), 1)


class Errors(unittest.TestCase):
    """Library errors reach Python as the layer's subclass of auvnet.Error, with the C++ message."""

    def test_missing_and_damaged_files_are_named(self):
        folder = support.scratch("errors")
        missing = os.path.join(folder, "absent.obj")
        with self.assertRaises(auvnet.GeometryError) as caught:
            auvnet.load_mesh(missing)
        self.assertIn(missing, str(caught.exception))
        damaged = os.path.join(folder, "damaged.obj")
        with open(damaged, "w") as file:
            file.write("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
        with self.assertRaises(auvnet.Error) as caught:
            auvnet.load_mesh(damaged)
        self.assertIsInstance(caught.exception, auvnet.GeometryError)
        self.assertIn(damaged, str(caught.exception))

    def test_bad_arrays_and_names(self):
        with self.assertRaisesRegex(auvnet.GeometryError, "mesh"):
            auvnet.Mesh(np.zeros((3, 3)), [[0, 1, 5]])
        with self.assertRaisesRegex(auvnet.GeometryError, "cars-sides"):  # the known priors are listed
            auvnet.prior("no-such-prior", np.zeros((1, 3)), np.zeros((1, 3)))
        with self.assertRaises(auvnet.GeometryError):
            auvnet.normalise(auvnet.load_mesh(CAR), up="z", front="z")
        with self.assertRaisesRegex(ValueError, "uint8"):
            auvnet.Mesh(np.eye(3), [[0, 1, 2]], texture=np.zeros((2, 2, 3), dtype=np.float32))

    def test_hierarchy(self):
        for error in (auvnet.GeometryError, auvnet.LearnError, auvnet.TextureError, auvnet.EvalError):
            self.assertTrue(issubclass(error, auvnet.Error))
            self.assertEqual(error.__module__, "auvnet")
        self.assertTrue(issubclass(auvnet.Error, Exception))


class Documentation(unittest.TestCase):
    def test_every_public_name_has_a_docstring(self):
        for name in auvnet.__all__:
            item = getattr(auvnet, name)
            self.assertTrue((item.__doc__ or "").strip(), name)
            for member, value in vars(item).items() if isinstance(item, type) and not name.endswith("Error") else []:
                if not member.startswith("_") and (callable(value) or isinstance(value, property)):
                    self.assertTrue((getattr(value, "__doc__", None) or "").strip(), f"{name}.{member}")

    def test_help_lists_the_functions_with_their_arguments(self):
        text = pydoc.render_doc(auvnet, renderer=pydoc.plaintext)
        for signature in ("load_mesh(path: os.PathLike, texture", "sample_surface(mesh: auvnet.Mesh, count: int",
                          "class Run", "map_points(self", "fit(dataset", "evaluate(run", "class GeometryError"):
            self.assertIn(signature, text)


if __name__ == "__main__":
    unittest.main()
