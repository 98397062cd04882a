"""Studies on the local pool: eight variants over two settled states, each run exactly once, the
table, the figures and the report; a re-invocation that runs nothing; a failing variant recorded
while the others go on; an interruption and a restart that runs only what is missing; bad study
files. The report is rendered by Debian's headless Chromium (test_report_renders_in_chromium)."""
import csv
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import unittest

from cargodyn import study
from support import PROGRAM, TempTest, tiny

STUDY = """[study]
name = "push"
base = {base}
combine = "{combine}"

[vary]
"cargo.fill_fraction" = [0.3, 0.4]
"motion.acceleration" = [[-1.0, 0.0, 0.0], [-2.0, 0.0, 0.0], [-3.0, 0.0, 0.0], [-4.0, 0.0, 0.0]]

[[figure]]
metric = "peak_abs_force_world_x_N"
against = "cargo.fill_fraction"
group_by = "motion.acceleration"
"""


def executions(folder):
    """(kind, name, status) of each line of the study's executions.log: ('run', NAME, None) for a
    start, status 'done' or 'failed' for an end."""
    out = []
    with open(os.path.join(folder, "executions.log")) as f:
        for line in f:
            parts = line.split()
            out.append((parts[2], parts[3], parts[4] if parts[1] == "end" else None))
    return out


def table(folder):
    with open(os.path.join(folder, "study.csv")) as f:
        return list(csv.DictReader(f))


class LocalStudy(TempTest):
    def make_study(self, base='"tiny.toml"', combine="product", text=None):
        self.write("tiny.toml", tiny())
        return self.write("study.toml", text or STUDY.format(base=base, combine=combine))

    def test_eight_variants_run_once_each_and_a_second_invocation_runs_nothing(self):
        file = self.make_study()
        out = os.path.join(self.dir, "out")
        report = study.run_study(file, out, workers=2, quiet=True)
        self.assertEqual((report.variants, report.ran, report.failed), (8, 8, 0))
        rows = table(out)
        self.assertEqual(len(rows), 8)
        self.assertEqual({r["status"] for r in rows}, {"done"})
        log = executions(out)
        ends = [(k, n) for k, n, status in log if status == "done"]
        self.assertEqual(sorted(n for k, n in ends if k == "run"), sorted(r["name"] for r in rows))
        self.assertEqual(len([1 for k, n in ends if k == "settle"]), 2)  # one per fill level
        for r in rows:  # the variant's scenario beside its folder, loadable as it is
            self.assertTrue(os.path.isfile(os.path.join(out, "runs", r["name"] + ".toml")))
            self.assertTrue(os.path.isfile(os.path.join(out, "runs", r["name"], "summary.json")))
            self.assertGreater(float(r["peak_abs_force_world_x_N"]), 0.0)
        # the runs of one fill level took the settled state from the study's cache
        for r in rows:
            with open(os.path.join(out, "runs", r["name"], "summary.json")) as f:
                self.assertIn('"from_cache": true', f.read())
        self.assertTrue(os.path.isfile(os.path.join(out, "figures",
                                                    "peak_abs_force_world_x_N_vs_cargo-fill_fraction_by_motion-acceleration.png")))
        again = study.run_study(file, out, workers=2, quiet=True)
        self.assertEqual((again.ran, again.finished_before), (0, 8))
        self.assertEqual(executions(out), log)
        # the same through the program
        r = self.cli("study", "-q", file, "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(executions(out), log)

    def test_zip_pairs_the_lists_and_ranges_expand(self):
        text = STUDY.format(base='"tiny.toml"', combine="zip").replace(
            '"cargo.fill_fraction" = [0.3, 0.4]', '"cargo.fill_fraction" = { from = 0.2, to = 0.5, step = 0.1 }')
        s = study.load_study(self.make_study(text=text))
        names = [n for n, _ in study.expand(s)]
        self.assertEqual(len(names), 4)
        self.assertEqual([v["cargo.fill_fraction"] for _, v in study.expand(s)], [0.2, 0.3, 0.4, 0.5])
        # a zip group inside a product, with a label that is no scenario key
        text = STUDY.format(base='"tiny.toml"', combine="product").replace(
            '[vary]', '[set]\n"run.duration" = 0.04\n[vary]\n"@fill_percent" = [30, 40]').replace(
            'combine = "product"', 'combine = "product"\nzip = [["cargo.fill_fraction", "@fill_percent"]]')
        s = study.load_study(self.make_study(text=text))
        rows = study.expand(s)
        self.assertEqual(len(rows), 8)
        self.assertEqual({(v["cargo.fill_fraction"], v["@fill_percent"]) for _, v in rows}, {(0.3, 30), (0.4, 40)})
        self.assertEqual(rows[0][0], "fill_percent-30_fill_fraction-0.3_acceleration--1-0-0")
        # numbers in exponent form keep to a run name's letters: 2e7, not 2e+07
        self.assertEqual([study._format(v) for v in (2e7, 1e-5, 12.5)], ["2e7", "1e-5", "12.5"])
        variants = study.make_variants(s)
        self.assertEqual(variants[0].scenario.get("cargo.fill_fraction"), 0.3)
        self.assertEqual(variants[0].scenario.get("run.name"), rows[0][0])
        self.assertEqual(variants[0].scenario.get("run.duration"), 0.04)  # from [set]
        bad = text.replace('zip = [["cargo.fill_fraction", "@fill_percent"]]', 'zip = [["cargo.fill_fraction", "motion.acceleration"]]')
        with self.assertRaisesRegex(study.StudyError, "study.zip.*lists of one length"):
            study.load_study(self.make_study(text=bad))

    def test_a_failing_variant_is_recorded_and_the_others_go_on(self):
        self.write("garbage.ckpt", "not a checkpoint\n")
        self.write("bad.toml", tiny().replace("fill_fraction = 0.4", 'fill_fraction = 0.4\ncheckpoint = "garbage.ckpt"'))
        text = STUDY.format(base='{ good = "tiny.toml", bad = "bad.toml" }', combine="product").replace(
            ', [-3.0, 0.0, 0.0], [-4.0, 0.0, 0.0]]', ']')
        out = os.path.join(self.dir, "out")
        report = study.run_study(self.make_study(text=text), out, workers=2, quiet=True)
        rows = table(out)
        self.assertEqual(len(rows), 8)
        self.assertEqual(report.failed, 4)
        for r in rows:
            self.assertEqual(r["status"], "failed" if r["base"] == "bad" else "done", r)
            if r["base"] == "bad":
                self.assertIn("garbage.ckpt", r["error"])
                self.assertTrue(os.path.isfile(os.path.join(out, "runs", r["name"] + ".error.txt")))
        self.assertFalse([n for n in os.listdir(os.path.join(out, "runs")) if ".tmp-" in n])
        # a failure is not rerun unless asked
        self.assertEqual(study.run_study(os.path.join(self.dir, "study.toml"), out, workers=2, quiet=True).ran, 0)
        self.assertEqual(study.run_study(os.path.join(self.dir, "study.toml"), out, workers=2, quiet=True,
                                         retry_failed=True).ran, 4)

    def test_an_interrupted_study_restarted_runs_only_what_is_missing(self):
        self.write("tiny.toml", tiny(duration=0.6))
        file = self.write("study.toml", STUDY.format(base='"tiny.toml"', combine="product"))
        out = os.path.join(self.dir, "out")
        p = subprocess.Popen([PROGRAM, "study", "-q", file, "-o", out, "--workers", "1"], env=self.env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:  # until a run has finished and the next has begun
            if os.path.exists(os.path.join(out, "executions.log")):
                log = executions(out)
                if any(k == "run" and s == "done" for k, n, s in log) and log[-1][2] is None:
                    break
            time.sleep(0.05)
        p.send_signal(signal.SIGINT)  # to the study alone: it passes it on to its pool
        _, err = p.communicate(timeout=120)
        self.assertEqual(p.returncode, 130, err)
        finished = {n for k, n, s in executions(out) if k == "run" and s == "done"}
        self.assertGreaterEqual(len(finished), 1)
        self.assertLess(len(finished), 8)
        self.assertFalse([n for n in os.listdir(os.path.join(out, "runs")) if ".tmp-" in n])
        report = study.run_study(file, out, workers=2, quiet=True)
        self.assertEqual(report.finished_before, len(finished))
        self.assertEqual(report.ran, 8 - len(finished))
        done = [n for k, n, s in executions(out) if k == "run" and s == "done"]
        self.assertEqual(sorted(done), sorted(set(done)))  # each finished exactly once
        self.assertEqual(len(done), 8)

    def test_every_shipped_study_expands_to_variants_the_loader_accepts(self):
        root = os.path.join(os.path.dirname(__file__), "..", "..", "studies")
        files = [os.path.join(d, f) for d, _, names in os.walk(root) for f in names if f.endswith(".toml")]
        self.assertGreaterEqual(len(files), 6)
        for file in files:
            s = study.load_study(file)
            variants = study.make_variants(s)   # raises with the loader's message for a bad one
            self.assertGreater(len(variants), 1, file)
            self.assertTrue(s.figures, file)

    def test_bad_study_files_get_clear_errors_and_nothing_runs(self):
        self.write("tiny.toml", tiny())
        cases = {
            "[study]\nbase = \"missing.toml\"\n": r"study.base.*existing scenario files.*missing.toml",
            "[study]\nbase = \"tiny.toml\"\ncombine = \"cross\"\n": r"study.combine.*product, zip",
            "[study]\nbase = \"tiny.toml\"\n[vary]\n\"cargo.fill_fraction\" = []\n": r"vary.cargo.fill_fraction.*non-empty",
            "[study]\nbase = \"tiny.toml\"\n[vary]\n\"cargo.fill_fraction\" = [0.3, 1.7]\n":
                r"variant fill_fraction-1.7: .*tiny.toml \(as overridden\): key 'cargo.fill_fraction'",
            "[study]\nbase = \"tiny.toml\"\n[vary]\n\"cargo.fill_fractoin\" = [0.3]\n": r"did you mean 'fill_fraction'",
            "[study]\nbase = \"tiny.toml\"\n[vary]\na = [1]\nb = [1, 2]\n[study2]\n": r"unknown table \[study2\]",
            "[study]\nbase = \"tiny.toml\"\n[vary]\na = [1]\n[[figure]]\nmetric = \"x\"\nagainst = \"b\"\n":
                r"figure\[0\].against.*one of the varied parameters",
        }
        for text, message in cases.items():
            file = self.write("bad_study.toml", text)
            out = os.path.join(self.dir, "bad_out")
            with self.assertRaisesRegex(study.StudyError, message):
                study.run_study(file, out, quiet=True)
            self.assertFalse(os.path.exists(out), text)
        r = self.cli("study", self.write("bad_study.toml", "[study]\nbase = 3\n"), "-o", os.path.join(self.dir, "x"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("key 'study.base'", r.stderr)

    def test_report_renders_in_chromium_without_console_errors(self):
        out = os.path.join(self.dir, "out")
        study.run_study(self.make_study(), out, workers=2, quiet=True)
        page = os.path.join(out, "index.html")
        with open(page) as f:
            text = f.read()
        self.assertIn("data:image/png;base64,", text)   # the figures are in the page itself
        self.assertNotRegex(text, r'src="(?!data:)')   # nothing else is loaded
        flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--enable-logging=stderr",
                 "--v=0", f"--user-data-dir={os.path.join(self.dir, 'chromium')}"]
        dom = subprocess.run(["chromium", *flags, "--dump-dom", "file://" + page], capture_output=True, text=True,
                             timeout=120)
        self.assertEqual(dom.returncode, 0, dom.stderr)
        self.assertIn('data-sortable="ready"', dom.stdout)    # the page's script ran to its end
        self.assertEqual(dom.stdout.count('<tr class="done">'), 8)
        shot = os.path.join(self.dir, "report.png")
        r = subprocess.run(["chromium", *flags, "--window-size=1280,1600", f"--screenshot={shot}", "file://" + page],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertGreater(os.path.getsize(shot), 20000)
        for log in (dom.stderr, r.stderr):
            console = [line for line in log.splitlines() if "CONSOLE" in line or "Uncaught" in line]
            self.assertEqual(console, [], log)
        if os.environ.get("CARGODYN_KEEP_SCREENSHOT"):
            shutil.copyfile(shot, os.environ["CARGODYN_KEEP_SCREENSHOT"])


if __name__ == "__main__":
    unittest.main()
