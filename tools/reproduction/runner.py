"""Runs the studies with the lcmsph binary, several at a time (one OpenMP thread each), and caches them:
a run directory whose stamp matches the study (case file contents and overrides) and whose
summary.json says the run ended normally is reused, and one of the same study that was stopped is
continued from its last checkpoint (`lcmsph run --resume`), so the command resumes where it stopped."""
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

STAMP = "reproduce_stamp.json"
FINISHED = ("filled", "end_time")


def _sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def stamp_of(study, root):
    return {"case": study.case, "case_sha256": _sha256(os.path.join(root, study.case)), "sets": study.all_sets()}


def is_cached(study, root, run_dir):
    try:
        with open(os.path.join(run_dir, STAMP)) as f:
            stamp = json.load(f)
        with open(os.path.join(run_dir, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError):
        return False
    return stamp == stamp_of(study, root) and summary.get("status") in FINISHED


def can_resume(study, root, run_dir):
    """A run of this study that was stopped (killed, or interrupted) after writing a checkpoint."""
    try:
        with open(run_dir + ".pending.json") as f:
            pending = json.load(f)
    except (OSError, ValueError):
        return False
    checkpoints = os.path.join(run_dir, "checkpoints")
    return (pending == stamp_of(study, root) and os.path.isdir(checkpoints)
            and any(name.endswith(".ckpt") for name in os.listdir(checkpoints)))


def run_study(study, binary, root, runs_dir, log):
    run_dir = os.path.join(runs_dir, study.name)
    if is_cached(study, root, run_dir):
        log(f"cached   {study.name}")
        return run_dir
    os.makedirs(runs_dir, exist_ok=True)
    if can_resume(study, root, run_dir):
        command = [binary, "run", "--resume", run_dir, "--threads", "1"]
    else:
        shutil.rmtree(run_dir, ignore_errors=True)
        with open(run_dir + ".pending.json", "w") as f:  # beside the run directory: lcmsph owns it
            json.dump(stamp_of(study, root), f, indent=1)
        command = [binary, "run", os.path.join(root, study.case), "--out", run_dir, "--threads", "1"]
        for s in study.all_sets():
            command += ["--set", s]
    log(f"running  {study.name}: {' '.join(command)}")
    start = time.time()
    with open(os.path.join(runs_dir, study.name + ".log"), "a") as out:
        result = subprocess.run(command, stdout=out, stderr=subprocess.STDOUT)
    if result.returncode != 0:
        log(f"FAILED   {study.name} (exit {result.returncode}, see {run_dir}.log)")
        return None
    with open(os.path.join(run_dir, STAMP), "w") as f:
        json.dump(stamp_of(study, root), f, indent=1)
    log(f"finished {study.name} in {time.time() - start:.0f} s")
    return run_dir


def run_all(studies, binary, root, runs_dir, jobs):
    def log(line):
        print(f"[reproduce] {line}", file=sys.stderr, flush=True)

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {s.name: pool.submit(run_study, s, binary, root, runs_dir, log) for s in studies}
        return {name: f.result() for name, f in futures.items()}
