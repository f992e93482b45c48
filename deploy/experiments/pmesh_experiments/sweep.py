"""A sweep: many runs one after another, each in its own run folder and DDS domain, with
progress (run i of N, the current run's figures, time left), every failure recorded with its
cause and counted, and --resume continuing where an interrupted sweep stopped.

On disk (OUT is the sweep's folder):
  OUT/plan.json      the runs planned (their specs); a resumed sweep must have the same plan
  OUT/results.jsonl  one line per finished run (ok, flagged or failed), appended as they end
  OUT/runs/RUN_ID/   each run's folder: profile, Cyclone files, logs, metrics.json, result.json
"""

import json
import sys
import time
from pathlib import Path

from . import mesh_run


def _fmt_time(s):
    s = int(max(0, s))
    return f"{s // 3600}h{s % 3600 // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


def load_results(out_dir):
    """The results recorded so far, by run id (the last line of a run wins)."""
    path = Path(out_dir) / "results.jsonl"
    results = {}
    if path.exists():
        for n, line in enumerate(path.read_text().splitlines(), 1):
            if not line.strip():
                continue
            try:
                r = json.loads(line)
            except ValueError as e:
                raise RuntimeError(f"{path}:{n}: not a JSON line ({e}); remove the line to resume")
            results[r["run_id"]] = r
    return results


class Progress:
    """Progress lines on stdout: one per second on a terminal (rewritten in place), else one
    every `every_s` seconds, plus one line per finished run."""

    def __init__(self, total, every_s=10.0, stream=sys.stdout):
        self.total, self.every_s, self.stream = total, every_s, stream
        self.tty = stream.isatty()
        self.last = 0.0
        self.walls = []

    def eta(self, remaining, current_budget=0.0):
        mean = sum(self.walls) / len(self.walls) if self.walls else current_budget
        return mean * remaining

    def running(self, i, spec, m, remaining):
        now = time.monotonic()
        if now - self.last < (1.0 if self.tty else self.every_s):
            return
        self.last = now
        links = m.get("links", {})
        shares = " ".join(f"{t} {l.get('delivered_share', 0) * 100:.0f}%"
                          for t, l in links.items() if l.get("written"))
        state = ("measuring" if m.get("window_open") else "waiting for the robot to move")
        line = (f"[{i}/{self.total}] {spec.run_id}: {state} {m.get('measured_sim_s', 0):.0f}/"
                f"{spec.duration_s:g} s, collisions {m.get('collisions', 0)}, "
                f"min clearance {m.get('min_clearance_m', 0):.2f} m, degraded "
                f"{m.get('time_degraded_s', 0):.1f} s, stopped {m.get('time_stopped_s', 0):.1f} s; "
                f"{shares}; left ~{_fmt_time(self.eta(remaining, mesh_run.wall_budget_s(spec) / 2))}")
        if self.tty:
            self.stream.write("\r\033[K" + line[:200])
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

    def finished(self, i, result, describe):
        self.walls.append(result.get("wall_s", 0.0))
        if self.tty:
            self.stream.write("\r\033[K")
        status = result["status"]
        text = describe(result) if status != "failed" else "FAILED: " + result.get("cause", "")
        self.stream.write(f"[{i}/{self.total}] {result['run_id']} {status} in "
                          f"{result.get('wall_s', 0):.0f} s: {text}\n")
        self.stream.flush()


def run_sweep(specs, out_dir, tree, resume=False, retry_failed=False, domain_base=215,
              domain_count=16, judge=None, describe=None, log=print, run=None):
    """Runs every spec not done yet; returns {run_id: result} for the whole plan, in plan order.
    `judge(result)` may turn an ok result into 'flagged' (with a cause); `describe(result)` is
    the one-line figures printed when a run ends. `run` runs one spec (default mesh_run.run_one,
    with its arguments; another experiment's runs, e.g. avoid_run.run_one, take the same)."""
    run = run or mesh_run.run_one
    out_dir = Path(out_dir)
    describe = describe or (lambda r: "")
    plan = [s.validate().to_dict() for s in specs]
    ids = [p["run_id"] for p in plan]
    if len(set(ids)) != len(ids):
        raise ValueError("the sweep plans two runs with the same id")
    plan_file = out_dir / "plan.json"
    if out_dir.exists() and (out_dir / "results.jsonl").exists() and not resume:
        raise RuntimeError(f"{out_dir} holds a sweep already: --resume to continue it, or choose "
                           "another --out")
    if resume and plan_file.exists():
        old = json.loads(plan_file.read_text())
        if [p["run_id"] for p in old] != ids:
            raise RuntimeError(f"{plan_file}: that sweep planned other runs; --resume needs the "
                               "same preset or config")
    out_dir.mkdir(parents=True, exist_ok=True)
    plan_file.write_text(json.dumps(plan, indent=1) + "\n")
    done = load_results(out_dir) if resume else {}
    todo = [s for s in specs
            if s.run_id not in done or (retry_failed and done[s.run_id]["status"] == "failed")]
    if resume:
        log(f"resuming: {len(specs) - len(todo)} of {len(specs)} runs done already, "
            f"{len(todo)} to run")
    progress = Progress(len(specs))
    domains = [domain_base + k for k in range(domain_count)]
    with (out_dir / "results.jsonl").open("a") as results_file:
        for spec in todo:
            i = ids.index(spec.run_id) + 1
            log(f"[{i}/{len(specs)}] {spec.run_id}: " +
                ", ".join(f"{k}={v}" for k, v in spec.params.items()))
            domain = domains[(i - 1) % len(domains)]
            remaining = len(todo) - todo.index(spec)
            try:
                result = run(
                    spec, tree, out_dir / "runs" / spec.run_id, domain, domains,
                    on_progress=lambda m, i=i, spec=spec, r=remaining: progress.running(i, spec, m, r - 1),
                    log=log)
            except KeyboardInterrupt:
                log(f"\ninterrupted during {spec.run_id}: its mesh was stopped; "
                    "continue with --resume")
                raise
            except Exception as e:  # a runner bug must not lose the sweep: the run fails, named
                result = {"run_id": spec.run_id, "status": "failed", "spec": spec.to_dict(),
                          "cause": f"runner error: {type(e).__name__}: {e}", "metrics": None,
                          "wall_s": 0.0}
            if result["status"] == "ok" and judge:
                judge(result)
            results_file.write(json.dumps(result) + "\n")
            results_file.flush()
            done[spec.run_id] = result
            progress.finished(i, result, describe)
    return {s.run_id: done[s.run_id] for s in specs if s.run_id in done}
