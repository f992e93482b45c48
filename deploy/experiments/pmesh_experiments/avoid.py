"""`pioneer-mesh experiment avoid`: the avoidance benchmark (issue 18). Generates worlds of the
asked kinds (pioneer-sim --generate, one file per kind and seed, kept in OUT/worlds so any run can
be replayed), runs the mesh in each for a set simulated time with each asked controller
(`published`: the three-input rule base; `goal`: the goal-seeking one, ending at the goal), and
reports per run and per kind and controller: collisions (static, moving), minimum clearance, mean,
95th-percentile and clear-way speed, distance, time stuck, share of free area visited, doors passed
and goal reached with the time to it (avoid-metrics on the trajectory the simulator wrote).

  pioneer-mesh experiment avoid --worlds corridor:10,room:5 --controller both --out DIR
  pioneer-mesh experiment avoid --preset ci --out DIR          # the CI's short preset

OUT holds plan.json, results.jsonl (one line a run; --resume continues), results.csv,
summary.csv, summary.json, plots/*.png (gnuplot), report.md, report.html (with the worst runs'
trajectory pictures) and runs/RUN_ID/ (profile, logs, trajectory.csv, trajectory.png, metrics).
"""

import argparse
import csv
import json
import math
import shutil
import subprocess
import sys
import time
from pathlib import Path

from . import avoid_run, mesh_run, report, results as results_file, sweep

KINDS = ("corridor", "room", "doorways", "office")
REGRESSION_DIR = Path(__file__).resolve().parents[1] / "presets" / "avoid-regression"
PRESETS = {
    # A few short runs: a corridor and an office, both controllers, sonar only, fast.
    "ci": {"worlds": "corridor:1,office:1", "controller": "both",
           "duration": 20.0, "speed": 4.0},
    # The kept worlds where failures were found and fixed (presets/avoid-regression/README.md):
    # every goal must be reached.
    "regression": {"world_files": sorted(str(p) for p in REGRESSION_DIR.glob("*.yaml")),
                   "controller": "goal", "duration": 90.0, "speed": 4.0, "expect_goals": True},
    # The kept scenes where a safety option fixed a failure (presets/avoid-regression/README.md):
    # the published controller with the options, and no static collision.
    "regression-safety": {
        "world_files": sorted(str(p) for p in (REGRESSION_DIR / "safety").glob("*.yaml")),
        "controller": "published", "controller_flags": "--turn-clearance --back-off",
        "tag": "safe", "duration": 30.0, "speed": 4.0, "expect_no_static": True},
    # The benchmark.
    "full": {"worlds": "corridor:50,room:50,doorways:50,office:50", "controller": "both",
             "duration": 120.0, "speed": 2.0},
}

COLUMNS = [
    ("run_id", "", lambda r: r["run_id"]),
    ("kind", "", lambda r: r["spec"]["kind"]),
    ("world_seed", "", lambda r: r["spec"]["world_seed"]),
    ("controller", "", lambda r: label_of(r)),
    ("status", "", lambda r: r["status"]),
    ("cause", "", lambda r: r.get("cause", "")),
    ("duration", "s", lambda r: r["metrics"]["duration_s"]),
    ("static_collisions", "", lambda r: r["metrics"]["static_collisions"]),
    ("moving_collisions", "", lambda r: r["metrics"]["moving_collisions"]),
    ("moving_collisions_driving", "", lambda r: r.get("moving_collisions_driving")),
    ("static_collisions_after_push", "", lambda r: r.get("static_collisions_after_push")),
    ("static_collisions_turning", "", lambda r: r.get("static_collisions_turning")),
    ("min_clearance", "m", lambda r: r["metrics"]["min_clearance_m"]),
    ("mean_speed", "m/s", lambda r: r["metrics"]["mean_speed_mps"]),
    ("p95_speed", "m/s", lambda r: r["metrics"]["p95_speed_mps"]),
    ("clear_mean_speed", "m/s", lambda r: r["metrics"]["clear_mean_speed_mps"]),
    ("distance", "m", lambda r: r["metrics"]["distance_m"]),
    ("stuck", "s", lambda r: r["metrics"]["stuck_s"]),
    ("stuck_share", "", lambda r: r["metrics"]["stuck_share"]),
    ("visited_share", "", lambda r: r["metrics"]["visited_share"]),
    ("doors", "", lambda r: r["metrics"]["doors"]),
    ("doors_passed", "", lambda r: r["metrics"]["doors_passed"]),
    ("wide_doors", "", lambda r: r["metrics"]["wide_doors"]),
    ("wide_doors_passed", "", lambda r: r["metrics"]["wide_doors_passed"]),
    ("goal_reached", "", lambda r: int(goal_of(r)[0])),
    ("time_to_goal", "s", lambda r: goal_of(r)[1]),
    ("final_goal_distance", "m", lambda r: r["metrics"]["final_goal_distance_m"]),
    ("route_width", "m", lambda r: r.get("route_width_m")),
    ("odometry_error_end", "m", lambda r: r.get("odometry_error_end_m")),
    ("odometry_goal_distance_end", "m", lambda r: r.get("odometry_goal_distance_end_m")),
    ("real_time_factor", "", lambda r: r.get("real_time_factor")),
    ("wall", "s", lambda r: r.get("wall_s")),
]


def parse_worlds(text):
    out = []
    for part in text.split(","):
        kind, _, count = part.strip().partition(":")
        if kind not in KINDS:
            raise ValueError(f"--worlds: unknown kind '{kind}' (the kinds: {', '.join(KINDS)})")
        try:
            n = int(count)
        except ValueError:
            raise ValueError(f"--worlds: '{part}': expected KIND:COUNT, e.g. corridor:10")
        if not 1 <= n <= 1000:
            raise ValueError(f"--worlds: {part}: COUNT {n} not within [1, 1000]")
        out.append((kind, n))
    return out


def generate(tree, kind, seed, out_dir, movers=True):
    path = out_dir / f"{kind}_{seed}.yaml"
    if path.exists():
        return path
    cmd = [str(tree.bin_dir / "pioneer-sim"), "--generate", kind, "--seed", str(seed),
           "--out", str(path)] + ([] if movers else ["--no-movers"])
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=120)
    if p.returncode != 0:
        raise RuntimeError(f"pioneer-sim --generate {kind} --seed {seed}: {p.stderr.strip()}")
    return path


def kept_world(path):
    """(kind, seed) of a kept world file: the generator's (its `generated:` line), or for a world
    drawn by hand (a regression scene) its `name:` as the kind and seed 0, so its runs and table
    rows are its own."""
    import re
    text = Path(path).read_text()
    m = re.search(r"^generated: \{kind: (\w+), seed: (\d+)\}", text, re.M)
    if m:
        return m.group(1), int(m.group(2))
    n = re.search(r"^name: ([A-Za-z0-9_]+)\s*$", text, re.M)
    if not n:
        raise ValueError(f"{path}: neither a generated world ('generated: {{kind, seed}}') nor a "
                         "named one ('name: NAME')")
    return n.group(1), 0


def build_plan(args, tree, out):
    worlds_dir = out / "worlds"
    worlds_dir.mkdir(parents=True, exist_ok=True)
    controllers = ["published", "goal"] if args.controller == "both" else [args.controller]
    worlds = []
    for f in args.world_file or []:
        kind, seed = kept_world(f)
        worlds.append((kind, seed, Path(f).resolve()))
    for kind, count in parse_worlds(args.worlds) if args.worlds else []:
        for k in range(count):
            seed = args.seed_base + k
            worlds.append((kind, seed, generate(tree, kind, seed, worlds_dir,
                                                movers=not args.no_movers)))
    specs = []
    for kind, seed, world in worlds:
        start, goal = avoid_run.read_world_header(world)
        for c in controllers:
            label = f"{c}.{args.tag}" if args.tag else c
            specs.append(avoid_run.AvoidSpec(
                run_id=f"{kind}-{seed}-{label}", world=str(world), kind=kind, world_seed=seed,
                controller=c, duration_s=args.duration, speed=args.speed, seed=seed,
                camera=args.camera, goal=goal, start=start, label=label,
                controller_flags=args.controller_flags.split() if args.controller_flags else [],
                sim_flags=args.sim_flags.split() if args.sim_flags else [],
                params={"kind": kind, "seed": seed, "controller": label}).validate())
    return specs


def merge_results(dirs, out):
    """OUT/results.jsonl from the sweeps in `dirs` (a run id found twice: the later folder's)."""
    merged = {}
    for d in dirs:
        if not (d / "results.jsonl").exists():
            raise ValueError(f"--merge {d}: no results.jsonl there")
        merged.update(sweep.load_results(d))
    with (out / "results.jsonl").open("w") as f:
        for r in merged.values():
            f.write(json.dumps(r) + "\n")
    return merged


def keep_in(out, r):
    """The run's picture (and its world file) inside OUT, for a report of merged sweeps whose
    run folders lie elsewhere; returns the picture's path relative to OUT, or None."""
    pic = Path(r.get("run_dir", "")) / "trajectory.png"
    if not pic.exists():
        return None
    if out in pic.parents:
        return pic.relative_to(out)
    dest = out / "runs" / r["run_id"]
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copy2(pic, dest / "trajectory.png")
    world = Path(r["spec"]["world"])
    if world.exists():
        (out / "worlds").mkdir(exist_ok=True)
        shutil.copy2(world, out / "worlds" / world.name)
    return (dest / "trajectory.png").relative_to(out)


def label_of(r):
    return r["spec"].get("label") or r["spec"]["controller"]


def goal_of(r):
    """(reached, time to goal): the trajectory's, or the simulator's when it ended the run at the
    goal between two trajectory samples (runs before the final sample was recorded)."""
    m = r.get("metrics") or {}
    if m.get("goal_reached"):
        return True, m["time_to_goal_s"]
    t = r.get("sim_goal_time_s")
    if t is None and "sim_goal_time_s" not in r and r.get("run_dir"):
        # Results recorded before the runner kept the simulator's word: its log has it.
        import re
        log = Path(r["run_dir"]) / "pioneer-sim.log"
        g = re.search(r"goal reached at ([0-9.]+) s", log.read_text(errors="replace")) \
            if log.exists() else None
        t = float(g.group(1)) if g else None
    return (True, t) if t is not None else (False, -1.0)


def describe(r):
    m = r.get("metrics") or {}
    if not m:
        return "FAILED: " + r.get("cause", "")
    goal = ""
    if r["spec"]["controller"] == "goal":
        reached, t = goal_of(r)
        goal = (f", goal in {t:.0f} s" if reached
                else f", goal not reached ({m['final_goal_distance_m']:.1f} m left)")
    return (f"collisions {m['static_collisions']}+{m['moving_collisions']} moving, min clearance "
            f"{m['min_clearance_m']:.2f} m, mean {m['mean_speed_mps']:.2f} m/s (clear "
            f"{m['clear_mean_speed_mps']:.2f}), stuck {m['stuck_share'] * 100:.0f}%, doors "
            f"{m['doors_passed']}/{m['doors']}{goal}")


def run_plan(specs, out, tree, resume, domains, log=print):
    """The runner core's sweep (progress, failures with causes, --resume) with avoid's runs."""
    done = sweep.run_sweep(specs, out, tree, resume=resume, domain_base=domains[0],
                           domain_count=len(domains), describe=describe, log=log,
                           run=avoid_run.run_one)
    return list(done.values())


ROUTE_WIDTH_BINS = (0.0, 0.7, 0.9, 1.2)  # metres: the lower edges of the bins of the goal table


def add_route_widths(tree, results):
    """Each goal world's widest start-to-goal route (avoid-metrics --route-width, once a world),
    kept in the result as route_width_m: how roomy the way was decides much of a goal's fate."""
    widths = {}
    for r in results:
        world = r["spec"]["world"]
        if not r["spec"].get("goal") or "route_width_m" in r:
            continue
        if world not in widths:
            widths[world] = None
            if Path(world).exists():
                p = subprocess.run([str(tree.bin_dir / "avoid-metrics"), "--world", world,
                                    "--route-width"], stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, text=True, timeout=120)
                if p.returncode == 0:
                    widths[world] = json.loads(p.stdout)["route_width_m"]
        r["route_width_m"] = widths[world]


DRIVING_MPS = 0.05  # the robot's speed above which a contact found it driving, not standing
TURNING_RAD_S = 0.2  # a turn rate above this with the robot not driving: turning in place


def add_trajectory_figures(results):
    """What each ok run's trajectory adds to its result, the file read once for both: the
    contact context (contact_context) and the odometry at the end (odometry_at_end). Figures a
    result already has (merged from an earlier report) are kept."""
    for r in results:
        if r["status"] != "ok":
            continue
        need_contacts = "static_collisions_turning" not in r
        need_odometry = "odometry_goal_distance_end_m" not in r
        if not (need_contacts or need_odometry):
            continue
        path = Path(r.get("run_dir", "")) / "trajectory.csv"
        rows = None
        if path.exists():
            with path.open() as f:
                rows = list(csv.DictReader(f))
        if need_contacts:
            r.update(contact_context(rows))
        if need_odometry:
            r.update(odometry_at_end(rows, r["spec"].get("goal")))


def contact_context(rows):
    """What a run's contacts began in, from its trajectory rows (None: no trajectory), at the
    sample where a count rose: moving_collisions_driving (the robot driving: maybe avoidable;
    standing: the walker's doing), static_collisions_after_push (after the run's first moving
    contact: the walker may have shoved the robot and turned its odometry) and
    static_collisions_turning (the rest, the robot turning in place: a corner swung into
    something)."""
    if rows is None:
        return dict(moving_collisions_driving=None, static_collisions_after_push=None,
                    static_collisions_turning=None)
    driving = after_push = turning = 0
    moving = static = 0
    recent = []  # (t, theta) of the last samples, for the turn rate
    for row in rows:
        t, v = float(row["t_s"]), abs(float(row["speed_mps"]))
        recent = (recent + [(t, float(row.get("theta_rad", 0) or 0))])[-5:]
        n_moving, n_static = int(row["moving_collisions"]), int(row["static_collisions"])
        if n_moving > moving and v > DRIVING_MPS:
            driving += n_moving - moving
        if n_static > static:
            dt = recent[-1][0] - recent[0][0]
            rate = abs(math.remainder(recent[-1][1] - recent[0][1], 2 * math.pi)) / dt \
                if dt > 0 else 0.0
            if moving > 0:
                after_push += n_static - static
            elif v <= DRIVING_MPS * 1.6 and rate > TURNING_RAD_S:
                turning += n_static - static
        moving, static = max(moving, n_moving), max(static, n_static)
    return dict(moving_collisions_driving=driving, static_collisions_after_push=after_push,
                static_collisions_turning=turning)


def odometry_at_end(rows, goal):
    """odometry_error_end_m: how far the robot's odometry ended from its true position (the
    trajectory's last sample; both in the world frame). Goal mode steers by odometry, so this is
    how far off it was aiming by the end of the run. odometry_goal_distance_end_m: how far the
    goal was by odometry then (goal runs): within ODOMETRY_AT_GOAL_M the controller had reached
    its goal by its own reckoning and stopped. None without a trajectory with odometry."""
    last = rows[-1] if rows else None
    if last is None or "odom_x_m" not in last:
        return dict(odometry_error_end_m=None, odometry_goal_distance_end_m=None)
    ox, oy = float(last["odom_x_m"]), float(last["odom_y_m"])
    goal = goal or []
    return dict(
        odometry_error_end_m=round(math.hypot(float(last["x_m"]) - ox, float(last["y_m"]) - oy), 3),
        odometry_goal_distance_end_m=round(math.hypot(goal[0] - ox, goal[1] - oy), 3)
        if len(goal) == 2 else None)


# The controller aims for 0.15 m (the runner's --goal-radius); within this of the goal by
# odometry at the end, it had stopped there.
ODOMETRY_AT_GOAL_M = 0.2


def goals_missed_by_odometry(results):
    """Per goal controller: goal runs missed, by the odometry's error at the end, and how many
    of those with 0.3 m or more also had a walker's contact."""
    rows = []
    for ctl in sorted({label_of(r) for r in results if r["spec"]["controller"] == "goal"}):
        missed = [r for r in results if label_of(r) == ctl and r["status"] == "ok"
                  and not goal_of(r)[0] and r.get("odometry_error_end_m") is not None]
        if not missed:
            continue
        off = [r for r in missed if r["odometry_error_end_m"] >= 0.3]
        rows.append({"controller": ctl, "missed": len(missed),
                     "stopped_at_odometry_goal": sum(
                         1 for r in missed
                         if (r.get("odometry_goal_distance_end_m") or math.inf)
                         <= ODOMETRY_AT_GOAL_M),
                     "under_0_3": len(missed) - len(off),
                     "from_0_3_to_1": sum(1 for r in off if r["odometry_error_end_m"] < 1),
                     "from_1": sum(1 for r in off if r["odometry_error_end_m"] >= 1),
                     "off_with_walker": sum(1 for r in off
                                            if r["metrics"]["moving_collisions"] > 0)})
    return rows


def markdown_table(header, rows):
    """A markdown table: the column titles, then a row of cells for each of `rows`."""
    line = lambda cells: "| " + " | ".join(str(c) for c in cells) + " |"
    return "\n".join([line(header), "|" + "---|" * len(header)] + [line(r) for r in rows])


def odometry_markdown(rows):
    return markdown_table(
        ["controller", "goals missed", "odometry off < 0.3 m at the end", "0.3 - 1 m",
         "1 m or more", "of those 0.3 m or more: a walker's contact",
         "stopped at the goal by odometry"],
        [[g["controller"], g["missed"], g["under_0_3"], g["from_0_3_to_1"], g["from_1"],
          g["off_with_walker"], g["stopped_at_odometry_goal"]] for g in rows])


def contacts_markdown(rows):
    return markdown_table(
        ["kind", "controller", "static collisions", "after a walker's contact",
         "turning in place, no walker before", "other", "moving collisions",
         "robot driving at the contact"],
        [[r["kind"], r["controller"], r["static_collisions"], r["static_collisions_after_push"],
          r["static_collisions_turning"],
          r["static_collisions"] - r["static_collisions_after_push"]
          - r["static_collisions_turning"],
          r["moving_collisions"], r["moving_collisions_driving"]] for r in rows])


def goals_by_route_width(results):
    """Goal runs per controller and route-width bin: runs, goals reached."""
    rows = []
    edges = ROUTE_WIDTH_BINS + (math.inf,)
    for ctl in sorted({label_of(r) for r in results if r["spec"]["controller"] == "goal"}):
        for lo, hi in zip(edges, edges[1:]):
            rs = [r for r in results if label_of(r) == ctl and r["status"] == "ok"
                  and r.get("route_width_m") is not None and lo <= r["route_width_m"] < hi]
            if rs:
                rows.append({"controller": ctl, "from_m": lo, "to_m": hi, "runs": len(rs),
                             "reached": sum(1 for r in rs if goal_of(r)[0])})
    return rows


def goals_markdown(rows):
    def span(g):
        return (f"{g['from_m']:.1f} - {g['to_m']:.1f}" if g["to_m"] != math.inf
                else f"{g['from_m']:.1f} and wider")
    return markdown_table(
        ["controller", "widest route m", "goal runs", "reached", "share"],
        [[g["controller"], span(g), g["runs"], g["reached"],
          f"{100 * g['reached'] / g['runs']:.0f} %"] for g in rows])


def sign_test_p(a, b):
    """Two-sided exact sign test: how likely a split of a + b differing worlds at least this
    uneven is when neither controller is better (each world a fair coin)."""
    n, k = a + b, min(a, b)
    if n == 0:
        return 1.0
    return min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n)


def goals_paired(results):
    """Each pair of goal controllers, world by world over the worlds both ran once and finished:
    goals both reached, only the first, only the second, and the sign test on the last two. One
    arm's goal count moves by several goals between repeated runs, so a difference in totals says
    little until the worlds that differ are counted."""
    reached = {}
    repeated = set()
    for r in results:
        if r["spec"]["controller"] != "goal" or r["status"] != "ok":
            continue
        key = (label_of(r), r["spec"]["kind"], r["spec"]["world_seed"])
        if key in reached:
            repeated.add(key)  # run twice under one label: which run to pair is not clear
        reached[key] = bool(goal_of(r)[0])
    by_label = {}
    for (label, kind, seed), ok in reached.items():
        if (label, kind, seed) not in repeated:
            by_label.setdefault(label, {})[(kind, seed)] = ok
    rows = []
    labels = sorted(by_label)
    for i, first in enumerate(labels):
        for second in labels[i + 1:]:
            worlds = by_label[first].keys() & by_label[second].keys()
            if not worlds:
                continue
            x, y = by_label[first], by_label[second]
            a = sum(1 for w in worlds if x[w] and not y[w])
            b = sum(1 for w in worlds if y[w] and not x[w])
            rows.append({"first": first, "second": second, "worlds": len(worlds),
                         "both": sum(1 for w in worlds if x[w] and y[w]),
                         "only_first": a, "only_second": b, "sign_test_p": sign_test_p(a, b)})
    return rows


def paired_markdown(rows):
    return markdown_table(
        ["first", "second", "worlds", "goals (first, second)", "only the first", "only the second",
         "sign test p"],
        [[g["first"], g["second"], g["worlds"],
          f"{g['both'] + g['only_first']}, {g['both'] + g['only_second']}", g["only_first"],
          g["only_second"], f"{g['sign_test_p']:.3f}"] for g in rows])


def _mean(xs):
    xs = [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]
    return sum(xs) / len(xs) if xs else None


def summarize(results):
    """Per (kind, controller) and per controller over every kind."""
    groups = {}
    for r in results:
        s = r["spec"]
        for key in ((s["kind"], label_of(r)), ("all", label_of(r))):
            groups.setdefault(key, []).append(r)
    rows = []
    for (kind, ctl), rs in sorted(groups.items(), key=lambda kv: (kv[0][0] == "all", kv[0])):
        ok = [r for r in rs if r["status"] == "ok"]
        m = [r["metrics"] for r in ok]
        goals = [goal_of(r) for r in ok if r["metrics"]["has_goal"]] \
            if ctl.startswith("goal") else []
        doors = sum(x["wide_doors"] for x in m)
        clear = [x["clear_mean_speed_mps"] for x in m if x["clear_mean_speed_mps"] >= 0]
        rows.append({
            "kind": kind, "controller": ctl, "runs": len(rs), "ok": len(ok),
            "failed": len(rs) - len(ok),
            "static_collisions": sum(x["static_collisions"] for x in m),
            "runs_with_static_collision": sum(1 for x in m if x["static_collisions"] > 0),
            "moving_collisions": sum(x["moving_collisions"] for x in m),
            "moving_collisions_driving": sum(r.get("moving_collisions_driving") or 0 for r in ok),
            "static_collisions_after_push": sum(r.get("static_collisions_after_push") or 0
                                                for r in ok),
            "static_collisions_turning": sum(r.get("static_collisions_turning") or 0 for r in ok),
            "min_clearance_m": min((x["min_clearance_m"] for x in m), default=None),
            "mean_min_clearance_m": _mean([x["min_clearance_m"] for x in m]),
            "mean_speed_mps": _mean([x["mean_speed_mps"] for x in m]),
            "p95_speed_mps": _mean([x["p95_speed_mps"] for x in m]),
            "clear_mean_speed_mps": _mean(clear),
            "distance_m": _mean([x["distance_m"] for x in m]),
            "stuck_share": _mean([x["stuck_share"] for x in m]),
            "visited_share": _mean([x["visited_share"] for x in m]),
            "wide_doors": doors,
            "wide_doors_passed": sum(x["wide_doors_passed"] for x in m),
            "goal_runs": len(goals),
            "goals_reached": sum(1 for reached, _ in goals if reached),
            "time_to_goal_s": _mean([t for reached, t in goals if reached]),
        })
    return rows


def _fmt(v, d=2):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{d}f}"
    return str(v)


def table_markdown(rows):
    def share(x):
        return _fmt(None if x is None else x * 100, 1)
    return markdown_table(
        ["kind", "controller", "runs ok/all", "static coll. (runs)", "moving coll. (driving)",
         "min clear. m (mean)", "mean speed m/s", "p95", "clear-way speed", "stuck %", "visited %",
         "wide doors passed", "goals reached", "time to goal s"],
        [[r["kind"], r["controller"], f"{r['ok']}/{r['runs']}",
          f"{r['static_collisions']} ({r['runs_with_static_collision']})",
          f"{r['moving_collisions']} ({r['moving_collisions_driving']})",
          f"{_fmt(r['min_clearance_m'], 3)} ({_fmt(r['mean_min_clearance_m'], 3)})",
          _fmt(r["mean_speed_mps"], 3), _fmt(r["p95_speed_mps"], 3),
          _fmt(r["clear_mean_speed_mps"], 3), share(r["stuck_share"]), share(r["visited_share"]),
          f"{r['wide_doors_passed']}/{r['wide_doors']}" if r["wide_doors"] else "-",
          f"{r['goals_reached']}/{r['goal_runs']}" if r["goal_runs"] else "-",
          _fmt(r["time_to_goal_s"], 1)] for r in rows])


def badness(r):
    """For the worst runs: failures, static collisions, moving ones, goals missed, stuck time."""
    m = r.get("metrics")
    if not m:
        return 1e9
    missed = r["spec"]["controller"] == "goal" and m["has_goal"] and not goal_of(r)[0]
    return (m["static_collisions"] * 1000 + m["moving_collisions"] * 100 + missed * 50 +
            m["stuck_share"] * 40 + max(0.0, 0.3 - m["min_clearance_m"]) * 10)


def plots(out, rows):
    """Clustered bars per kind: published vs goal, for four figures (gnuplot, when present)."""
    gp = shutil.which("gnuplot")
    if not gp:
        return []
    pdir = out / "plots"
    pdir.mkdir(exist_ok=True)
    kinds = [k for k in KINDS if any(r["kind"] == k for r in rows)]
    ctls = sorted({r["controller"] for r in rows})
    made = []
    for name, key, scale, ylabel in (("mean_speed", "mean_speed_mps", 1, "mean speed, m/s"),
                                      ("clear_speed", "clear_mean_speed_mps", 1, "clear-way speed, m/s"),
                                      ("stuck", "stuck_share", 100, "time stuck, %"),
                                      ("min_clearance", "mean_min_clearance_m", 1, "mean minimum clearance, m")):
        data = pdir / f"{name}.dat"
        with data.open("w") as f:
            f.write("kind " + " ".join(ctls) + "\n")
            for k in kinds:
                vals = []
                for c in ctls:
                    v = next((r[key] for r in rows if r["kind"] == k and r["controller"] == c), None)
                    vals.append("NaN" if v is None else f"{v * scale:.4f}")
                f.write(k + " " + " ".join(vals) + "\n")
        png = pdir / f"{name}.png"
        cols = " , ".join(f"'{data}' using {i + 2}:xtic(1) title columnheader({i + 2})"
                          for i in range(len(ctls)))
        script = (f"set terminal pngcairo size 640,400\nset output '{png}'\nset style data histograms\n"
                  f"set style fill solid 0.8 border -1\nset ylabel '{ylabel}'\nset yrange [0:*]\n"
                  f"set key top left\nset grid ytics\nplot {cols}\n")
        p = subprocess.run([gp], input=script, text=True, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, timeout=60)
        if p.returncode == 0 and png.exists():
            made.append(png)
        else:
            (pdir / f"{name}.err").write_text(p.stderr)
    return made


def section(title, text, body):
    """A report section: its heading, what it shows, and its table."""
    return [f"## {title}", "", text, "", body, ""]


def write_outputs(out, results, log=print):
    results_file.write_csv(out / "results.csv",
                           [results_file.Column(n, u, get) for n, u, get in COLUMNS], results)
    rows = summarize(results)
    with (out / "summary.csv").open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["kind"])
        w.writeheader()
        for r in rows:
            w.writerow(r)
    failed = [{"run_id": r["run_id"], "cause": r.get("cause", "")} for r in results
              if r["status"] != "ok"]
    by_width = goals_by_route_width(results)
    by_odometry = goals_missed_by_odometry(results)
    paired = goals_paired(results)
    (out / "summary.json").write_text(json.dumps({"groups": rows, "failed": failed,
                                                  "goals_by_route_width": by_width,
                                                  "goals_missed_by_odometry": by_odometry,
                                                  "goals_paired": paired,
                                                  "runs": len(results)}, indent=1) + "\n")
    made = plots(out, rows)
    # The worst runs of each controller (six in all when there is one controller).
    labels = sorted({label_of(r) for r in results})
    per = max(2, 6 // max(1, len(labels)))
    worst = [w for label in labels for w in sorted(
        (r for r in results if label_of(r) == label), key=badness, reverse=True)[:per]]
    md = ["# Avoidance benchmark", "",
          f"{len(results)} runs ({len(failed)} failed), written {time.strftime('%Y-%m-%d %H:%M')}.",
          "", table_markdown(rows), ""]
    md += section("What the collisions began in",
                  "From each run's trajectory, at the sample where a count rose. A static "
                  "collision after the run's first moving contact may follow a shove by the walker "
                  "(the robot pushed, its odometry turned); one with no walker before and the "
                  "robot turning in place is a corner swung into something; a moving contact with "
                  "the robot standing is the walker's doing.", contacts_markdown(rows))
    if by_width:
        md += section("Goals reached by the width of the widest route",
                      "The roomiest way from start to goal, at its narrowest place (static "
                      "obstacles only; the robot is 0.50 m wide).", goals_markdown(by_width))
    if paired:
        md += section("Goals, world by world",
                      "Each pair of goal controllers over the worlds both ran: the goals, the "
                      "worlds only one of them reached, and a two-sided sign test on those (the "
                      "chance of a split at least this uneven if neither were better). Runs are "
                      "not repeatable (the controller's loop runs on the wall clock), so a few "
                      "goals between two totals are often chance: the p says how often.",
                      paired_markdown(paired))
    if by_odometry:
        md += section("Goals missed, by where the odometry ended",
                      "Goal mode steers by odometry, so the odometry's error at the end of a "
                      "missed goal's run says how far off it was aiming by then (a walker's shove, "
                      "wheel slip in skid-steer turns). A run that wanders longer drifts more: the "
                      "error shows how much dead reckoning could be to blame, not that it was. The "
                      "last column counts the runs that ended within 0.2 m of the goal by "
                      "odometry: the controller had reached it by its own reckoning and stopped, "
                      "the truth more than 0.3 m away.", odometry_markdown(by_odometry))
    if failed:
        md += ["## Failed runs", ""] + [f"- `{f['run_id']}`: {f['cause']}" for f in failed] + [""]
    if made:
        md += ["## Plots", ""] + [f"![{p.stem}](plots/{p.name})" for p in made] + [""]
    md += ["## Worst runs", "", f"The {per} worst of each controller: failures first, then static "
           "collisions, moving ones, goals missed, time stuck, clearance.", ""]
    for r in worst:
        rel = keep_in(out, r)
        md.append(f"- `{r['run_id']}` ({Path(r['spec']['world']).name}): {describe(r)}")
        if rel:
            md += ["", f"  ![{r['run_id']}]({rel})", ""]
    (out / "report.md").write_text("\n".join(md) + "\n")
    (out / "report.html").write_text(report.to_html("\n".join(md) + "\n"))
    log(table_markdown(rows))
    log(f"results: {out}/results.csv, summary.csv, summary.json, report.html")
    return rows


def consistency_problems(results):
    """What the CI preset checks: every run ok and its figures computed and consistent."""
    problems = []
    for r in results:
        m = r.get("metrics")
        rid = r["run_id"]
        if r["status"] != "ok" or not m:
            problems.append(f"{rid}: {r['status']}: {r.get('cause', '')}")
            continue
        if not m["duration_s"] > 0:
            problems.append(f"{rid}: no simulated time recorded")
        if m["distance_m"] < 0.5:
            problems.append(f"{rid}: the robot hardly moved ({m['distance_m']:.2f} m)")
        if m["duration_s"] > 0 and abs(m["mean_speed_mps"] - m["distance_m"] / m["duration_s"]) > 1e-2:
            problems.append(f"{rid}: mean speed is not distance / time")
        if m["p95_speed_mps"] + 1e-9 < m["mean_speed_mps"] * 0.5 or m["p95_speed_mps"] > 1.3:
            problems.append(f"{rid}: p95 speed {m['p95_speed_mps']} is implausible")
        if not 0 <= m["stuck_share"] <= 1 or not 0 <= m["visited_share"] <= 1:
            problems.append(f"{rid}: a share outside [0, 1]")
        if m["doors_passed"] > m["doors"] or m["wide_doors_passed"] > m["wide_doors"]:
            problems.append(f"{rid}: more doors passed than there are")
        if not m["has_goal"] and r["spec"]["kind"] in KINDS:
            problems.append(f"{rid}: a generated world without a goal")
        if m["goal_reached"] != (m["time_to_goal_s"] >= 0):
            problems.append(f"{rid}: goal reached and time to goal disagree")
        reached, t = goal_of(r)
        if r["spec"]["controller"] == "goal" and reached and m["duration_s"] > t + 2.0:
            problems.append(f"{rid}: the run went on {m['duration_s'] - t:.1f} s "
                            "after the goal was reached")
    return problems


def file_problems(out, results):
    """Every output written: the CSV with a row a run, the summary, the report, each run's files."""
    problems = []
    for name in ("results.csv", "summary.csv", "summary.json", "report.md", "report.html"):
        if not (out / name).exists():
            problems.append(f"{name} was not written")
    if (out / "results.csv").exists():
        rows = (out / "results.csv").read_text().strip().splitlines()[1:]
        if len(rows) != len(results):
            problems.append(f"results.csv has {len(rows)} rows for {len(results)} runs")
    for r in results:
        run = Path(r.get("run_dir", out / "runs" / r["run_id"]))
        for name in ("trajectory.csv", "trajectory.png", "metrics.json", "result.json"):
            if not (run / name).exists():
                problems.append(f"{r['run_id']}: {name} was not written")
    return problems


def main(argv):
    ap = argparse.ArgumentParser(prog="pioneer-mesh experiment avoid",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--worlds", help="KIND:COUNT[,...], kinds " + ", ".join(KINDS))
    ap.add_argument("--controller", choices=("published", "goal", "both"))
    ap.add_argument("--preset", choices=sorted(PRESETS), help="a ready set of the options")
    ap.add_argument("--duration", type=float, help="simulated seconds a run (default 120)")
    ap.add_argument("--speed", type=float, help="simulated seconds per wall second (default 2)")
    ap.add_argument("--seed-base", type=int, default=1, help="the first world seed (default 1)")
    ap.add_argument("--camera", action="store_true",
                    help="with the stereo camera and stereo-depth (default: sonar only)")
    ap.add_argument("--no-movers", action="store_true", help="worlds without moving obstacles")
    ap.add_argument("--out", default=None, help="the sweep's folder (default build/experiments/avoid)")
    ap.add_argument("--resume", action="store_true", help="continue the sweep in --out")
    ap.add_argument("--fresh", action="store_true", help="remove what --out holds first")
    ap.add_argument("--report-only", action="store_true", help="rewrite the outputs from results.jsonl")
    ap.add_argument("--merge", action="append", metavar="DIR",
                    help="with --report-only: the results of these sweeps' folders (repeatable; "
                         "sweeps run apart, e.g. one per kind at once) into --out")
    ap.add_argument("--world-file", action="append",
                    help="a kept world to run (repeatable), besides --worlds: a generated one, or "
                         "one drawn by hand (its name is then its kind)")
    ap.add_argument("--controller-flags", default="",
                    help="more fuzzy-controller flags for every run, e.g. '--wait-when-blocked 4'")
    ap.add_argument("--sim-flags", default="",
                    help="more pioneer-sim flags for every run, e.g. '--gyro' (the robot's optional "
                         "gyro)")
    ap.add_argument("--tag", default="",
                    help="a name for those flags: the runs and tables say CONTROLLER.TAG")
    ap.add_argument("--domains", default="195-214", help="DDS domains to use, A-B (default 195-214)")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 unless every run is ok and its figures consistent (the CI preset)")
    ap.add_argument("--expect-goals", action="store_true",
                    help="with --check: every goal run must also reach its goal (the regression "
                         "preset)")
    ap.add_argument("--expect-no-static-collisions", action="store_true",
                    help="with --check: no run may touch a static obstacle (the regression-safety "
                         "preset)")
    args = ap.parse_args(argv)
    preset = PRESETS.get(args.preset, {})
    args.worlds = args.worlds or preset.get("worlds")
    args.controller = args.controller or preset.get("controller", "published")
    args.duration = args.duration or preset.get("duration", 120.0)
    args.speed = args.speed or preset.get("speed", 2.0)
    args.world_file = args.world_file or preset.get("world_files")
    args.expect_goals = args.expect_goals or preset.get("expect_goals", False)
    args.expect_no_static_collisions = (args.expect_no_static_collisions
                                        or preset.get("expect_no_static", False))
    args.controller_flags = args.controller_flags or preset.get("controller_flags", "")
    args.tag = args.tag or preset.get("tag", "")
    if args.preset in ("ci", "regression", "regression-safety"):
        args.check = True
    try:
        if not args.worlds and not args.world_file and not args.report_only:
            raise ValueError("--worlds KIND:COUNT[,...], --world-file FILE or --preset NAME is needed")
        if args.worlds:
            parse_worlds(args.worlds)
        if not 1 <= args.duration <= 86400 or not 0.001 <= args.speed <= 1000:
            raise ValueError("--duration within [1, 86400] s and --speed within [0.001, 1000]")
        a, _, b = args.domains.partition("-")
        domains = list(range(int(a), int(b or a) + 1))
        if not domains or not all(0 <= d <= 232 for d in domains):
            raise ValueError(f"--domains {args.domains}: DDS domains within [0, 232]")
        tree = _tree()
        out = Path(args.out or (tree.root / "build" / "experiments" / "avoid")).resolve()
        if args.fresh and out.exists():
            shutil.rmtree(out)
        out.mkdir(parents=True, exist_ok=True)
        if args.merge and not args.report_only:
            raise ValueError("--merge goes with --report-only")
        if args.merge:
            merge_results([Path(d) for d in args.merge], out)
        if args.report_only:
            results = list(sweep.load_results(out).values())
            _check_built(tree, False)
        else:
            _check_built(tree, args.camera)
            specs = build_plan(args, tree, out)
            print(f"avoid: {len(specs)} runs ({args.worlds}, controller {args.controller}, "
                  f"{args.duration:g} simulated s at {args.speed:g}x, "
                  f"{'stereo' if args.camera else 'sonar only'}) in {out}", flush=True)
            results = run_plan(specs, out, tree, args.resume, domains,
                               log=lambda s: print(s, flush=True))
        add_route_widths(tree, results)
        add_trajectory_figures(results)
        write_outputs(out, results)
    except (ValueError, RuntimeError, OSError) as e:
        print(f"experiment avoid: {e}", file=sys.stderr)
        return 2
    if args.check:
        problems = consistency_problems(results) + file_problems(out, results)
        if args.expect_goals:
            problems += [f"{r['run_id']}: goal not reached ({describe(r)})" for r in results
                         if r["spec"]["controller"] == "goal" and not goal_of(r)[0]]
        if args.expect_no_static_collisions:
            problems += [f"{r['run_id']}: {r['metrics']['static_collisions']} static collisions"
                         for r in results
                         if (r.get("metrics") or {}).get("static_collisions", 0) > 0]
        for p in problems:
            print(f"check: {p}", file=sys.stderr)
        if problems:
            return 1
        print(f"check: {len(results)} runs ok, figures consistent")
    return 0


def _tree():
    return mesh_run.Tree.find()


def _check_built(tree, camera):
    need = ["pioneer-sim", "sip-bridge", "fuzzy-controller", "avoid-metrics"] + \
        (["stereo-depth"] if camera else [])
    missing = [p for p in need if not (tree.bin_dir / p).exists()]
    if missing:
        raise RuntimeError(f"not built: {', '.join(missing)} (in {tree.bin_dir}; cmake --build "
                           f"build --target {' '.join(missing)})")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
