"""Plots with gnuplot (Debian's gnuplot-nox, PNG through its pngcairo or png terminal): a metric
against loss rate, one line per series with the spread over seeds as error bars (mean, min,
max), and trajectory pictures. The data go to small text files next to the PNGs, so every plot
can be redrawn by hand from plots/*.dat and plots/*.gp."""

import shutil
import subprocess
from pathlib import Path


def gnuplot():
    return shutil.which("gnuplot")


def _terminal():
    g = gnuplot()
    try:
        out = subprocess.run([g, "-e", "set terminal"], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, timeout=20).stdout
    except (OSError, subprocess.TimeoutExpired):
        out = ""
    return "pngcairo" if "pngcairo" in out else "png"


def _safe(name):
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)


def line_plot(out_dir, name, title, xlabel, ylabel, series, yrange=None):
    """series: {label: [(x, mean, lo, hi), ...]}. Writes out_dir/name.{dat,gp,png}; returns the
    PNG path, or None without gnuplot (the .dat and .gp files are written anyway)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    blocks, plots = [], []
    for k, (label, points) in enumerate(series.items()):
        rows = [f"{x:g} {m:g} {lo:g} {hi:g}" for x, m, lo, hi in sorted(points) if m is not None]
        blocks.append(f"# {label}\n" + "\n".join(rows) + "\n\n\n")  # two blank lines: a new index
        plots.append(f"'{name}.dat' index {k} using 1:2:3:4 with yerrorlines lw 2 pt 7 "
                     f"title '{label}'")
    (out_dir / f"{name}.dat").write_text("".join(blocks))
    yr = f"set yrange [{yrange[0]}:{yrange[1]}]\n" if yrange else "set yrange [0:*]\n"
    script = (f"set terminal {_terminal()} size 900,560 noenhanced\nset output '{name}.png'\n"
              f"set title '{title}'\nset xlabel '{xlabel}'\nset ylabel '{ylabel}'\n"
              "set grid\nset key outside right top\nset offsets 2, 2, 0, 0\n" + yr +
              "plot " + ", \\\n     ".join(plots) + "\n")
    (out_dir / f"{name}.gp").write_text(script)
    if not gnuplot() or not plots:
        return None
    subprocess.run([gnuplot(), f"{name}.gp"], cwd=out_dir, check=True, timeout=60)
    return out_dir / f"{name}.png"


def trajectory_plot(out_dir, name, title, runs):
    """runs: [(label, trajectory.csv path)]; the true paths, collision points marked."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    plots = []
    for k, (label, csv_path) in enumerate(runs):
        local = f"{name}_{k}.csv"
        shutil.copyfile(csv_path, out_dir / local)
        plots.append(f"'{local}' using 2:3 every ::1 with lines lw 2 title '{label}'")
        # A collision is where the cumulative count steps up.
        hits, last = [], None
        for row in Path(csv_path).read_text().splitlines()[1:]:
            f = row.split(",")
            if len(f) < 5:
                continue
            if last is not None and int(f[4]) > last:
                hits.append(f"{f[1]},{f[2]}")
            last = int(f[4])
        if hits:
            (out_dir / f"{name}_{k}_hits.csv").write_text("\n".join(hits) + "\n")
            plots.append(f"'{name}_{k}_hits.csv' using 1:2 with points pt 2 ps 2 lw 2 "
                         "lc rgb 'red' notitle")
    script = (f"set terminal {_terminal()} size 800,800 noenhanced\nset output '{name}.png'\n"
              "set datafile separator ','\nset size ratio -1\nset grid\n"
              f"set title '{title} (red x: a collision)'\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
              "set key below\nplot " + ", \\\n     ".join(plots) + "\n")
    (out_dir / f"{name}.gp").write_text(script)
    if not gnuplot() or not plots:
        return None
    subprocess.run([gnuplot(), f"{name}.gp"], cwd=out_dir, check=True, timeout=60)
    return out_dir / f"{name}.png"
