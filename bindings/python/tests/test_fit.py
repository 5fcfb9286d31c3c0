"""fit() from Python: the run auv-fit makes, its callbacks, Ctrl-C and resume, errors."""

import os
import signal
import threading
import time
import unittest

import auvnet
import support

DATA = os.path.join(support.TINY, "data")
PRESET = os.path.join(support.TINY, "tiny.toml")


class SameAsAuvFit(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = support.scratch("fit")
        cls.epochs, cls.steps = [], []
        cls.result = auvnet.fit(DATA, PRESET, os.path.join(cls.folder, "run"), threads=1, on_epoch=cls.epochs.append,
                                on_step=lambda *position: cls.steps.append(position))

    def test_same_losses_as_auv_fit(self):
        # The tools' run: auv-fit --dataset DATA --preset tiny.toml --threads 1 (seed 0).
        self.assertEqual(self.result, "finished")
        self.assertEqual(support.losses(os.path.join(self.folder, "run")), support.losses(os.path.join(support.TINY, "run")))
        self.assertTrue(os.path.exists(os.path.join(self.folder, "run", "checkpoint.pt")))

    def test_callbacks_see_every_epoch_and_step(self):
        for report in self.epochs:
            del report["seconds"]
        self.assertEqual(self.epochs, support.losses(os.path.join(self.folder, "run")))
        self.assertEqual(self.steps[-1], (1, 2, 2, 2))  # epoch 1 of 2 (from 0), step 2 of 2 (from 1)

    def test_a_folder_that_holds_a_run_is_refused(self):
        with self.assertRaisesRegex(auvnet.LearnError, "already holds a run"):
            auvnet.fit(DATA, PRESET, os.path.join(self.folder, "run"))
        with self.assertRaisesRegex(auvnet.LearnError, "no-such-dataset"):
            auvnet.fit(os.path.join(self.folder, "no-such-dataset"), PRESET, os.path.join(self.folder, "other"))


class Interrupted(unittest.TestCase):
    def test_ctrl_c_writes_a_checkpoint_and_resume_goes_on(self):
        run = os.path.join(support.scratch("fit-interrupted"), "run")
        # A long run (200 epochs, half a minute); Ctrl-C after a second, from another thread while
        # fit() holds no GIL.
        timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
        started = time.monotonic()
        timer.start()
        with self.assertRaises(KeyboardInterrupt):
            auvnet.fit(DATA, PRESET, run, epochs_scale=100, threads=1)
        self.assertLess(time.monotonic() - started, 10)
        done = support.losses(run)
        self.assertTrue(os.path.exists(os.path.join(run, "checkpoint.pt")))
        self.assertLess(len(done), 200)

        # Resumed where it stopped; an exception in a callback stops it the same way.
        class Enough(Exception):
            pass

        def one_epoch(report):
            raise Enough(report["epoch"])

        with self.assertRaises(Enough) as caught:
            auvnet.fit(None, None, run, resume=True, threads=1, on_epoch=one_epoch)
        self.assertEqual(caught.exception.args, (len(done),))
        self.assertEqual(support.losses(run)[:len(done)], done)
        self.assertEqual(len(support.losses(run)), len(done) + 1)

    def test_a_new_run_needs_a_dataset_and_preset(self):
        with self.assertRaisesRegex(auvnet.LearnError, "needs a dataset and a preset"):
            auvnet.fit(None, PRESET, os.path.join(support.scratch("fit-new"), "run"))


if __name__ == "__main__":
    unittest.main()
