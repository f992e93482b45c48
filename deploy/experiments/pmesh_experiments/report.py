"""The sweep's report page: report.md (and the same as report.html) putting the summary table,
the first loss rate that caused a collision or a stop, the failures, the plots and the worst
runs' trajectories together."""

import html
from pathlib import Path


def _f(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def _spread(s, digits=2, scale=1.0):
    if s["mean"] is None:
        return "-"
    if s["n"] <= 1 or s["min"] == s["max"]:
        return _f(s["mean"] * scale, digits)
    return f"{s['mean'] * scale:.{digits}f} ({s['min'] * scale:.{digits}f}-{s['max'] * scale:.{digits}f})"


def tables(summary):
    """The summary as Markdown table lines."""
    lossy = [t for t in ("StereoFrame", "StereoObstacle", "WheelCommand")
             if any(g[f"{t}_delivered_share"]["n"] for g in summary["groups"])]
    head = ["profile", "loss %", "runs", "collisions", "min clearance m", "degraded s", "stopped s",
            "cmd timeout s", "speed m/s"]
    for t in lossy:
        head += [f"{t} delivered %", f"{t} p99 ms"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for g in sorted(summary["groups"], key=lambda g: (g["series"], g["loss_pct"])):
        row = [g["series"], f"{g['loss_pct']:g}", str(g["runs"]), _spread(g["collisions"], 1),
               _spread(g["min_clearance_m"]), _spread(g["time_degraded_s"], 1),
               _spread(g["time_stopped_s"], 1), _spread(g["time_command_timeout_s"], 1),
               _spread(g["mean_speed_mps"])]
        for t in lossy:
            row += [_spread(g[f"{t}_delivered_share"], 0, 100), _spread(g[f"{t}_latency_p99_ms"], 0)]
        lines.append("| " + " | ".join(row) + " |")
    return lines


def firsts_table(summary):
    lines = ["| profile | first loss % with a collision | first loss % with a stop (> 0.5 s) |",
             "|---|---|---|"]
    for s, f in summary["first_collision_or_stop"].items():
        c, st = f["first_collision_loss_pct"], f["first_stop_loss_pct"]
        lines.append(f"| {s} | {'none' if c is None else f'{c:g}'} | {'none' if st is None else f'{st:g}'} |")
    return lines


def markdown(summary, plots, trajectories):
    c = summary["config"]
    load = summary["load_avg_1m"]
    md = [f"# qos-loss sweep: preset {summary['preset']}", "",
          f"{summary['planned']} runs planned: {summary['ok']} ok, {summary['flagged']} flagged by "
          f"the loss check, {summary['failed']} failed, {summary['not_run']} not run. Each run: "
          f"{c['duration_s']:g} simulated s measured at speed {c['speed']:g}, world(s) "
          f"{', '.join(c['worlds'])}, link(s) {', '.join(c['links'])}, encoding(s) "
          f"{', '.join(c['encodings'])}, seeds {c['seeds']}. Machine load average (1 min) at the "
          f"runs' start: mean {_f(load['mean'])}, min {_f(load['min'])}, max {_f(load['max'])}.", "",
          "Cells: mean over seeds (min-max). Times are simulated seconds inside the window.", ""]
    md += tables(summary)
    md += ["", "## First loss rate with a collision or a stop", ""] + firsts_table(summary)
    if summary.get("checks") is not None:
        ch = summary["checks"]
        md += ["", "## Checks", "", "passed" if ch["passed"] else "FAILED:"]
        md += [f"- {x}" for x in ch["failures"]]
    if summary["failures"]:
        md += ["", "## Failed and flagged runs", ""]
        md += [f"- `{f['run_id']}` ({f['status']}): {f['cause']}" for f in summary["failures"]]
    md += ["", "## Plots", ""]
    for name, title, png in plots:
        md += [f"### {title}", "", f"![{title}](plots/{name}.png)" if png else
               f"(gnuplot missing: plots/{name}.gp and .dat written)", ""]
    if trajectories:
        md += ["## The worst runs (the simulator's trajectory pictures)", ""]
        for name, run_id, _ in trajectories:
            md += [f"- `{run_id}`: ![{run_id}](plots/{name}.png)"]
    md += ["", "Per-run figures: results.csv (one row a run); everything: summary.json; each run's "
           "folder: runs/RUN_ID/ (logs, profile, Cyclone files, metrics.json)."]
    return "\n".join(md) + "\n"


def to_html(md_text):
    """A small Markdown-to-HTML for this page only (headings, tables, images, lists)."""
    out, in_table = ["<!doctype html><meta charset='utf-8'><title>qos-loss</title>",
                     "<style>body{font-family:sans-serif;max-width:1300px;margin:auto}"
                     "table{border-collapse:collapse}td,th{border:1px solid #aaa;padding:2px 6px;"
                     "font-size:13px}img{max-width:900px}</style>"], False
    for line in md_text.splitlines():
        if line.startswith("|"):
            cells = [html.escape(x.strip()) for x in line.strip("|").split("|")]
            if set(line) <= set("|-"):
                continue
            if not in_table:
                out.append("<table><tr>" + "".join(f"<th>{x}</th>" for x in cells) + "</tr>")
                in_table = True
            else:
                out.append("<tr>" + "".join(f"<td>{x}</td>" for x in cells) + "</tr>")
            continue
        if in_table:
            out.append("</table>")
            in_table = False
        if line.startswith("#"):
            n = len(line) - len(line.lstrip("#"))
            out.append(f"<h{n}>{html.escape(line[n:].strip())}</h{n}>")
        elif "![" in line:
            alt = line[line.index("![") + 2:line.index("](")]
            src = line[line.index("](") + 2:line.rindex(")")]
            prefix = html.escape(line[:line.index("![")].lstrip("- "))
            out.append(f"<p>{prefix}<br><img src='{html.escape(src)}' alt='{html.escape(alt)}'></p>")
        elif line.startswith("- "):
            out.append(f"<li>{html.escape(line[2:])}</li>")
        elif line.strip():
            out.append(f"<p>{html.escape(line)}</p>")
    if in_table:
        out.append("</table>")
    return "\n".join(out) + "\n"


def write(out, summary, columns, all_results, plots, trajectories):
    md = markdown(summary, plots, trajectories)
    Path(out, "report.md").write_text(md)
    Path(out, "report.html").write_text(to_html(md))
