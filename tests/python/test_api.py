"""The Python module against the program: the same scenario from Python and from TOML runs to the
same bits; a bad override gets the loader's message and changes nothing; results read into NumPy;
a run releases the GIL and stops cleanly on Ctrl-C."""
import os
import signal
import subprocess
import sys
import threading
import time
import unittest

import numpy as np

import cargodyn
from support import PYTHONPATH, TempTest, tiny


class ScenarioFromPython(TempTest):
    def test_a_changed_scenario_runs_to_the_same_bits_as_the_same_toml_through_the_cli(self):
        # Python: fill 0.4 changed to 0.5; the CLI: a file written with 0.5; separate settled caches,
        # so each settles on its own
        s = cargodyn.load(self.write("base/tiny.toml", tiny(fill=0.4)))
        s.set("cargo.fill_fraction", 0.5)
        self.assertTrue(s.overridden)
        s.run(os.path.join(self.dir, "from_python"), threads=1, quiet=True)
        env = dict(self.env, CARGODYN_CACHE_DIR=os.path.join(self.dir, "cache_cli"))
        r = self.cli("run", "-q", "-j", "1", self.write("cli/tiny.toml", tiny(fill=0.5)),
                     "-o", os.path.join(self.dir, "from_cli"), env=env)
        self.assertEqual(r.returncode, 0, r.stderr)
        for name in ("timeseries.csv", "final.ckpt", "settled.ckpt"):
            self.assertEqual(self.read("from_python", name), self.read("from_cli", name), name)

    def test_a_bad_override_gives_the_loaders_message_and_changes_nothing(self):
        file = self.write("tiny.toml", tiny())
        s = cargodyn.load(file)
        with self.assertRaises(cargodyn.ScenarioError) as caught:
            s.set("cargo.fill_fraction", 1.5)
        bad = self.write("bad.toml", tiny(fill=1.5))
        r = self.cli("check", bad)
        self.assertEqual(r.returncode, 2)
        # the same message but for where: "FILE:LINE" in a file, "FILE (as overridden)" here
        cli_message = r.stderr[r.stderr.index("key '"):].strip()
        self.assertIn(f"{file} (as overridden): ", str(caught.exception))
        self.assertTrue(str(caught.exception).endswith(cli_message), (str(caught.exception), cli_message))
        self.assertEqual(s.get("cargo.fill_fraction"), 0.4)
        with self.assertRaisesRegex(cargodyn.ScenarioError, r"unknown key 'cargo.fill_fractoin'.*did you mean 'fill_fraction'"):
            s.set("cargo.fill_fractoin", 0.5)
        with self.assertRaisesRegex(cargodyn.ScenarioError, r"key 'run.duration': expected a TOML value"):
            s.set("run.duration", object())
        with self.assertRaisesRegex(cargodyn.ScenarioError, r"'run.duration' is a value, not a table"):
            s.set("run.duration.x", 1.0)
        with self.assertRaisesRegex(cargodyn.ScenarioError, r"key 'tank.colour': not in the scenario"):
            s.unset("tank.colour")
        self.assertNotIn("colour", s.to_dict()["tank"])

    def test_several_keys_change_together_and_a_dict_is_a_scenario(self):
        file = self.write("tiny.toml", tiny())
        doc = cargodyn.load(file).to_dict()
        s = cargodyn.load(doc, file=os.path.join(self.dir, "from_dict.toml"))
        self.assertEqual(s.name, "tiny")
        # mass instead of fill fraction: valid only as one change (both at once is an error)
        s.update({"cargo.mass": 0.2}, unset=["cargo.fill_fraction"])
        self.assertEqual(s.get("cargo.mass"), 0.2)
        with self.assertRaises(cargodyn.ScenarioError):
            s.set("cargo.fill_fraction", 0.3)
        self.assertIn(": ok", s.check())
        self.assertNotEqual(s.settle_key, "")
        # the resolved text loads back to the same scenario
        again = cargodyn.load(self.write("resolved.toml", s.resolved_toml(self.dir)))
        self.assertEqual(again.settle_key, s.settle_key)
        with self.assertRaisesRegex(cargodyn.ScenarioError, "file not found"):
            cargodyn.load(os.path.join(self.dir, "missing.toml"))


class Results(TempTest):
    def test_a_run_folder_reads_into_arrays_with_units_and_its_summary(self):
        s = cargodyn.load(self.write("tiny.toml", tiny(duration=0.1)))
        out = os.path.join(self.dir, "out")
        s.run(out, threads=1, quiet=True)
        r = cargodyn.read_result(out)
        t = r.timeseries["time"]
        self.assertEqual(r.units["time"], "s")
        self.assertEqual(r.units["force_world_x"], "N")
        self.assertAlmostEqual(float(t[-1]), 0.1, places=9)
        self.assertEqual(len(t), 20)  # 200 samples per second for 0.1 s
        self.assertTrue(np.all(np.diff(t) > 0))
        self.assertEqual(r.summary["name"], "tiny")
        self.assertEqual(r.metrics()["duration_s"], 0.1)
        with self.assertRaises(FileNotFoundError):
            cargodyn.read_result(self.dir)


    def test_a_vehicle_run_reads_with_its_units_and_derived_metrics(self):
        scenarios = os.path.join(os.path.dirname(__file__), "..", "..", "scenarios")
        s = cargodyn.load(os.path.join(scenarios, "vehicle_braking_lc3_rigid.toml"))
        s.update({"manoeuvre.road_friction": 0.3, "output.figures": False})
        out = os.path.join(self.dir, "truck")
        s.run(out, quiet=True)
        r = cargodyn.read_result(out)
        self.assertEqual(r.units["rear_left_fz_norm"], "-")
        self.assertEqual(r.units["rear_left_fz"], "N")
        m = r.metrics()
        expected = min(r.timeseries["rear_left_fz_norm"].min(), r.timeseries["rear_right_fz_norm"].min())
        self.assertEqual(m["min_rear_fz_ratio"], expected)
        self.assertEqual(m["road_friction"], 0.3)
        self.assertIn("peak_load_transfer_ratio.rear", m)
        locked = any(r.summary["first_wheel_lock_time_s"][w] is not None for w in ("rear_left", "rear_right"))
        self.assertEqual(m["rear_locked"], 1.0 if locked else 0.0)


class Install(TempTest):
    def test_make_install_puts_the_package_where_debians_python_finds_it(self):
        from support import BUILD
        stage = os.path.join(self.dir, "stage")
        r = subprocess.run(["cmake", "--install", BUILD, "--prefix", "/usr/local"], capture_output=True, text=True,
                           env=dict(os.environ, DESTDIR=stage))
        self.assertEqual(r.returncode, 0, r.stderr)
        packages = [os.path.dirname(p) for p, _, files in os.walk(stage) if p.endswith("/cargodyn")
                    and "__init__.py" in files]
        self.assertEqual(len(packages), 1, packages)
        installed = packages[0][len(stage):]          # where it lands without DESTDIR
        search = subprocess.run(["/usr/bin/python3", "-c", "import sys; print('\\n'.join(sys.path))"],
                                capture_output=True, text=True, env={"PATH": os.environ["PATH"]}).stdout.split()
        self.assertIn(installed, search)              # Debian's python3 looks there by itself
        env = dict(os.environ, PYTHONPATH=packages[0])
        r = subprocess.run(["/usr/bin/python3", "-c", "import cargodyn, sys; print(cargodyn.__file__, cargodyn.version())"],
                           capture_output=True, text=True, env=env, cwd=self.dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(packages[0], r.stdout)
        program = os.path.join(stage, "usr", "local", "bin", "cargodyn")
        self.assertIn(r.stdout.split(None, 1)[1].strip(), subprocess.run([program, "--version"], capture_output=True,
                                                                         text=True).stdout)
        for f in ("lib/cargodyn/cargodyn_cargo_fmi3.so", "lib/cargodyn/cargodyn_cargo_fmi2.so",
                  "share/cargodyn/tools/plot_vehicle.py"):
            self.assertTrue(os.path.isfile(os.path.join(stage, "usr", "local", f)), f)


class LongRuns(TempTest):
    def test_a_run_releases_the_gil(self):
        s = cargodyn.load(self.write("tiny.toml", tiny(duration=1.0)))
        ticks = []
        done = threading.Event()

        def count():
            while not done.is_set():
                ticks.append(time.monotonic())
                time.sleep(0.005)

        counter = threading.Thread(target=count)
        counter.start()
        start = time.monotonic()
        try:
            s.run(os.path.join(self.dir, "out"), threads=1, quiet=True)
        finally:
            done.set()
            counter.join()
        elapsed = time.monotonic() - start
        # a held GIL would let the counter tick only every switch interval at best and not at all
        # inside the native run; released, it ticks throughout (at least a fifth of its rate)
        during = [x for x in ticks if start <= x <= start + elapsed]
        self.assertGreater(len(during), 0.2 * elapsed / 0.005, (len(during), elapsed))

    def test_ctrl_c_stops_a_run_and_leaves_no_result_folder(self):
        file = self.write("tiny.toml", tiny(duration=30.0))
        out = os.path.join(self.dir, "out")
        script = ("import cargodyn, sys\n"
                  f"s = cargodyn.load({file!r})\n"
                  "print('started', flush=True)\n"
                  f"s.run({out!r}, threads=1, quiet=True)\n")
        p = subprocess.Popen([sys.executable, "-c", script], env=self.env, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
        self.assertEqual(p.stdout.readline().strip(), "started")
        deadline = time.monotonic() + 60
        while not any(n.startswith("out.tmp-") for n in os.listdir(self.dir)) and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(1.0)  # into the run
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("KeyboardInterrupt", err)
        self.assertEqual([n for n in os.listdir(self.dir) if n.startswith("out")], [])


if __name__ == "__main__":
    unittest.main()
