"""What the bindings' test suites share: the folders ctest hands them, and the tools' tiny run.

ctest sets (bindings/python/tests/CMakeLists.txt):
  AUVNET_SOURCE_DIR    the checkout (data/samples)
  AUVNET_APPS_DIR      the built command-line tools
  AUVNET_TINY_RUN_DIR  the reliability_cli fixture's folder: data/ (two sample cars preprocessed by
                       auv-preprocess with tiny.toml), run/ (auv-fit) and export/ (auv-export --size 64)
  AUVNET_SCRATCH_DIR   where each suite may write
"""

import json
import os
import shutil
import subprocess

SOURCE = os.environ["AUVNET_SOURCE_DIR"]
APPS = os.environ["AUVNET_APPS_DIR"]
TINY = os.environ["AUVNET_TINY_RUN_DIR"]
SAMPLES = os.path.join(SOURCE, "data", "samples")


def scratch(name):
    """An empty folder of the scratch area for one suite or test."""
    folder = os.path.join(os.environ["AUVNET_SCRATCH_DIR"], name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    return folder


def tool(name, *arguments):
    """Runs a built tool (auv-preprocess, ...) and returns its stdout; fails with its stderr."""
    program = os.path.join(APPS, name.removeprefix("auv-"), name)
    done = subprocess.run([program, *map(str, arguments)], capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"{name} exited with {done.returncode}: {done.stderr}")
    return done.stdout


def losses(run):
    """The lines of RUN/losses.jsonl without their timings, which differ from run to run."""
    with open(os.path.join(run, "losses.jsonl")) as file:
        lines = [json.loads(line) for line in file]
    for line in lines:
        del line["seconds"]
    return lines
