"""A trained run from Python (the tools' tiny run): maps, exports, transfer and evaluation agree
with what auv-export and auv-eval make of the same run."""

import filecmp
import json
import os
import unittest

import numpy as np

import auvnet
import support

RUN = os.path.join(support.TINY, "run")
EXPORT = os.path.join(support.TINY, "export")  # auv-export (--size 64), fold-free charts


def chart_of_material(material):
    """Chart K of an exported material, by its image's name chart-K.png."""
    return int(os.path.basename(material.texture_path).removeprefix("chart-").removesuffix(".png"))


class MapsAndExports(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = support.scratch("run")
        cls.trained = auvnet.Run.open(RUN, threads=1)
        with open(os.path.join(RUN, "chart_frames.json")) as file:
            charts = json.load(file)["charts"]
        cls.lo, cls.hi = np.array([c["lo"] for c in charts]), np.array([c["hi"] for c in charts])

    def test_run_properties(self):
        self.assertEqual(self.trained.charts, 2)
        self.assertEqual(self.trained.voxel_resolution, 16)
        self.assertEqual(os.path.realpath(self.trained.dataset), os.path.realpath(os.path.join(support.TINY, "data")))

    def test_export_is_the_tools(self):
        size = auvnet.load_mesh(os.path.join(EXPORT, "ATT", "model.obj")).materials[0].texture.shape[0]
        folder = self.trained.export("ATT", os.path.join(self.folder, "export"), size=size)
        self.assertEqual(folder, os.path.join(self.folder, "export", "ATT"))
        for name in ("model.obj", "chart-0.png", "chart-1.png", "atlas.png", "model.glb"):
            self.assertTrue(filecmp.cmp(os.path.join(folder, name), os.path.join(EXPORT, "ATT", name), shallow=False),
                            name)

    def test_map_points_gives_the_exported_uvs(self):
        # With the learned UVs kept (no untangling), each corner of an exported face lies at the UV
        # mapper's output for its vertex, moved into the face's chart frame.
        folder = self.trained.export(["ATT"], os.path.join(self.folder, "raw"), size=64, fold_free=False)[0]
        mesh = auvnet.load_mesh(os.path.join(folder, "model.obj"))
        face_chart = np.array([chart_of_material(mesh.materials[m]) for m in mesh.FM])
        normals = np.zeros_like(mesh.V)  # the UV mapper does not use them
        _, raw = self.trained.map_points(mesh.V, normals, shape="ATT", raw=True)
        corner, chart = mesh.F.reshape(-1), np.repeat(face_chart, 3)
        expected = np.clip((raw[corner] - self.lo[chart]) / (self.hi[chart] - self.lo[chart]), 0, 1)
        np.testing.assert_allclose(expected, mesh.UV[mesh.FUV.reshape(-1)], atol=1e-5)  # OBJ: 7 digits
        # Without raw, the same conversion is applied in each point's own chart.
        point_chart, uv = self.trained.map_points(mesh.V, normals, shape="ATT")
        own = np.clip((raw - self.lo[point_chart]) / (self.hi[point_chart] - self.lo[point_chart]), 0, 1)
        np.testing.assert_allclose(uv, own, atol=1e-12)

    def test_a_cloud_is_encoded_by_its_own_voxels(self):
        dataset = auvnet.Dataset(self.trained.dataset)
        cloud = dataset.cloud("M8")
        by_cloud = self.trained.map_points(cloud)
        by_name = self.trained.map_points(cloud.points, cloud.normals, shape="M8")
        by_grid = self.trained.map_points(cloud.points, cloud.normals, voxels=dataset.arrays("M8")["voxel_color"])
        for other in (by_name, by_grid):
            np.testing.assert_array_equal(by_cloud[0], other[0])
            np.testing.assert_array_equal(by_cloud[1], other[1])
        self.assertEqual(by_cloud[0].dtype, np.int32)
        self.assertEqual(set(np.unique(by_cloud[0])), {0, 1})
        # Another shape's code moves the points elsewhere.
        by_att = self.trained.map_points(cloud.points, cloud.normals, shape="ATT", raw=True)[1]
        self.assertGreater(np.abs(by_att - self.trained.map_points(cloud, raw=True)[1]).max(), 1e-6)

    def test_transfer_puts_one_shapes_images_on_the_others_mesh(self):
        hybrid = auvnet.transfer(EXPORT, "ATT", "M8")
        geometry = auvnet.load_mesh(os.path.join(EXPORT, "ATT", "model.obj"))
        texture = auvnet.load_mesh(os.path.join(EXPORT, "M8", "model.obj"))
        np.testing.assert_allclose(hybrid.V, geometry.V)
        np.testing.assert_array_equal(hybrid.FUV, geometry.FUV)
        images = {chart_of_material(m): m.texture for m in texture.materials}
        for material in hybrid.materials:
            np.testing.assert_array_equal(material.texture, images[chart_of_material(material)])
        path = os.path.join(self.folder, "hybrid.glb")
        auvnet.write_glb(path, hybrid)
        self.assertEqual(auvnet.load_mesh(path).F.shape, geometry.F.shape)
        self.assertEqual(auvnet.exported_shapes(EXPORT), ["ATT", "M8"])


class Evaluation(unittest.TestCase):
    def test_same_report_as_auv_eval(self):
        settings = {"points": 2000, "label_size": 64, "exemplar_count": 2, "seed": 3}
        report = os.path.join(support.scratch("evaluate"), "eval.json")
        support.tool("auv-eval", "--run", RUN, "--json", report, "--points", 2000, "--label-size", 64,
                     "--exemplar-count", 2, "--seed", 3, "--threads", 1)
        with open(report) as file:
            tools = json.load(file)
        shapes = []
        ours = auvnet.evaluate(RUN, **settings, on_shape=lambda name, done, total: shapes.append(name))
        self.assertEqual(ours, tools)
        self.assertEqual(sorted(shapes), ["ATT", "M8"])
        self.assertEqual(ours["methods"][0], "learned")
        self.assertEqual(len(ours["exemplars"]), 2)
        # Other settings, other figures: the options do reach the library.
        self.assertNotEqual(auvnet.evaluate(RUN, **{**settings, "points": 1000})["shapes"], tools["shapes"])


class Errors(unittest.TestCase):
    def test_texture_and_eval_errors(self):
        missing = os.path.join(support.scratch("run-errors"), "no-run")
        with self.assertRaises(auvnet.TextureError) as caught:
            auvnet.Run.open(missing)
        self.assertIn(missing, str(caught.exception))
        run = auvnet.Run(RUN)
        with self.assertRaisesRegex(auvnet.TextureError, "TL"):
            run.export("TL", os.path.join(support.scratch("run-errors"), "export"))
        with self.assertRaisesRegex(auvnet.TextureError, "TL"):
            auvnet.transfer(EXPORT, "ATT", "TL")
        with self.assertRaisesRegex(auvnet.TextureError, "normals"):
            run.map_points(np.zeros((3, 3)), shape="ATT")
        with self.assertRaisesRegex(auvnet.TextureError, "16\\^3"):  # the run's grid is 16^3
            run.map_points(np.zeros((3, 3)), np.zeros((3, 3)), voxels=np.zeros((8, 8, 8, 5), dtype=np.float32))
        with self.assertRaises(auvnet.Error) as caught:
            auvnet.evaluate(RUN, exemplars=["TL"], points=500, label_size=32)
        self.assertIn("TL", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
