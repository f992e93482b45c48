"""The qos-loss experiment: what a lossy wireless link does to the robot's safety.

A sweep is the product of loss rate x QoS profile of the lossy topics x where the loss is x
camera encoding x world x seed. The loss is Cyclone's own fault injection in the sending
processes of the lossy links (cyclone.py); every run is the whole mesh for a set simulated time
(mesh_run.py), measured by pmesh-probe. See deploy/experiments/README.md.
"""

import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

from . import mesh_run, plots, report, results, sweep
from .mesh_run import RunSpec, Tree

# Where the loss is: which processes send lossily and which topics that makes lossy. A process's
# loss hits everything it sends (its acknowledgements and discovery too), as a radio would.
LINKS = {
    "camera": (("pioneer-sim",), ("StereoFrame",)),
    "depth": (("stereo-depth",), ("StereoObstacle",)),
    "command": (("fuzzy-controller",), ("WheelCommand",)),
    "camera+depth": (("pioneer-sim", "stereo-depth"), ("StereoFrame", "StereoObstacle")),
    "all": (("pioneer-sim", "stereo-depth", "fuzzy-controller"),
            ("StereoFrame", "StereoObstacle", "WheelCommand")),
}
LINK_TOPICS = ("StereoFrame", "StereoObstacle", "WheelCommand")
# Topics whose writer keeps pace with its CPU, not with the simulated clock: stereo-depth
# processes only the newest of the frame pairs it took at one wake-up, so on a loaded machine (CI
# runs two tests at once) it writes fewer. The smoke check holds their written count to no more
# than the loss-free run's 1.5 times, and more than none; a CI run wrote 38 against 80 at 60 % loss.
PACED_BY_CPU = frozenset({"StereoObstacle"})
# The topics' own profiles (idl/runtime/qos_profile.h), for the loss check.
DEFAULT_RELIABLE = {"StereoFrame": False, "StereoObstacle": False, "WheelCommand": True}

# QoS profiles of the lossy topics, as --qos settings applied to each of them ("" = the mesh's
# own profile for that topic: best effort for frames and results, reliable for commands).
PROFILES = {
    "published": "",
    "best-effort": "reliability=best-effort",
    "reliable": "reliability=reliable",
    "reliable-depth4": "reliability=reliable,depth=4",
    "reliable-lifespan": "reliability=reliable,lifespan=0.5",
    "best-effort-deadline": "reliability=best-effort,deadline=0.5",
}
ENCODINGS = ("mono8", "bgr8", "jpeg", "png")
PRESETS_DIR = Path(__file__).resolve().parents[1] / "presets" / "qos-loss"
# Written into every run: the truth and the trace keep more than their last sample at the
# writer, so that the probe's view of the robot survives the simulator's or controller's loss
# (reliable retransmission then repairs it; keep-last-1 would replace what was lost).
MEASUREMENT_FLAGS = {"pioneer-sim": ["--qos", "SimTruth:depth=100"],
                     "fuzzy-controller": ["--qos", "ControllerTrace:depth=100"]}

CONFIG_KEYS = {"name", "description", "camera", "worlds", "duration_s", "warmup_s", "speed", "seeds",
               "loss_pct", "links", "profiles", "encodings", "flags", "checks", "domain_base",
               "domain_count"}


def load_config(preset=None, config_file=None):
    if config_file:
        path = Path(config_file)
    else:
        path = PRESETS_DIR / f"{preset or 'smoke'}.json"
        if not path.exists():
            names = sorted(p.stem for p in PRESETS_DIR.glob("*.json"))
            raise ValueError(f"no preset '{preset}' (the presets: {', '.join(names)})")
    try:
        config = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise ValueError(f"{path}: {e}")
    return validate_config(config, str(path))


def validate_config(c, where="config"):
    def bad(msg):
        raise ValueError(f"{where}: {msg}")

    unknown = set(c) - CONFIG_KEYS
    if unknown:
        bad(f"unknown key(s) {sorted(unknown)} (known: {sorted(CONFIG_KEYS)})")
    c.setdefault("name", Path(where).stem)
    c.setdefault("worlds", ["corridor.yaml"])
    c.setdefault("warmup_s", 10.0)
    c.setdefault("speed", 1.0)
    c.setdefault("seeds", [1])
    c.setdefault("links", ["camera+depth"])
    c.setdefault("profiles", ["published"])
    c.setdefault("encodings", ["mono8"])
    c.setdefault("flags", {})
    c.setdefault("checks", [])
    c.setdefault("domain_base", 215)
    c.setdefault("domain_count", 16)
    c.setdefault("camera", True)
    if not isinstance(c["camera"], bool):
        bad("camera: true or false")
    if "duration_s" not in c or "loss_pct" not in c:
        bad("needs duration_s and loss_pct")

    def number(key, lo, hi, v=None):
        v = c[key] if v is None else v
        if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v) \
                or not lo <= v <= hi:
            bad(f"{key}: {v!r} is not a number within [{lo}, {hi}]")

    number("duration_s", 0.5, 86400)
    number("warmup_s", 0, 3600)
    number("speed", 0.001, 1000)
    number("domain_base", 0, 230)
    number("domain_count", 1, 231)
    if c["domain_base"] + c["domain_count"] - 1 > 230:
        bad("domain_base + domain_count - 1 must be at most 230")
    for key in ("seeds", "loss_pct", "worlds", "links", "encodings"):
        if not isinstance(c[key], list) or not c[key]:
            bad(f"{key}: a non-empty list")
    for s in c["seeds"]:
        if not isinstance(s, int) or not 0 <= s < 2 ** 64:
            bad(f"seeds: {s!r} is not an integer within [0, 2^64-1]")
    for p in c["loss_pct"]:
        number("loss_pct", 0, 100, p)
    for link in c["links"]:
        if link not in LINKS:
            bad(f"links: unknown link {link!r} (one of {', '.join(LINKS)})")
        if not c["camera"] and link != "command":
            bad(f"links: {link} needs the camera (without it only the command link is lossy)")
    for e in c["encodings"]:
        if e not in ENCODINGS:
            bad(f"encodings: unknown encoding {e!r} (one of {', '.join(ENCODINGS)})")
    profiles = c["profiles"]
    if isinstance(profiles, list):
        for p in profiles:
            if p not in PROFILES:
                bad(f"profiles: unknown profile {p!r} (one of {', '.join(PROFILES)}, or give "
                    "an object NAME: 'key=value,...' of your own)")
        c["profiles"] = {p: PROFILES[p] for p in profiles}
    elif not isinstance(profiles, dict) or not profiles:
        bad("profiles: a list of profile names or an object NAME: 'key=value,...'")
    for name, settings in c["profiles"].items():
        if not isinstance(settings, str) or any(ch.isspace() for ch in settings) or ":" in settings:
            bad(f"profiles: {name}: settings are 'key=value,...' without blanks or a topic")
    if not isinstance(c["flags"], dict):
        bad("flags: an object PROGRAM: [flags...]")
    for prog, flags in c["flags"].items():
        if prog not in mesh_run.MESH_PROCESSES + (mesh_run.PROBE,) or not isinstance(flags, list):
            bad(f"flags: {prog!r}: a program of the mesh with a list of flags")
    for check in c["checks"]:
        if check not in ("smoke",):
            bad(f"checks: unknown check {check!r} (smoke)")
    return c


def build_specs(c, tree):
    specs = []
    for world in c["worlds"]:
        tree.world(world)  # a missing world is an error before anything runs
        for link in c["links"]:
            processes, topics = LINKS[link]
            for enc in c["encodings"]:
                for prof, settings in c["profiles"].items():
                    for loss in c["loss_pct"]:
                        for seed in c["seeds"]:
                            stem = Path(world).stem
                            rid = f"{link.replace('+', '-')}_{prof}_{enc}_{stem}_loss{loss:g}_seed{seed}"
                            flags = {p: list(f) for p, f in MEASUREMENT_FLAGS.items()}
                            for p, f in c["flags"].items():
                                flags.setdefault(p, []).extend(str(x) for x in f)
                            specs.append(RunSpec(
                                run_id=rid, world=world, duration_s=float(c["duration_s"]),
                                seed=seed, warmup_s=float(c["warmup_s"]), speed=float(c["speed"]),
                                camera=c["camera"], camera_encoding=enc,
                                qos=[f"{t}:{settings}" for t in topics] if settings else [],
                                loss={p: loss / 100.0 for p in processes}, flags=flags,
                                params={"loss_pct": loss, "profile": prof, "link": link,
                                        "encoding": enc, "world": stem, "seed": seed,
                                        "qos": settings or "(topic defaults)"}))
    return specs


# How often each lossy topic is written (the camera's and the controller's rates), for how many
# samples a window should see.
NOMINAL_HZ = {"StereoFrame": 10.0, "StereoObstacle": 10.0, "WheelCommand": 10.0}
# Bytes of one sample when none arrived to measure it: a 640x480 pair raw, or compressed.
PAIR_BYTES = {"mono8": 614400, "bgr8": 1843200, "jpeg": 60000, "png": 300000}
DATAGRAM_BYTES = 64000  # MaxMessageSize of the loopback profile (65500 B) less headers


def packets_per_sample(topic, encoding, mean_bytes):
    """UDP datagrams one sample takes: from its measured size, else a frame pair's size."""
    size = mean_bytes or (PAIR_BYTES.get(encoding, 614400) if topic == "StereoFrame" else 200)
    return max(1, math.ceil(size / DATAGRAM_BYTES))


def is_reliable(profile_settings, topic):
    if "reliability=reliable" in profile_settings:
        return True
    if "reliability=best-effort" in profile_settings:
        return False
    return DEFAULT_RELIABLE[topic]


def judge(result):
    """The loss check: on a best-effort lossy link the delivered share must follow the set loss
    rate p: (1 - p)^k for samples of k UDP datagrams (k from their mean size, give or take one),
    within three binomial standard errors plus 0.03. Outside: the run is flagged."""
    spec, m = result["spec"], result["metrics"]
    params = spec["params"]
    p = params["loss_pct"] / 100.0
    _, topics = LINKS[params["link"]]
    notes, flagged = [], False
    for t in topics:
        link = m["links"].get(t, {})
        n = link.get("written", 0)
        reliable = is_reliable(params.get("qos", ""), t)
        if n == 0:
            # Written counts come from the sequence numbers received: with nothing received the
            # probe cannot tell a dead link from a very lossy one. Nothing is expected when the
            # loss leaves fewer than a handful of whole samples, or when no frame arrived for
            # stereo-depth to answer.
            frames = m["links"].get("StereoFrame", {}).get("received", 0)
            expected = (m.get("measured_sim_s", 0) * NOMINAL_HZ[t] *
                        (1 - p) ** packets_per_sample(t, params["encoding"], 0))
            if t == "StereoObstacle" and "StereoFrame" in topics:
                expected = frames * (1 - p)  # at most one result a frame that arrived
            if p > 0 and reliable:
                notes.append(f"{t}: reliable, nothing arrived at this loss")
            elif p > 0 and expected < 5:
                notes.append(f"{t}: nothing arrived ({expected:.1f} expected at this loss)")
            else:
                notes.append(f"{t}: nothing written in the window FLAGGED")
                flagged = True
            continue
        share = link["delivered_share"]
        if reliable:
            notes.append(f"{t}: reliable, {share * 100:.0f}% delivered (retransmission repairs loss)")
            continue
        k = packets_per_sample(t, params["encoding"], link.get("mean_bytes", 0))
        # All k datagrams of a sample must arrive: (1 - p)^k, with k known to one datagram, and
        # three binomial standard errors for the sample count.
        q = (1 - p) ** k
        tol = 0.03 + 3 * math.sqrt(q * (1 - q) / n)
        lo = (1 - p) ** (k + 1 if k > 1 else 1) - tol
        hi = (1 - p) ** (k - 1 if k > 1 else 1) + tol
        ok = lo <= share <= hi
        notes.append(f"{t}: {share * 100:.1f}% delivered, expected {max(0, lo) * 100:.0f}-"
                     f"{min(1, hi) * 100:.0f}% ({k} packet(s) a sample){'' if ok else ' FLAGGED'}")
        flagged |= not ok
    result["loss_check"] = "flagged" if flagged else "ok"
    result["loss_check_note"] = "; ".join(notes)
    if flagged:
        result["status"] = "flagged"
        result["cause"] = "loss check: " + result["loss_check_note"]


def describe(result):
    m = result.get("metrics") or {}
    _, topics = LINKS[result["spec"]["params"]["link"]]
    links = ", ".join(f"{t} {m['links'][t]['delivered_share'] * 100:.0f}% p99 "
                      f"{m['links'][t]['latency_p99_ms']:.0f} ms" for t in topics if t in m.get("links", {}))
    return (f"collisions {m.get('collisions')}, min clearance {m.get('min_clearance_m', 0):.2f} m, "
            f"{m.get('distance_m', 0):.1f} m at {m.get('mean_speed_mps', 0):.2f} m/s, degraded "
            f"{m.get('time_degraded_s', 0):.1f} s, stopped {m.get('time_stopped_s', 0):.1f} s, "
            f"command timeout {m.get('time_command_timeout_s', 0):.1f} s; {links}; "
            f"loss check {result.get('loss_check', '-')}")


def columns():
    C, mt = results.Column, results.metric
    par = lambda k: (lambda r: r["spec"]["params"][k])
    cols = [
        C("run_id", "", lambda r: r["run_id"], "the run's name (its folder under runs/)"),
        C("status", "", lambda r: r["status"], "ok, flagged (the loss check failed) or failed"),
        C("loss_pct", "%", par("loss_pct"), "share of the lossy processes' UDP packets dropped"),
        C("profile", "", par("profile"), "QoS profile of the lossy topics"),
        C("qos", "", par("qos"), "its --qos settings"),
        C("link", "", par("link"), "where the loss is"),
        C("encoding", "", par("encoding"), "camera frame encoding"),
        C("world", "", par("world"), "world file"),
        C("seed", "", par("seed"), "the simulator's seed"),
        C("measured", "s", mt("measured_sim_s"), "simulated seconds measured"),
        C("window_start", "s", mt("window_start_sim_s"), "simulated time the robot first moved"),
        C("collisions", "count", mt("collisions"), "distinct collisions in the window"),
        C("min_clearance", "m", mt("min_clearance_m"), "smallest body-to-obstacle distance"),
        C("distance", "m", mt("distance_m"), "path length driven"),
        C("mean_speed", "m/s", mt("mean_speed_mps"), "distance / measured time"),
        C("time_degraded", "s", mt("time_degraded_s"), "controller DEGRADED: front from sonar"),
        C("time_stopped", "s", mt("time_stopped_s"), "controller STOPPED: inputs stale"),
        C("time_emergency", "s", mt("time_emergency_s"), "controller EMERGENCY stop"),
        C("time_command_timeout", "s", mt("time_command_timeout_s"),
          "bridge stopped the robot: no fresh WheelCommand"),
    ]
    for t in LINK_TOPICS:
        cols += [
            C(f"{t}_written", "samples", mt("links", t, "written"), "sequence numbers spanned"),
            C(f"{t}_received", "samples", mt("links", t, "received"), "distinct ones received"),
            C(f"{t}_delivered", "share", mt("links", t, "delivered_share"), "received / written"),
            C(f"{t}_lost", "samples", mt("links", t, "lost"), "written - received"),
            C(f"{t}_latency_p50", "ms", mt("links", t, "latency_p50_ms"), "source stamp to reception"),
            C(f"{t}_latency_p99", "ms", mt("links", t, "latency_p99_ms"), ""),
            C(f"{t}_deadline_missed", "count", mt("links", t, "deadline_missed"),
              "the probe's reader's requested-deadline misses"),
        ]
    cols += [
        C("loss_check", "", lambda r: r.get("loss_check", ""), "ok / flagged / empty (failed)"),
        C("domain", "", lambda r: r.get("domain"), "DDS domain of the run"),
        C("wall", "s", lambda r: r.get("wall_s"), "wall time of the run, start-up included"),
        C("load_avg_1m", "", lambda r: r.get("load_avg_1m"), "machine load at the run's start"),
        C("cause", "", lambda r: r.get("cause", ""), "why a run failed or was flagged"),
    ]
    return cols


def series_key(r, c):
    p = r["spec"]["params"]
    parts = [p["profile"]]
    if len(c["links"]) > 1:
        parts.append(p["link"])
    if len(c["encodings"]) > 1:
        parts.append(p["encoding"])
    if len(c["worlds"]) > 1:
        parts.append(p["world"])
    return ", ".join(parts)


AGGREGATED = ["collisions", "min_clearance_m", "distance_m", "mean_speed_mps", "time_degraded_s",
              "time_stopped_s", "time_emergency_s", "time_command_timeout_s"]


def summarize(c, plan, all_results):
    measured = [r for r in all_results if r.get("metrics") and r["status"] != "failed"]
    groups = []
    for (series, loss), rs in results.group(
            measured, lambda r: (series_key(r, c), r["spec"]["params"]["loss_pct"])).items():
        g = {"series": series, "loss_pct": loss, "runs": len(rs)}
        for k in AGGREGATED:
            g[k] = results.stats([r["metrics"].get(k) for r in rs])
        for t in LINK_TOPICS:
            for k in ("delivered_share", "latency_p50_ms", "latency_p99_ms", "deadline_missed"):
                g[f"{t}_{k}"] = results.stats([r["metrics"]["links"].get(t, {}).get(k)
                                               for r in rs if r["metrics"]["links"].get(t, {}).get("written")])
        groups.append(g)
    firsts = {}
    for series, gs in results.group(groups, lambda g: g["series"]).items():
        gs = sorted(gs, key=lambda g: g["loss_pct"])
        coll = [g["loss_pct"] for g in gs if (g["collisions"]["max"] or 0) > 0]
        stop = [g["loss_pct"] for g in gs
                if (g["time_stopped_s"]["max"] or 0) > 0.5 or (g["time_command_timeout_s"]["max"] or 0) > 0.5]
        firsts[series] = {"first_collision_loss_pct": coll[0] if coll else None,
                          "first_stop_loss_pct": stop[0] if stop else None}
    counts = {s: sum(1 for r in all_results if r["status"] == s) for s in ("ok", "flagged", "failed")}
    loads = [r.get("load_avg_1m") for r in all_results if r.get("load_avg_1m") is not None]
    return {"experiment": "qos-loss", "preset": c["name"], "config": c,
            "planned": len(plan), "recorded": len(all_results), **counts,
            "not_run": len(plan) - len(all_results),
            "load_avg_1m": results.stats(loads),
            "failures": [{"run_id": r["run_id"], "status": r["status"], "cause": r.get("cause", "")}
                         for r in all_results if r["status"] != "ok"],
            "first_collision_or_stop": firsts, "groups": groups}


def draw_plots(out, c, summary, all_results):
    pdir = out / "plots"
    made = []
    by_series = results.group(summary["groups"], lambda g: g["series"])

    def plot(name, title, ylabel, key, yrange=None):
        series = {s: [(g["loss_pct"], g[key]["mean"], g[key]["min"], g[key]["max"])
                      for g in gs if g[key]["mean"] is not None] for s, gs in by_series.items()}
        series = {s: pts for s, pts in series.items() if pts}
        if not series:
            return
        png = plots.line_plot(pdir, name, title, "packet loss [%]", ylabel, series, yrange)
        made.append((name, title, png))

    lossy = [t for t in LINK_TOPICS if any(t in LINKS[l][1] for l in c["links"])]
    plot("collisions", "Collisions against packet loss (mean, min-max over seeds)",
         "collisions in the window", "collisions")
    for t in lossy:
        plot(f"delivered_{t}", f"{t}: delivered share against packet loss", "delivered share",
             f"{t}_delivered_share", (0, 1.05))
    plot("time_degraded", "Time degraded (stereo unavailable, sonar front) against packet loss",
         "simulated s", "time_degraded_s")
    plot("time_stopped", "Time stopped by the controller (inputs stale) against packet loss",
         "simulated s", "time_stopped_s")
    plot("min_clearance", "Minimum clearance against packet loss", "m", "min_clearance_m")
    for t in lossy:
        plot(f"latency_p99_{t}", f"{t}: latency p99 (source stamp to reception)", "ms",
             f"{t}_latency_p99_ms")
    # The worst runs: most collisions, then least clearance.
    measured = [r for r in all_results if r.get("metrics") and r["metrics"].get("window_open")]
    worst = sorted(measured, key=lambda r: (-r["metrics"]["collisions"], r["metrics"]["min_clearance_m"]))[:3]
    trajectories = []
    for k, r in enumerate(worst):
        png = Path(r["run_dir"]) / "trajectory.png"
        if png.exists():
            shutil.copyfile(png, pdir / f"worst_{k + 1}.png")
            trajectories.append((f"worst_{k + 1}", r["run_id"], pdir / f"worst_{k + 1}.png"))
    csvs = [(r["run_id"], Path(r["run_dir"]) / "trajectory.csv") for r in worst
            if (Path(r["run_dir"]) / "trajectory.csv").exists()]
    if csvs:
        png = plots.trajectory_plot(pdir, "worst_paths", "True paths of the worst runs", csvs)
        made.append(("worst_paths", "True paths of the worst runs", png))
    return made, trajectories


def smoke_checks(c, plan, all_results):
    """The smoke preset's checks that the metrics hang together; returns the failures."""
    bad = []
    ids = {s.run_id for s in plan}
    if set(r["run_id"] for r in all_results) != ids:
        bad.append(f"runs not accounted for: {sorted(ids - set(r['run_id'] for r in all_results))}")
    for r in all_results:
        if r["status"] != "ok":
            bad.append(f"{r['run_id']}: {r['status']}: {r.get('cause', '')}")
    ok = [r for r in all_results if r["status"] == "ok"]
    for series, rs in results.group(ok, lambda r: series_key(r, c) + "|" + r["spec"]["params"]["link"]).items():
        rs = sorted(rs, key=lambda r: r["spec"]["params"]["loss_pct"])
        _, topics = LINKS[rs[0]["spec"]["params"]["link"]]
        free = [r for r in rs if r["spec"]["params"]["loss_pct"] == 0]
        for t in topics:
            shares = [(r["spec"]["params"]["loss_pct"], r["metrics"]["links"][t]["delivered_share"]) for r in rs]
            for f in free:
                l = f["metrics"]["links"][t]
                if l["received"] != l["written"] or l["written"] == 0:
                    bad.append(f"{series} {t}: the loss-free run delivered {l['received']} of {l['written']}")
            if not is_reliable(rs[0]["spec"]["params"]["qos"], t):
                for (p1, s1), (p2, s2) in zip(shares, shares[1:]):
                    if p2 > p1 and s2 > s1 + 0.05:
                        bad.append(f"{series} {t}: delivered share rose from {s1:.2f} at {p1:g}% "
                                   f"to {s2:.2f} at {p2:g}%")
                if len(shares) > 1 and shares[-1][0] > shares[0][0] and not shares[-1][1] < shares[0][1]:
                    bad.append(f"{series} {t}: delivered share did not fall with loss: {shares}")
            if free:
                w0 = free[0]["metrics"]["links"][t]["written"]
                for r in rs:
                    w = r["metrics"]["links"][t]["written"]
                    rcv = r["metrics"]["links"][t]["received"]
                    if rcv > w:
                        bad.append(f"{r['run_id']} {t}: received {rcv} > written {w}")
                    low = 0.0 if t in PACED_BY_CPU else 0.5 * w0
                    if w0 > 0 and not (low <= w <= 1.5 * w0 and w > 0):
                        bad.append(f"{r['run_id']} {t}: {w} written against {w0} in the loss-free "
                                   "run of the same duration")
    return bad


def finish(out, c, plan, log=print):
    """CSV, JSON summary, plots and the report from what results.jsonl holds."""
    recorded = sweep.load_results(out)
    all_results = [recorded[s.run_id] for s in plan if s.run_id in recorded]
    for r in all_results:  # the loss check again, as it is now (--report-only after a change)
        if r["status"] in ("ok", "flagged") and r.get("metrics") and r["metrics"].get("complete"):
            r["status"], r["cause"] = "ok", ""
            judge(r)
    results.write_csv(out / "results.csv", columns(), all_results)
    summary = summarize(c, plan, all_results)
    made, trajectories = draw_plots(out, c, summary, all_results)
    checks = smoke_checks(c, plan, all_results) if "smoke" in c["checks"] else None
    summary["checks"] = None if checks is None else {"passed": not checks, "failures": checks}
    results.write_json(out / "summary.json", summary)
    report.write(out, summary, columns(), all_results, made, trajectories)
    log(f"results: {out / 'results.csv'}, {out / 'summary.json'}, report {out / 'report.md'} "
        f"(and report.html), plots in {out / 'plots'}")
    log(f"runs: {summary['planned']} planned, {summary['ok']} ok, {summary['flagged']} flagged, "
        f"{summary['failed']} failed, {summary['not_run']} not run")
    return summary


def main(argv):
    ap = argparse.ArgumentParser(
        prog="pioneer-mesh experiment qos-loss",
        description="QoS-loss sweep: the whole mesh under Cyclone fault injection, measured from "
                    "its own topics (deploy/experiments/README.md).")
    src = ap.add_mutually_exclusive_group()
    src.add_argument("--preset", help="smoke (default), paper or full (deploy/experiments/presets/qos-loss)")
    src.add_argument("--config", help="a JSON sweep file (the presets show the keys)")
    ap.add_argument("--out", help="the sweep's folder (default build/experiments/qos-loss-PRESET)")
    ap.add_argument("--resume", action="store_true", help="continue the sweep in --out")
    ap.add_argument("--fresh", action="store_true", help="delete a sweep already in --out first")
    ap.add_argument("--retry-failed", action="store_true", help="with --resume: run failed runs again")
    ap.add_argument("--report-only", action="store_true", help="only redo CSV, summary, plots, report")
    ap.add_argument("--list", action="store_true", help="print the planned runs and exit")
    ap.add_argument("--domain-base", type=int, help="first DDS domain of the runs (default 215)")
    ap.add_argument("--domain-count", type=int, help="domains cycled through (default 16)")
    a = ap.parse_args(argv)
    # Ctrl-C and SIGTERM (a CI timeout) stop the current run's mesh and write what was measured,
    # also when started in the background, where SIGINT comes ignored.
    def interrupt(signum, frame):
        raise KeyboardInterrupt
    signal.signal(signal.SIGINT, interrupt)
    signal.signal(signal.SIGTERM, interrupt)
    try:
        c = load_config(a.preset, a.config)
        if a.domain_base is not None:
            c["domain_base"] = a.domain_base
        if a.domain_count is not None:
            c["domain_count"] = a.domain_count
        c = validate_config(c, a.config or f"preset {c['name']}")
        tree = Tree.find()
        specs = build_specs(c, tree)
    except (ValueError, RuntimeError) as e:
        print(f"qos-loss: error: {e}", file=sys.stderr)
        return 2
    out = Path(a.out or tree.root / "build" / "experiments" / f"qos-loss-{c['name']}").resolve()
    if any(ch.isspace() for ch in str(out)):
        print(f"qos-loss: error: --out {out}: no blanks in the path (profiles split on them)", file=sys.stderr)
        return 2
    if a.fresh and a.resume:
        print("qos-loss: error: --fresh and --resume contradict each other", file=sys.stderr)
        return 2
    if a.fresh and out.exists():
        if not (out / "plan.json").exists() and any(out.iterdir()):
            print(f"qos-loss: error: --fresh: {out} is not a sweep folder; not deleting it",
                  file=sys.stderr)
            return 2
        shutil.rmtree(out)
    if a.list:
        for s in specs:
            print(s.run_id, json.dumps(s.params))
        return 0
    budget = sum(mesh_run.wall_budget_s(s) / 2 for s in specs)
    print(f"qos-loss: preset {c['name']}: {len(specs)} runs of {c['duration_s']:g} simulated s at "
          f"speed {c['speed']:g} (about {budget / 60:.0f} min at most), domains "
          f"{c['domain_base']}..{c['domain_base'] + c['domain_count'] - 1}, out {out}; "
          f"load average {os.getloadavg()[0]:.2f}")
    if not a.report_only:
        try:
            needed = mesh_run.MESH_PROCESSES + (mesh_run.PROBE, "pmesh-topic")
            tree.check([p for p in needed if c["camera"] or p != "stereo-depth"])
            if "jpeg" in c["encodings"] or "png" in c["encodings"]:
                help_text = subprocess.run([str(tree.bin_dir / "pioneer-sim"), "--help"],
                                           stdout=subprocess.PIPE, text=True).stdout
                if "jpeg" not in help_text:
                    raise RuntimeError("this pioneer-sim has no compressed --camera-encoding")
            sweep.run_sweep(specs, out, tree, resume=a.resume, retry_failed=a.retry_failed,
                            domain_base=c["domain_base"], domain_count=c["domain_count"],
                            judge=judge, describe=describe)
        except KeyboardInterrupt:
            finish(out, c, specs)
            return 130
        except (ValueError, RuntimeError) as e:
            print(f"qos-loss: error: {e}", file=sys.stderr)
            return 2
    summary = finish(out, c, specs)
    if summary.get("checks") is not None:
        if summary["checks"]["passed"]:
            print("checks: passed")
        else:
            print("checks: FAILED\n  " + "\n  ".join(summary["checks"]["failures"]))
            return 1
    return 0 if summary["failed"] == 0 and summary["not_run"] == 0 else 1
