"""Shared by the Python tests: the build tree's program and package, a tiny scenario, a temporary
folder per test. The tests run with Debian's /usr/bin/python3 and PYTHONPATH=<build>/python (CTest
sets both, tests/CMakeLists.txt)."""
import os
import shutil
import subprocess
import tempfile
import unittest

BUILD = os.environ.get("CARGODYN_BUILD_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "build"))
PROGRAM = os.path.join(BUILD, "cargodyn")
PYTHONPATH = os.path.join(BUILD, "python")

# about 160 spheres in a 10 cm box pushed along x: settles and runs in well under a second
TINY = """[run]
name = "tiny"
duration = {duration}
threads = 1
[tank]
shape = "box"
length = 0.1
width = 0.06
height = 0.06
[cargo]
model = "granular"
fill_fraction = {fill}
[cargo.granular]
radius = 0.005
density = 2500.0
law = "hertz_mindlin"
young_modulus = 5e6
[settling]
max_time = 0.3
[motion]
kind = "constant_acceleration"
acceleration = [-3.0, 0.0, 0.0]
[output]
frames_per_second = 0.0
samples_per_second = 200.0
figures = false
"""


def tiny(fill=0.4, duration=0.05):
    return TINY.format(fill=fill, duration=duration)


class TempTest(unittest.TestCase):
    """A fresh folder per test (self.dir), with the settled cache inside it."""

    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="cargodyn-py-")
        self.env = dict(os.environ, CARGODYN_CACHE_DIR=os.path.join(self.dir, "cache"), PYTHONPATH=PYTHONPATH)
        os.environ["CARGODYN_CACHE_DIR"] = self.env["CARGODYN_CACHE_DIR"]

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
        return path

    def cli(self, *args, env=None):
        return subprocess.run([PROGRAM, *args], capture_output=True, text=True, env=env or self.env)

    def read(self, *parts):
        with open(os.path.join(self.dir, *parts), "rb") as f:
            return f.read()
