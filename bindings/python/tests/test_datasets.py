"""preprocess() and Dataset: the same dataset as auv-preprocess, progress, errors."""

import json
import os
import shutil
import unittest

import numpy as np

import auvnet
import support

INPUT = os.path.join(support.TINY, "input")  # the two sample cars of the tiny run
PRESET = os.path.join(support.TINY, "tiny.toml")


class SameAsAuvPreprocess(unittest.TestCase):
    """preprocess() with the tiny run's preset and settings writes the dataset auv-preprocess wrote."""

    @classmethod
    def setUpClass(cls):
        cls.tools = auvnet.Dataset.open(os.path.join(support.TINY, "data"))
        # The counts the tools were given on their command line (the rest is the preset's).
        made = json.loads(cls.tools.attributes("ATT")["settings"])
        cls.counts = {"points": made["points"], "voxel_resolution": made["voxel_resolution"]}
        cls.output = os.path.join(support.scratch("datasets"), "data")
        cls.progress = []
        cls.results = auvnet.preprocess(INPUT, cls.output, preset=PRESET, **cls.counts,
                                        on_shape=lambda result, done, total: cls.progress.append((result["name"], done,
                                                                                                  total)))
        cls.ours = auvnet.Dataset(cls.output)

    def test_every_array_is_the_tools(self):
        self.assertEqual(self.ours.shapes, ["ATT", "M8"])
        self.assertEqual(self.ours.shapes, self.tools.shapes)
        for name in self.ours:
            ours, tools = self.ours.arrays(name), self.tools.arrays(name)
            self.assertEqual(sorted(ours), sorted(tools))
            self.assertIn("prior_masks", ours)
            for key in ours:
                np.testing.assert_array_equal(ours[key], tools[key], err_msg=f"{name} {key}")
            self.assertEqual(self.ours.attributes(name)["settings"], self.tools.attributes(name)["settings"])

    def test_progress_and_results(self):
        self.assertEqual(sorted(self.progress), [("ATT", 1, 2), ("M8", 2, 2)] if self.progress[0][0] == "ATT"
                         else [("ATT", 2, 2), ("M8", 1, 2)])
        self.assertEqual([r["outcome"] for r in self.results], ["processed", "processed"])
        # Run again: both shapes are complete with the same settings.
        again = auvnet.preprocess(INPUT, self.output, preset=PRESET, **self.counts)
        self.assertEqual([r["outcome"] for r in again], ["skipped", "skipped"])

    def test_dataset_reading(self):
        self.assertEqual(len(self.ours), 2)
        self.assertIn("M8", self.ours)
        self.assertNotIn("TL", self.ours)
        cloud = self.ours.cloud("M8")
        np.testing.assert_array_equal(cloud.points, self.ours.arrays("M8")["vertices"])
        self.assertEqual(self.ours.attributes("M8")["prior"], "cars-sides")


class Problems(unittest.TestCase):
    def setUp(self):
        self.folder = support.scratch("dataset-problems")

    def test_callback_error_reaches_the_caller(self):
        def fail(result, done, total):
            raise ValueError("stop at " + result["name"])

        with self.assertRaisesRegex(ValueError, "stop at"):
            auvnet.preprocess(INPUT, os.path.join(self.folder, "a"), preset=PRESET, points=500, voxel_resolution=16,
                              on_shape=fail)

    def test_bad_settings(self):
        with self.assertRaisesRegex(TypeError, "voxel_resolution"):  # the known settings are listed
            auvnet.preprocess(INPUT, os.path.join(self.folder, "b"), voxels=16)
        with self.assertRaisesRegex(auvnet.GeometryError, "positive"):
            auvnet.preprocess(INPUT, os.path.join(self.folder, "c"), points=0)
        with self.assertRaisesRegex(auvnet.GeometryError, "no-such-preset"):
            auvnet.preprocess(INPUT, os.path.join(self.folder, "d"), preset="no-such-preset")

    def test_failed_shape_is_reported_and_others_go_on(self):
        broken = os.path.join(self.folder, "in", "broken.obj")
        os.makedirs(os.path.dirname(broken))
        with open(broken, "w") as file:
            file.write("v 0 0 0\nf 1 1 1\n")
        shutil.copytree(os.path.join(INPUT, "M8"), os.path.join(self.folder, "in", "M8"))
        results = auvnet.preprocess(os.path.join(self.folder, "in"), os.path.join(self.folder, "e"), points=500,
                                    voxel_resolution=8)
        outcomes = {os.path.basename(r["mesh"]): (r["outcome"], r["error"]) for r in results}
        self.assertEqual(outcomes["model.obj"], ("processed", ""))
        self.assertEqual(outcomes["broken.obj"][0], "failed")
        self.assertIn(broken, outcomes["broken.obj"][1])

    def test_missing_dataset_and_shape(self):
        with self.assertRaisesRegex(auvnet.GeometryError, "manifest.json"):
            auvnet.Dataset(os.path.join(self.folder, "nothing"))
        with self.assertRaisesRegex(auvnet.GeometryError, "no shape 'TL'.*ATT, M8"):
            auvnet.Dataset(os.path.join(support.TINY, "data")).arrays("TL")


if __name__ == "__main__":
    unittest.main()
