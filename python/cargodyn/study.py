"""Studies: a base scenario and the keys to vary, expanded to one run per variant, run on a local
pool of processes or on a Dask cluster, and gathered into a table (study.csv), figures and a report
(index.html). The study file's format and the folder it writes are in docs/studies.md.

    python3 -m cargodyn.study STUDY.toml -o DIR [--workers N | --scheduler tcp://HOST:8786]

The folder is the study's state: a variant whose run folder exists is finished and never rerun; a
failed one has its error beside it (runs/NAME.error.txt) and is rerun only with retry_failed; so
invoking the same study again, after an interruption or on a larger machine, runs only what is
missing. Each run is one thread (OpenMP threads that wait at barriers for a descheduled partner
are many times slower than one thread alone).
"""
import argparse
import concurrent.futures
import datetime
import hashlib
import itertools
import json
import math
import multiprocessing
import os
import re
import shutil
import signal
import socket
import sys
import time
import tomllib
from dataclasses import dataclass, field

COMBINE = ("product", "zip")
STUDY_KEYS = {"name", "base", "combine", "zip", "unset", "metrics", "description"}
FIGURE_KEYS = {"metric", "against", "group_by", "along", "title", "kind", "difference", "split_by"}


class StudyError(ValueError):
    """A study file that cannot be run; the message names the file, the key and what was expected."""


@dataclass
class Figure:
    metric: str
    against: str
    group_by: str = ""
    along: str = ""      # a map: the second parameter (its y axis)
    kind: str = "line"   # "line": metric against a parameter, one line per group; "map": over two
    title: str = ""
    difference: list = field(default_factory=list)   # a map: [A, B], a panel of group A's metric minus B's
    split_by: str = ""   # one figure per value of this parameter


@dataclass
class Study:
    file: str
    name: str
    bases: dict                      # label -> absolute scenario path
    combine: str
    parameters: dict                 # dotted key (or "base", or "@label") -> list of values
    fixed: dict = field(default_factory=dict)     # [set]: dotted key -> value, in every variant
    zip: list = field(default_factory=list)       # groups of parameters that vary together
    unset: list = field(default_factory=list)
    metrics: list = field(default_factory=list)   # empty: every number of the summaries
    figures: list = field(default_factory=list)
    description: str = ""


@dataclass
class Variant:
    name: str
    values: dict        # parameter -> value ("base" -> label)
    base: str           # the scenario file it starts from
    scenario: object = None
    settle_key: str = ""


# --- the study file ---------------------------------------------------------------------------

def _fail(file, key, expected, found):
    raise StudyError(f"{file}: key '{key}': expected {expected}, found {found!r}")


def _values(file, key, spec):
    """A [vary] entry as its list of values: a list, or {from, to, step} / {from, to, count}."""
    if isinstance(spec, list):
        if not spec:
            _fail(file, f"vary.{key}", "a non-empty list of values", spec)
        if any(isinstance(v, dict) for v in spec):
            _fail(file, f"vary.{key}", "a list of values (numbers, strings, booleans, arrays)", spec)
        return spec
    if isinstance(spec, dict):
        extra = set(spec) - {"from", "to", "step", "count"}
        if extra or "from" not in spec or "to" not in spec or (("step" in spec) == ("count" in spec)):
            _fail(file, f"vary.{key}", "a list, or a range {from, to, step} or {from, to, count}", spec)
        start, stop = spec["from"], spec["to"]
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (start, stop)):
            _fail(file, f"vary.{key}", "numbers for 'from' and 'to'", spec)
        if "count" in spec:
            n = spec["count"]
            if not isinstance(n, int) or n < 1:
                _fail(file, f"vary.{key}.count", "an integer >= 1", n)
            return [start] if n == 1 else [start + (stop - start) * k / (n - 1) for k in range(n)]
        step = spec["step"]
        if not isinstance(step, (int, float)) or step == 0 or (stop - start) * step < 0:
            _fail(file, f"vary.{key}.step", "a non-zero number that leads from 'from' to 'to'", step)
        n = int(math.floor((stop - start) / step + 1e-9)) + 1
        integral = all(isinstance(v, int) for v in (start, stop, step))
        return [start + k * step if integral else round(start + k * step, 12) for k in range(n)]
    _fail(file, f"vary.{key}", "a list of values or a range table", spec)


def _flatten_vary(file, table, prefix=""):
    """[vary] with its keys dotted: "cargo.fill_fraction" = [...] and cargo.fill_fraction = [...]
    (a nested table in TOML) mean the same."""
    out = {}
    for k, v in table.items():
        key = f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict) and not (set(v) & {"from", "to", "step", "count"}):
            out.update(_flatten_vary(file, v, key))
        else:
            out[key] = _values(file, key, v)
    return out


def _flatten_set(table, prefix=""):
    out = {}
    for k, v in table.items():
        key = f"{prefix}.{k}" if prefix else k
        out.update(_flatten_set(v, key) if isinstance(v, dict) else {key: v})
    return out


def load_study(file):
    """Read and check a study file (docs/studies.md)."""
    file = os.path.abspath(file)
    try:
        with open(file, "rb") as f:
            doc = tomllib.load(f)
    except FileNotFoundError:
        raise StudyError(f"{file}: file not found") from None
    except tomllib.TOMLDecodeError as e:
        raise StudyError(f"{file}: TOML syntax error: {e}") from None
    for key in doc:
        if key not in ("study", "set", "vary", "figure"):
            raise StudyError(f"{file}: unknown table [{key}] (a study has [study], [set], [vary] and [[figure]])")
    head = doc.get("study")
    if not isinstance(head, dict):
        raise StudyError(f"{file}: missing table [study] (at least 'base', the scenario to vary)")
    for key in head:
        if key not in STUDY_KEYS:
            raise StudyError(f"{file}: unknown key 'study.{key}' (valid: {', '.join(sorted(STUDY_KEYS))})")
    folder = os.path.dirname(file)
    base = head.get("base")
    if isinstance(base, str):
        bases = {"base": base}
    elif isinstance(base, dict) and base and all(isinstance(v, str) for v in base.values()):
        bases = dict(base)
    else:
        _fail(file, "study.base", "a scenario file, or a table of labelled scenario files", base)
    for label, path in bases.items():
        if not re.fullmatch(r"[A-Za-z0-9_.-]+", label):
            _fail(file, f"study.base.{label}", "a label of letters, digits, '_', '-' and '.'", label)
        bases[label] = os.path.normpath(os.path.join(folder, path))
        if not os.path.isfile(bases[label]):
            _fail(file, "study.base", "existing scenario files (relative to the study's folder)",
                  f"{path} (not found as {bases[label]})")
    name = head.get("name", os.path.splitext(os.path.basename(file))[0])
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.-]+", name):
        _fail(file, "study.name", "a name of letters, digits, '_', '-' and '.'", name)
    combine = head.get("combine", "product")
    if combine not in COMBINE:
        _fail(file, "study.combine", f"one of {', '.join(COMBINE)}", combine)
    unset = head.get("unset", [])
    if not isinstance(unset, list) or not all(isinstance(k, str) for k in unset):
        _fail(file, "study.unset", "a list of dotted scenario keys", unset)
    metrics = head.get("metrics", [])
    if not isinstance(metrics, list) or not all(isinstance(k, str) for k in metrics):
        _fail(file, "study.metrics", "a list of summary fields", metrics)
    vary = doc.get("vary", {})
    if not isinstance(vary, dict):
        _fail(file, "vary", "a table of scenario keys and their values", vary)
    parameters = {}
    if len(bases) > 1:
        parameters["base"] = list(bases)
    parameters.update(_flatten_vary(file, vary))
    if "base" in vary:
        raise StudyError(f"{file}: key 'vary.base': the bases are varied through study.base = {{label = file}}")
    groups = head.get("zip", [list(parameters)] if combine == "zip" else [])
    if not isinstance(groups, list) or not all(isinstance(g, list) and g for g in groups):
        _fail(file, "study.zip", "a list of groups of varied parameters, [[\"a\", \"b\"], ...]", groups)
    seen = set()
    for g in groups:
        for key in g:
            if key not in parameters or key in seen:
                _fail(file, "study.zip", f"each varied parameter at most once ({', '.join(parameters)})", key)
            seen.add(key)
        lengths = {k: len(parameters[k]) for k in g}
        if len(set(lengths.values())) > 1:
            _fail(file, "study.zip", "lists of one length to zip", lengths)
    fixed = doc.get("set", {})
    if not isinstance(fixed, dict):
        _fail(file, "set", "a table of scenario keys and the value each variant has", fixed)
    fixed = _flatten_set(fixed)
    for key in fixed:
        if key in parameters:
            _fail(file, f"set.{key}", "a key that [vary] does not vary", "both")
    figures = []
    for k, fig in enumerate(doc.get("figure", [])):
        where = f"figure[{k}]"
        if not isinstance(fig, dict):
            _fail(file, where, "a table", fig)
        for key in fig:
            if key not in FIGURE_KEYS:
                raise StudyError(f"{file}: unknown key '{where}.{key}' (valid: {', '.join(sorted(FIGURE_KEYS))})")
        f = Figure(**{key: fig[key] for key in fig})
        if f.kind not in ("line", "map"):
            _fail(file, f"{where}.kind", "\"line\" or \"map\"", f.kind)
        for key in ("against", "group_by", "along", "split_by"):
            value = getattr(f, key)
            if value and value not in parameters:
                _fail(file, f"{where}.{key}", f"one of the varied parameters ({', '.join(parameters)})", value)
        if not f.against:
            _fail(file, f"{where}.against", "the varied parameter for the x axis", "nothing")
        if f.kind == "map" and not f.along:
            _fail(file, f"{where}.along", "the varied parameter for the map's y axis", "nothing")
        if f.difference and (f.kind != "map" or not f.group_by or len(f.difference) != 2 or
                             not all(str(g) in map(str, parameters[f.group_by]) for g in f.difference)):
            _fail(file, f"{where}.difference", "in a map with group_by, two of the group's values [A, B]", f.difference)
        figures.append(f)
    return Study(file=file, name=name, bases=bases, combine=combine, parameters=parameters, zip=groups, fixed=fixed,
                 unset=unset,
                 metrics=metrics, figures=figures, description=head.get("description", ""))


def _format(value):
    """A value as part of a variant's name: 0.6 -> "0.6", 2e7 -> "2e7", 1e-5 -> "1e-5",
    [-2.0, 0.0, 0.0] -> "-2-0-0" (a run's name takes letters, digits, '_', '-' and '.')."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        mantissa, e, exponent = f"{value:g}".partition("e")
        return f"{mantissa}e{int(exponent)}" if e else mantissa
    if isinstance(value, list):
        return "-".join(_format(v) for v in value)
    return re.sub(r"[^A-Za-z0-9.-]+", "-", str(value)).strip("-")


def expand(study):
    """The variants' (name, values), in order: the product of the lists, the lists of each zip group
    side by side (combine = "zip": all of them)."""
    keys = list(study.parameters)
    # the factors of the product: each zip group one factor (its lists side by side), each other
    # parameter one
    zipped = {k for g in study.zip for k in g}
    factors = [[dict(zip(g, row)) for row in zip(*(study.parameters[k] for k in g))] for g in study.zip]
    factors += [[{k: v} for v in study.parameters[k]] for k in keys if k not in zipped]
    rows = []
    for combination in itertools.product(*factors):
        values = {}
        for part in combination:
            values.update(part)
        rows.append(tuple(values[k] for k in keys))
    shorts = {}
    for k in keys:
        short = k.rsplit(".", 1)[-1]
        shorts[k] = short if sum(1 for j in keys if j.rsplit(".", 1)[-1] == short) == 1 else k.replace(".", "-")
    out, seen = [], set()
    for row in rows:
        values = dict(zip(keys, row))
        parts = [_format(v) if k == "base" else f"{shorts[k].lstrip('@')}-{_format(v)}" for k, v in values.items()]
        name = "_".join(parts) or study.name
        while name in seen:
            name += "_"
        seen.add(name)
        out.append((name, values))
    return out


def make_variants(study):
    """Every variant as a checked scenario; the first one the loader rejects stops the study before
    anything runs, with the loader's message."""
    from . import load
    variants = []
    for name, values in expand(study):
        label = values.get("base", next(iter(study.bases)))
        base = study.bases[label]
        s = load(base)
        present = []
        for key in study.unset:
            try:
                s.get(key)
                present.append(key)
            except KeyError:
                pass
        changes = dict(study.fixed)
        changes.update({k: v for k, v in values.items() if k != "base" and not k.startswith("@")})
        changes["run.name"] = name
        try:
            s.update(changes, present)
        except ValueError as e:
            raise StudyError(f"{study.file}: variant {name}: {e}") from None
        variants.append(Variant(name=name, values=values, base=base, scenario=s, settle_key=s.settle_key))
    return variants


# --- one job, in whatever process runs it -----------------------------------------------------

def _write_atomically(path, text):
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def _log(job, text):
    line = f"{datetime.datetime.now().isoformat(timespec='seconds')} {text} {socket.gethostname()} {os.getpid()}\n"
    with open(job["log"], "a") as f:   # one short append: whole lines from concurrent writers
        f.write(line)


def execute(job, depends_on=None):
    """Settle or run one variant: job = {kind, name, toml, out, cache, log, error}. Idempotent: a
    finished folder is left as it is. Returns {name, kind, status, ran, error, wall_s}. Runs in a
    pool process or a Dask worker; its errors are returned, never raised."""
    result = {"name": job["name"], "kind": job["kind"], "status": "done", "ran": False, "error": "", "wall_s": 0.0}
    if depends_on is not None and depends_on.get("status") != "done":
        result.update(status="failed", error=f"settling failed: {depends_on.get('error', '')}")
        if job.get("error"):
            _write_atomically(job["error"], result["error"] + "\n")
        return result
    if os.path.isdir(job["out"]):
        return result
    os.environ["CARGODYN_CACHE_DIR"] = job["cache"]
    from . import Error, load
    _log(job, f"start {job['kind']} {job['name']}")
    start = time.monotonic()
    try:
        s = load(job["toml"])
        (s.settle if job["kind"] == "settle" else s.run)(job["out"], threads=1, quiet=True)
        if job.get("error") and os.path.exists(job["error"]):
            os.remove(job["error"])
    except Exception as e:   # a cargodyn error, or anything else: recorded, and the others go on
        if os.path.isdir(job["out"]):
            # another worker finished the same job first (a task of an interrupted study that ran
            # on): its folder stands, this one's commit found it there
            result.update(ran=True, wall_s=time.monotonic() - start)
            _log(job, f"end {job['kind']} {job['name']} duplicate")
            return result
        result.update(status="failed", error=str(e) if isinstance(e, Error) else f"{type(e).__name__}: {e}")
        if job.get("error"):
            _write_atomically(job["error"], str(e) + "\n")
    result.update(ran=True, wall_s=time.monotonic() - start)
    _log(job, f"end {job['kind']} {job['name']} {result['status']}")
    return result


# --- running a study ----------------------------------------------------------------------------

@dataclass
class StudyReport:
    folder: str
    variants: int = 0
    finished_before: int = 0
    ran: int = 0
    failed: int = 0
    wall_s: float = 0.0


class _Progress:
    def __init__(self, name, total, quiet):
        self.name, self.total, self.quiet, self.done, self.failed = name, total, quiet, 0, 0
        self.start = time.monotonic()

    def record(self, result):
        self.done += 1
        self.failed += result["status"] != "done"
        if self.quiet:
            return
        elapsed = time.monotonic() - self.start
        eta = elapsed * (self.total - self.done) / self.done if self.done else 0.0
        failed = f", {self.failed} failed" if self.failed else ""
        status = "" if result["status"] == "done" else f"  ({result['name']} failed: {result['error'].splitlines()[0]})"
        print(f"study {self.name}: {self.done}/{self.total} runs{failed}  elapsed {elapsed:.0f} s  ETA {eta:.0f} s{status}",
              file=sys.stderr, flush=True)


def _jobs(study, out, variants, retry_failed):
    """The settle jobs (one per settled state the pending variants need) and the run jobs."""
    runs_dir = os.path.join(out, "runs")
    common = {"cache": os.path.join(out, "cache"), "log": os.path.join(out, "executions.log")}
    settles, runs = {}, []
    for v in variants:
        run = dict(common, kind="run", name=v.name, toml=os.path.join(runs_dir, v.name + ".toml"),
                   out=os.path.join(runs_dir, v.name), error=os.path.join(runs_dir, v.name + ".error.txt"))
        if os.path.isdir(run["out"]) or (os.path.exists(run["error"]) and not retry_failed):
            continue
        if v.settle_key and v.settle_key not in settles:
            folder = hashlib.sha1(v.settle_key.encode()).hexdigest()[:16]   # the key is a long text
            settles[v.settle_key] = dict(common, kind="settle", name=v.name, toml=run["toml"],
                                         out=os.path.join(out, "settled", folder), error="")
        runs.append((v.settle_key, run))
    return settles, runs


def _interrupt_children(executor):
    # the pool's processes clean up their run folders on SIGINT, as a run from a terminal does
    for p in list(getattr(executor, "_processes", {}).values()):
        try:
            os.kill(p.pid, signal.SIGINT)
        except (ProcessLookupError, OSError):
            pass


def _run_local(settles, runs, workers, progress):
    """A pool of `workers` processes; the runs of a settled state start once it is settled."""
    context = multiprocessing.get_context("spawn")
    results = []
    with concurrent.futures.ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
        try:
            pending = {pool.submit(execute, job): ("settle", key) for key, job in settles.items()}
            waiting = {}
            for key, job in runs:
                if key in settles:
                    waiting.setdefault(key, []).append(job)
                else:
                    pending[pool.submit(execute, job)] = ("run", key)
            while pending:
                finished, _ = concurrent.futures.wait(pending, return_when=concurrent.futures.FIRST_COMPLETED)
                for f in finished:
                    kind, key = pending.pop(f)
                    result = f.result()
                    if kind == "settle":
                        for job in waiting.pop(key, []):
                            pending[pool.submit(execute, job, result)] = ("run", key)
                    else:
                        results.append(result)
                        progress.record(result)
        except KeyboardInterrupt:
            _interrupt_children(pool)
            pool.shutdown(wait=True, cancel_futures=True)
            raise
    return results


def _run_dask(settles, runs, scheduler, progress):
    """The same on a Dask cluster: each job a task, each run depending on its settled state. A
    worker lost in the middle of a job has it rescheduled by the scheduler; the job is idempotent
    and its folder appears only when complete, so nothing is half-written or done twice."""
    from distributed import Client, as_completed
    results = []
    with Client(scheduler, timeout="30s") as client:
        settled = {key: client.submit(execute, job, key=f"settle-{job['out']}", pure=False)
                   for key, job in settles.items()}
        futures = [client.submit(execute, job, settled.get(key), key=f"run-{job['out']}", pure=False)
                   for key, job in runs]
        try:
            for future in as_completed(futures):
                result = future.result()
                future.release()
                results.append(result)
                progress.record(result)
        except KeyboardInterrupt:
            # what has not started never will; a run under way finishes on its worker (Dask cannot
            # stop a task), and its folder counts as finished for the next invocation
            client.cancel(futures + list(settled.values()))
            raise
    return results


def _remove_abandoned(runs_dir):
    """The temporary folders (NAME.tmp-PID) of variants that are finished: a worker lost in the
    middle of a run on another host leaves one that its host's next run would not see."""
    for entry in os.listdir(runs_dir):
        name, tmp, pid = entry.rpartition(".tmp-")
        if tmp and pid.isdigit() and os.path.isdir(os.path.join(runs_dir, name)):
            shutil.rmtree(os.path.join(runs_dir, entry), ignore_errors=True)


def run_study(file, out, workers=None, scheduler=None, retry_failed=False, quiet=False):
    """Expand the study of `file` into `out`, run what is missing (a local pool of `workers`
    processes, default the CPU count, or the Dask scheduler at `scheduler`), then write study.csv,
    the figures and index.html. Returns a StudyReport. Interrupted (Ctrl-C), it leaves every
    finished run in place and none half-written."""
    study = load_study(file)
    out = os.path.abspath(out)
    variants = make_variants(study)
    runs_dir = os.path.join(out, "runs")
    os.makedirs(runs_dir, exist_ok=True)
    shutil.copyfile(study.file, os.path.join(out, "study.toml"))
    for v in variants:   # each variant's scenario, as it runs, beside its folder
        path = os.path.join(runs_dir, v.name + ".toml")
        text = v.scenario.resolved_toml(runs_dir)
        if not os.path.exists(path) or open(path).read() != text:
            _write_atomically(path, text)
    settles, runs = _jobs(study, out, variants, retry_failed)
    report = StudyReport(folder=out, variants=len(variants), finished_before=len(variants) - len(runs))
    start = time.monotonic()
    if not quiet:
        where = f"the Dask scheduler {scheduler}" if scheduler else f"{workers or os.cpu_count()} local workers"
        print(f"study {study.name}: {len(variants)} variants, {report.finished_before} finished before, "
              f"{len(runs)} to run ({len(settles)} settled states) on {where}", file=sys.stderr, flush=True)
    progress = _Progress(study.name, len(runs), quiet)
    if runs:
        if scheduler:
            results = _run_dask(settles, runs, scheduler, progress)
        else:
            results = _run_local(settles, runs, workers or os.cpu_count() or 1, progress)
        report.ran = sum(r["ran"] for r in results)
    report.wall_s = time.monotonic() - start
    _remove_abandoned(runs_dir)
    from .report import write_outputs
    report.failed = write_outputs(study, variants, out, report)
    return report


def main(argv=None):
    parser = argparse.ArgumentParser(prog="cargodyn study", description="run a study (docs/studies.md)")
    parser.add_argument("study", help="study TOML file")
    parser.add_argument("-o", "--output", required=True, help="the study's folder (created, or resumed)")
    parser.add_argument("--workers", type=int, default=None, help="local pool size (default: the CPU count)")
    parser.add_argument("--scheduler", default=None, help="a Dask scheduler, tcp://HOST:8786, instead of the pool")
    parser.add_argument("--retry-failed", action="store_true", help="rerun the variants that failed before")
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error("--workers: expected an integer >= 1")
    if args.workers is not None and args.scheduler:
        parser.error("--workers and --scheduler: give one (the cluster's workers are its own)")
    try:
        report = run_study(args.study, args.output, args.workers, args.scheduler, args.retry_failed, args.quiet)
    except StudyError as e:
        print(f"cargodyn: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"cargodyn: study interrupted; the finished runs stay in {args.output}, "
              "and the same command runs what is missing", file=sys.stderr)
        return 130
    if not args.quiet:
        print(f"study in {report.folder}: {report.variants} variants, {report.ran} run now in {report.wall_s:.1f} s, "
              f"{report.failed} failed (study.csv, figures/, index.html)")
    return 1 if report.failed else 0


if __name__ == "__main__":
    sys.exit(main())
