"""The Python of the READMEs runs as written: the session of README.md and the cells of
bindings/python/README.md, from a scratch folder laid out as after the main README's commands
(data/ the checkout's; out/run and out/export the tools' tiny run)."""

import os
import re
import subprocess
import sys
import unittest

import support


def python_blocks(readme):
    """The ```python blocks of a Markdown file, in order."""
    with open(os.path.join(support.SOURCE, readme)) as file:
        return re.findall(r"^```python\n(.*?)^```$", file.read(), flags=re.S | re.M)


class ReadmeSessions(unittest.TestCase):
    def run_in_scratch(self, name, code):
        folder = support.scratch(name)
        os.symlink(os.path.join(support.SOURCE, "data"), os.path.join(folder, "data"))
        os.makedirs(os.path.join(folder, "out"))
        for made in ("run", "export"):
            os.symlink(os.path.join(support.TINY, made), os.path.join(folder, "out", made))
        done = subprocess.run([sys.executable, "-c", code], cwd=folder, capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, f"{name}:\n{code}\n{done.stdout}\n{done.stderr}")
        return folder, done.stdout

    def test_main_readme_session(self):
        blocks = python_blocks("README.md")
        self.assertEqual(len(blocks), 1)
        self.assertLessEqual(len(blocks[0].strip().splitlines()), 10)
        folder, output = self.run_in_scratch("readme-main", blocks[0])
        self.assertRegex(output, r"\d+% of the points in chart 0")
        for made in ("out/py-export/M8/model.glb", "out/M8-in-ATT.glb"):
            self.assertTrue(os.path.getsize(os.path.join(folder, made)) > 0, made)

    def test_bindings_readme_cells(self):
        blocks = python_blocks(os.path.join("bindings", "python", "README.md"))
        self.assertGreaterEqual(len(blocks), 5)
        folder, output = self.run_in_scratch("readme-bindings", "\n".join(blocks))
        self.assertIn("5/5", output)               # preprocess() reported every car
        self.assertIn("mean IoU", output)          # evaluate() gave a figure per method
        self.assertIn("GeometryError:", output)    # and the error was a GeometryError
        self.assertTrue(os.path.exists(os.path.join(folder, "out", "py-M8-in-ATT.glb")))
        self.assertTrue(os.path.exists(os.path.join(folder, "out", "py-run", "checkpoint.pt")))


if __name__ == "__main__":
    unittest.main()
