"""One run of the whole mesh: started and stopped through the service manager, measured by
pmesh-probe from the mesh's own topics, in a run folder, DDS domain and TCP port of its own.

A run's profile is the `sim` profile (deploy/profiles/sim.profile) with, for every service, its
own Cyclone configuration (cyclone.py: the loss of that process), the run's --qos specs and any
extra flags, and pmesh-probe started first. The run ends when the probe has measured its window;
then `pioneer-mesh down` stops the robot first and the rest after it.
"""

import contextlib
import json
import os
import re
import signal
import subprocess
import time
from dataclasses import dataclass, field, asdict
from pathlib import Path

from . import cyclone

# The programs of a run, in the sim profile; pmesh-probe is added by the runner.
MESH_PROCESSES = ("pioneer-sim", "sip-bridge", "stereo-depth", "fuzzy-controller")
PROBE = "pmesh-probe"
# The simulator's ARCOS port of a run on domain d (the launcher takes the next one when busy).
PORT_BASE = 18000


@dataclass
class RunSpec:
    """Everything one run needs. `params` are the factors it stands for (columns of the CSV)."""
    run_id: str
    world: str
    duration_s: float
    seed: int = 1
    warmup_s: float = 10.0
    speed: float = 1.0
    camera: bool = True
    camera_encoding: str = "mono8"
    qos: list = field(default_factory=list)    # --qos specs, given to every program
    loss: dict = field(default_factory=dict)   # process -> share of its UDP packets dropped
    flags: dict = field(default_factory=dict)  # process -> extra flags (a list of words)
    params: dict = field(default_factory=dict)

    def validate(self):
        if not re.fullmatch(r"[A-Za-z0-9_.=-]+", self.run_id):
            raise ValueError(f"run id {self.run_id!r}: letters, digits and _.=- only")
        for name in list(self.loss) + list(self.flags):
            if name not in MESH_PROCESSES + (PROBE,):
                raise ValueError(f"run {self.run_id}: unknown process {name!r} "
                                 f"(one of {', '.join(MESH_PROCESSES + (PROBE,))})")
        for name, share in self.loss.items():
            cyclone.loss_per_mille(share)
        if not 0.5 <= self.duration_s <= 86400:
            raise ValueError(f"run {self.run_id}: duration {self.duration_s} s not within [0.5, 86400]")
        if not 0.001 <= self.speed <= 1000:
            raise ValueError(f"run {self.run_id}: speed {self.speed} not within [0.001, 1000]")
        words = [self.world, self.camera_encoding] + list(self.qos)
        words += [w for f in self.flags.values() for w in f]
        for w in words:
            if not w or any(c.isspace() for c in str(w)) or "#" in str(w):
                raise ValueError(f"run {self.run_id}: {w!r}: profiles split words on blanks "
                                 "and '#' starts a comment; use values without them")
        return self

    def to_dict(self):
        return asdict(self)


@dataclass
class Tree:
    """Where the launcher, the programs and the data are (a source tree with its build)."""
    root: Path
    launcher: Path
    bin_dir: Path
    profiles_dir: Path
    worlds_dir: Path
    loopback_xml: Path

    @staticmethod
    def find(root=None, build_dir=None):
        here = Path(__file__).resolve().parents
        # deploy/experiments/pmesh_experiments in a source tree; installed, the same under
        # <prefix>/share/pioneer-mesh/experiments.
        root = Path(root or (here[3] if here[2].name == "deploy" else here[4]))
        build = Path(build_dir or os.environ.get("PMESH_BUILD_DIR") or root / "build")
        bin_dir = Path(os.environ.get("PMESH_BIN_DIR") or build / "bin")
        share = root / "share" / "pioneer-mesh"
        if (root / "deploy" / "pioneer-mesh").exists():
            return Tree(root, root / "deploy" / "pioneer-mesh", bin_dir, root / "deploy" / "profiles",
                        root / "sim_ode" / "worlds", root / "deploy" / "cyclonedds" / "loopback.xml")
        # An installed tree: <prefix>/bin/pioneer-mesh, data in <prefix>/share/pioneer-mesh.
        return Tree(root, root / "bin" / "pioneer-mesh", root / "bin", share / "profiles",
                    share / "worlds", share / "cyclonedds" / "loopback.xml")

    def world(self, name):
        p = Path(name)
        if not p.is_absolute() and not p.exists():
            p = self.worlds_dir / name
        if not p.exists():
            raise ValueError(f"no world {name} (looked in {self.worlds_dir})")
        return p.resolve()

    def check(self, programs=MESH_PROCESSES + (PROBE,)):
        missing = [p for p in programs if not (self.bin_dir / p).exists()]
        if missing:
            raise RuntimeError(f"not built: {', '.join(missing)} (in {self.bin_dir}; build them, "
                               "e.g. cmake --build build --target " + " ".join(missing) + ")")


def _profile_lines(sim_profile_text):
    """The sim profile's statements as (condition, kind, name, args) tuples and other lines."""
    for raw in sim_profile_text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        words = line.split()
        cond = ""
        if words[0] in ("when", "unless"):
            cond, words = " ".join(words[:2]), words[2:]
        yield cond, words[0], (words[1] if len(words) > 1 else ""), words[2:]


def make_profile(spec, tree, run_dir, port):
    """The run's profile text: the sim profile with each service's extra flags."""
    text = (tree.profiles_dir / "sim.profile").read_text()
    camera_flag = "pioneer-sim:--write-camera-calibration"
    out = [f"# generated by deploy/experiments for run {spec.run_id}", "cyclonedds builtin",
           f"set port {port}", f"set world {tree.world(spec.world)}"]
    sim_extra = [f"--seed {spec.seed}", f"--speed {spec.speed:g}",
                 f"--trajectory-png {run_dir}/trajectory.png",
                 # A safety net only: the runner stops the run when the probe is done.
                 f"--duration {(spec.warmup_s + spec.duration_s) * 3 + 120:g}"]
    if spec.camera:
        sim_extra.append(f"--camera-encoding {spec.camera_encoding}")
    else:
        sim_extra.append("--no-camera")
    out.append("set sim_extra " + " ".join(sim_extra))

    def extras(name):
        words = [f"--cdds-config {run_dir}/cdds/{name}.xml"]
        words += [f"--qos {q}" for q in spec.qos]
        words += [str(w) for w in spec.flags.get(name, [])]
        return " ".join(words)

    probe_args = [f"--out {run_dir}/metrics.json", f"--progress {run_dir}/progress.json",
                  f"--trajectory {run_dir}/trajectory.csv", f"--duration {spec.duration_s:g}",
                  f"--warmup {spec.warmup_s:g}",
                  f"--wall-timeout {wall_budget_s(spec) - 15:g}"]
    out.append(f"service {PROBE} " + " ".join(probe_args) + " " + extras(PROBE))
    for cond, kind, name, args in _profile_lines(text):
        if kind in ("set", "cyclonedds"):
            continue
        if cond.endswith(camera_flag):
            # The camera decides, not the program's --help: a run without one drops stereo.
            if (cond.startswith("when") and not spec.camera) or (cond.startswith("unless") and spec.camera):
                continue
            cond = ""
        line = " ".join(([cond] if cond else []) + [kind, name] + args)
        if kind == "service":
            line += " " + extras(name)
        out.append(line)
    return "\n".join(out) + "\n"


def wall_budget_s(spec):
    """Wall seconds a run may take before it is called failed (start-up and shut-down included)."""
    return (spec.warmup_s + spec.duration_s) / spec.speed * 2 + 90


def alive(pid_file):
    try:
        pid = int(pid_file.read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return False
    return Path(f"/proc/{pid}").exists() and "zombie" not in _proc_state(pid)


def _proc_state(pid):
    try:
        return Path(f"/proc/{pid}/status").read_text().split("State:")[1].split("\n")[0].lower()
    except (OSError, IndexError):
        return "zombie"


def log_tail(path, lines=8):
    try:
        text = path.read_text(errors="replace").splitlines()
    except OSError:
        return "(no log)"
    # The lines since the last start.
    for i in range(len(text) - 1, -1, -1):
        if text[i].startswith("=== "):
            text = text[i + 1:]
            break
    return " | ".join(t.strip() for t in text[-lines:])


@contextlib.contextmanager
def _signals_deferred():
    """SIGINT and SIGTERM held back while the block runs (stopping a run's mesh must not itself
    be interrupted: a killed `down` would leave the mesh running); raised after it."""
    caught = []
    handler = lambda signum, frame: caught.append(signum)  # noqa: E731
    old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        if caught:
            raise KeyboardInterrupt


def _append(path, text):
    with path.open("a") as f:
        f.write(text)


def launcher(tree, run_dir, *args, timeout=120):
    """Runs `pioneer-mesh --run-dir RUN_DIR ARGS...` of `tree` with a clean mesh environment (no
    inherited domain, run folder, Cyclone or security setting); returns (exit code, output)."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("PMESH_CDDS_CONFIG", "PMESH_RUN_DIR", "PMESH_DOMAIN", "PMESH_SECURITY_DIR")}
    env["PMESH_BIN_DIR"] = str(tree.bin_dir)
    env.setdefault("PMESH_PROBE_WAIT", "1.0")
    cmd = [str(tree.launcher), "--run-dir", str(run_dir), *args]
    try:
        p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, timeout=timeout)
        return p.returncode, p.stdout
    except subprocess.TimeoutExpired as e:
        return 124, str(e.stdout or "") + f"\n(timed out after {timeout} s)"


def bring_up(tree, run_dir, candidates, write_profile, log=print):
    """`pioneer-mesh up` of run_dir's run.profile on the first of the DDS domains `candidates`
    where no other mesh of this robot runs; write_profile(domain) writes run.profile for that
    domain first. Never interrupted half-way (SIGINT/SIGTERM deferred). Returns (domain, None),
    or (None, the cause) when the mesh did not come up."""
    for d in candidates:
        write_profile(d)
        rc = None
        try:
            with _signals_deferred():  # an interrupted `up` would leave half a mesh running
                rc, out = launcher(tree, run_dir, "up", str(run_dir / "run.profile"), "--domain",
                                   str(d))
                _append(run_dir / "launcher.log", f"$ up --domain {d}\n{out}\n")
        except KeyboardInterrupt:
            # Stopped while coming up: a mesh that came up is taken down before giving way.
            if rc == 0:
                bring_down(tree, run_dir)
            raise
        if rc == 0:
            return d, None
        if "already run" in out:
            log(f"  domain {d} is in use by another mesh; trying the next")
            continue
        last = [l for l in out.splitlines() if l.strip()][-6:]
        return None, "the mesh did not come up: " + " | ".join(last)
    return None, f"every domain tried is in use: {candidates}"


def bring_down(tree, run_dir):
    """`pioneer-mesh down` of run_dir (the robot first), logged; never interrupted half-way."""
    with _signals_deferred():
        rc, out = launcher(tree, run_dir, "down", timeout=90)
        _append(run_dir / "launcher.log", f"$ down\n{out}\n")
    return rc


def start_run(spec, run_dir, domain, **fields):
    """The start every experiment's run shares: `spec` checked, `run_dir` made afresh with the
    spec in spec.json, the clock started. Returns (run_dir resolved, start time, the result as
    it stands until the run succeeds: failed, no metrics, with `fields` added)."""
    spec.validate()
    run_dir = Path(run_dir).resolve()
    if run_dir.exists():
        subprocess.run(["rm", "-rf", str(run_dir)], check=True)
    run_dir.mkdir(parents=True)
    started = time.monotonic()
    result = {"run_id": spec.run_id, "status": "failed", "cause": "", "domain": domain, **fields,
              "wall_s": 0.0, "load_avg_1m": round(os.getloadavg()[0], 2),
              "started_at": time.strftime("%Y-%m-%dT%H:%M:%S"), "spec": spec.to_dict(),
              "metrics": None, "run_dir": str(run_dir)}
    (run_dir / "spec.json").write_text(json.dumps(spec.to_dict(), indent=1) + "\n")
    return run_dir, started, result


def run_one(spec, tree, run_dir, domain, domains=(), on_progress=None, log=print):
    """Runs `spec` in `run_dir` (made afresh) on `domain` (or the next of `domains` when another
    mesh of this robot runs there). Returns the result: a dict with status 'ok' or 'failed',
    cause, domain, wall_s, load average, the spec and the probe's metrics (None when failed
    before the probe wrote any)."""
    run_dir, started, result = start_run(spec, run_dir, domain, port=None)
    loss = {p: cyclone.loss_per_mille(spec.loss.get(p, 0.0)) for p in MESH_PROCESSES + (PROBE,)}
    cyclone.write_configs(tree.loopback_xml, run_dir / "cdds", loss)
    candidates = [domain] + [d for d in domains if d != domain]
    up_ok = False
    try:
        d, cause = bring_up(
            tree, run_dir, candidates,
            lambda d: (run_dir / "run.profile").write_text(
                make_profile(spec, tree, run_dir, PORT_BASE + d)), log)
        if d is None:
            result["cause"] = cause
            return result
        result["domain"], up_ok = d, True
        args = run_dir / "pioneer-sim.args"
        m = re.search(r"--port (\d+)", args.read_text() if args.exists() else "")
        result["port"] = int(m.group(1)) if m else PORT_BASE + d
        deadline = started + wall_budget_s(spec)
        last_progress = None
        while True:
            if not alive(run_dir / f"{PROBE}.pid"):
                break
            dead = [p for p in MESH_PROCESSES
                    if (run_dir / f"{p}.args").exists() and not alive(run_dir / f"{p}.pid")]
            if dead:
                name = dead[0]
                result["cause"] = f"{name} exited during the run: {log_tail(run_dir / f'{name}.log')}"
                return result
            if time.monotonic() > deadline:
                result["cause"] = f"no result within the wall budget of {wall_budget_s(spec):.0f} s"
                return result
            prog = run_dir / "progress.json"
            if on_progress and prog.exists():
                try:
                    m = prog.stat().st_mtime
                    if m != last_progress:
                        last_progress = m
                        on_progress(json.loads(prog.read_text()))
                except (OSError, ValueError):
                    pass
            time.sleep(0.5)
        metrics_file = run_dir / "metrics.json"
        if not metrics_file.exists():
            result["cause"] = f"pmesh-probe wrote no metrics: {log_tail(run_dir / f'{PROBE}.log')}"
            return result
        metrics = json.loads(metrics_file.read_text())
        result["metrics"] = metrics
        if not metrics.get("window_open"):
            result["cause"] = "the measuring window never opened (no SimTruth from the simulator?)"
        elif not metrics.get("complete"):
            result["cause"] = (f"incomplete: {metrics.get('measured_sim_s', 0):.1f} of "
                               f"{spec.duration_s:g} simulated s measured before the wall timeout")
        else:
            result["status"] = "ok"
        return result
    finally:
        with _signals_deferred():
            if up_ok:
                bring_down(tree, run_dir)
            result["wall_s"] = round(time.monotonic() - started, 1)
            summary = [l for l in log_tail(run_dir / "pioneer-sim.log", 40).split(" | ")
                       if "summary" in l.lower()]
            result["sim_summary"] = summary[-1] if summary else ""
            (run_dir / "result.json").write_text(json.dumps(result, indent=1) + "\n")
