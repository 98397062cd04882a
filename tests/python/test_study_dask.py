"""Studies on a real Dask cluster on loopback: a scheduler and two workers, each its own process
(dask-scheduler, dask-worker, as on a cluster). Eight runs complete, each exactly once, with the
results of the local pool bit for bit; a worker killed in the middle of a run loses nothing (the run
is redone on the other worker, no half-written folder remains)."""
import os
import shutil
import signal
import socket
import subprocess
import threading
import time
import unittest

from cargodyn import study
from support import PYTHONPATH, TempTest, tiny
from test_study import STUDY, executions, table


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class DaskStudy(TempTest):
    def setUp(self):
        super().setUp()
        self.port = free_port()
        self.address = f"tcp://127.0.0.1:{self.port}"
        self.logs = []
        env = dict(self.env, PYTHONPATH=PYTHONPATH)
        self.scheduler = self.start(["dask-scheduler", "--host", "127.0.0.1", "--port", str(self.port),
                                     "--no-dashboard"], env, "scheduler")
        self.workers = [self.start(["dask-worker", self.address, "--nthreads", "1", "--no-nanny",
                                    "--no-dashboard", "--name", f"w{k}"], env, f"worker{k}") for k in range(2)]
        self.wait_for_workers(2)

    def start(self, command, env, name):
        log = open(os.path.join(self.dir, name + ".log"), "w")
        self.logs.append(log)
        return subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT)

    def wait_for_workers(self, n):
        from distributed import Client
        with Client(self.address, timeout="30s") as client:
            client.wait_for_workers(n, timeout=60)

    def tearDown(self):
        for p in self.workers + [self.scheduler]:
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    p.kill()
        for log in self.logs:
            log.close()
        super().tearDown()

    def test_eight_runs_each_exactly_once_identical_to_the_local_pool(self):
        self.write("tiny.toml", tiny())
        file = self.write("study.toml", STUDY.format(base='"tiny.toml"', combine="product"))
        on_dask = os.path.join(self.dir, "dask")
        report = study.run_study(file, on_dask, scheduler=self.address, quiet=True)
        self.assertEqual((report.ran, report.failed), (8, 0))
        rows = table(on_dask)
        done = [n for k, n, s in executions(on_dask) if k == "run" and s == "done"]
        self.assertEqual(sorted(done), sorted(r["name"] for r in rows))
        with open(os.path.join(on_dask, "executions.log")) as f:
            processes = {line.split()[-1] for line in f}
        self.assertEqual(len(processes), 2, "both workers took runs")
        local = os.path.join(self.dir, "local")
        study.run_study(file, local, workers=2, quiet=True)
        for r in rows:
            for name in ("timeseries.csv", "final.ckpt"):
                self.assertEqual(self.read("dask", "runs", r["name"], name), self.read("local", "runs", r["name"], name))

    def test_a_worker_killed_in_the_middle_of_a_run_loses_nothing(self):
        self.write("tiny.toml", tiny(duration=1.0))
        file = self.write("study.toml", STUDY.format(base='"tiny.toml"', combine="product"))
        out = os.path.join(self.dir, "out")
        runs = os.path.join(out, "runs")
        victim = self.workers[0]
        killed = []

        def kill_in_a_run():
            deadline = time.monotonic() + 300
            while time.monotonic() < deadline and not killed:
                if os.path.isdir(runs) and any(n.endswith(f".tmp-{victim.pid}") for n in os.listdir(runs)):
                    # a run folder of the victim's is being written: a run is under way
                    time.sleep(0.3)
                    victim.send_signal(signal.SIGKILL)
                    victim.wait()
                    killed.append([n for n in os.listdir(runs) if n.endswith(f".tmp-{victim.pid}")])
                time.sleep(0.02)

        killer = threading.Thread(target=kill_in_a_run)
        killer.start()
        report = study.run_study(file, out, scheduler=self.address, quiet=True)
        killer.join()
        self.assertTrue(killed, "the victim worker never ran a run")
        self.assertEqual(report.failed, 0)
        rows = table(out)
        self.assertEqual({r["status"] for r in rows}, {"done"})
        done = [n for k, n, s in executions(out) if k == "run" and s == "done"]
        self.assertEqual(sorted(done), sorted(r["name"] for r in rows))   # each completed exactly once
        lost = killed[0][0].rsplit(".tmp-", 1)[0]
        starts = [n for k, n, s in executions(out) if k == "run" and s is None]
        self.assertEqual(starts.count(lost), 2, "the lost run was started again elsewhere")
        self.assertFalse([n for n in os.listdir(runs) if ".tmp-" in n])  # nothing half-written

    def test_an_interrupted_study_restarted_on_the_cluster_runs_only_what_is_missing(self):
        from support import PROGRAM
        self.write("tiny.toml", tiny(duration=0.6))
        file = self.write("study.toml", STUDY.format(base='"tiny.toml"', combine="product"))
        out = os.path.join(self.dir, "out")
        p = subprocess.Popen([PROGRAM, "study", "-q", file, "-o", out, "--scheduler", self.address], env=self.env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:  # until a run has finished and another has begun
            if os.path.exists(os.path.join(out, "executions.log")):
                log = executions(out)
                if any(k == "run" and s == "done" for k, n, s in log) and log[-1][2] is None:
                    break
            time.sleep(0.05)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=120)
        self.assertEqual(p.returncode, 130, err)
        runs = os.path.join(out, "runs")
        before = {n for n in os.listdir(runs) if os.path.isdir(os.path.join(runs, n)) and ".tmp-" not in n}
        self.assertGreaterEqual(len(before), 1)
        self.assertLess(len(before), 8)
        lines = len(executions(out))
        report = study.run_study(file, out, scheduler=self.address, quiet=True)
        self.assertGreaterEqual(report.finished_before, len(before))
        restarted = {n for k, n, s in executions(out)[lines:] if k == "run" and s is None}
        self.assertFalse(restarted & before, "a finished run was run again")
        self.assertEqual({r["status"] for r in table(out)}, {"done"})
        done = [n for k, n, s in executions(out) if k == "run" and s == "done"]
        self.assertEqual(sorted(done), sorted(set(done)))  # each finished exactly once
        self.assertEqual(len(done), 8)
        self.assertFalse([n for n in os.listdir(os.path.join(out, "runs")) if ".tmp-" in n])


if __name__ == "__main__":
    unittest.main()
