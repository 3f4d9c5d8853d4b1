"""The figures of fdem's sensor lines (line_<L>.csv, docs/case-file.md
`[[sensor_lines]]`): a B-scan, the line's velocity component against time
and the position along the line, and the harmonic amplitudes along it."""
import math
import os

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from report_files import (AMPLITUDE_ROWS, BadFile, COUNT, line_columns, list_folder, POINT,
                          POINTS, read_csv, TABLE, TABLES, TEXT)
from report_figures import Windowed, ZOOM_PERIODS, zoom_span

COMPONENTS = {"x": "v_x", "y": "v_y", "normal": "v_n"}


class SensorLine:
    """One line as the report draws it: its samples, the points' distance
    along the line [m] and its component, from summary.json, else from
    case.resolved.toml (else the point index and v_y)."""

    def __init__(self, run, name, path, data):
        self.name = name
        self.t = data["t"]
        columns = [c for c in data if c != "t"]
        self.values = np.column_stack([data[c] for c in columns])
        count = len(columns)
        entry = next((i for i, _ in enumerate(run.from_case(("sensor_lines",), TABLES, []))
                      if run.from_case(("sensor_lines", i, "name"), TEXT) == name), None)
        case = (lambda key, kind: None if entry is None else
                run.from_case(("sensor_lines", entry, key), kind))
        if case("points", COUNT) not in (None, count):
            raise BadFile(path, f"{count} points, case.resolved.toml has sensor_lines.{entry}."
                          f"points = {case('points', COUNT)}", 1)
        summary = lambda key, kind: run.from_summary(("sensor_lines", name, key), kind)
        self.component = summary("component", TEXT) or case("component", TEXT) or "y"
        points = summary("points", POINTS)
        ends = case("from", POINT), case("to", POINT)
        if points is not None and len(points) == count:
            points = np.array(points, float)
        elif None not in ends:
            points = np.outer(1 - np.linspace(0, 1, count), ends[0]) + \
                np.outer(np.linspace(0, 1, count), ends[1])
        self.along = None if points is None else np.hypot(*(points - points[0]).T)
        self.harmonics = summary("harmonics", AMPLITUDE_ROWS)
        if self.harmonics is not None and len(self.harmonics) != count:
            self.harmonics = None

    def label(self):
        """The component's name, with what n is for the normal."""
        what = COMPONENTS.get(self.component, self.component)
        return what + (" (normal to the line)" if self.component == "normal" else "")

    def positions(self):
        """(positions along the line [mm], axis label)."""
        if self.along is None:
            return np.arange(self.values.shape[1]), "point of the line"
        return self.along * 1e3, "distance along the line from its first point [mm]"


def sensor_line_figures(run):
    """The figures of every sensor line of the run: the lines of
    case.resolved.toml and summary.json, and any line_<L>.csv in the folder."""
    names = {n[5:-4] for n in list_folder(run.folder) if n.startswith("line_") and n.endswith(".csv")}
    for i, _ in enumerate(run.from_case(("sensor_lines",), TABLES, [])):
        names.add(run.from_case(("sensor_lines", i, "name"), TEXT, ""))
    names |= set(run.from_summary(("sensor_lines",), TABLE, {}))
    figures = []
    for name in sorted(names - {""}):
        path = run.path(f"line_{name}.csv")
        if not os.path.exists(path):
            run.skip(f"line_{name}.csv is missing: no line_{name}_*.png")
            continue
        data = read_csv(path, line_columns)
        if len(data["t"]) == 0:
            run.skip(f"line_{name}.csv has no rows: no line_{name}_*.png")
            continue
        line = SensorLine(run, name, path, data)
        figures += [bscan_figure(run, line), harmonics_figure(run, line)]
    return figures


def draw_bscan(ax, t, values, along, title):
    """One panel: values (rows: times, columns: points) as an image, time
    across, position up, on a colour scale symmetric about 0."""
    finite = values[np.isfinite(values)]
    limit = float(np.max(np.abs(finite))) if finite.size else 0.0
    limit = limit or 1.0
    dt = (t[-1] - t[0]) / max(len(t) - 1, 1) or 1e-9
    ds = (along[-1] - along[0]) / max(len(along) - 1, 1) or 1.0
    image = ax.imshow(values.T, origin="lower", aspect="auto", cmap="RdBu_r", vmin=-limit,
                      vmax=limit, interpolation="nearest",
                      extent=[(t[0] - dt / 2) * 1e3, (t[-1] + dt / 2) * 1e3,
                              along[0] - ds / 2, along[-1] + ds / 2])
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("t [ms]")
    return image


def bscan_figure(run, line):
    """The B-scan: the whole record, and with a fundamental the last
    periods of the analysis window, where the wave fronts are resolved."""
    along, position = line.positions()
    zoom = zoom_span(run, line.t)
    fig, axes = plt.subplots(2 if zoom else 1, 1, squeeze=False,
                             figsize=(9, 7.6 if zoom else 4.4))
    marked = any(math.isfinite(e) and line.t[0] < e < line.t[-1] for e in run.window)
    image = draw_bscan(axes[0, 0], line.t, line.values, along,
                       "whole record" + (" (dashed: the analysis window)" if marked else ""))
    fig.colorbar(image, ax=axes[0, 0], label=f"{COMPONENTS.get(line.component, '')} [m/s]")
    for edge in run.window:
        if math.isfinite(edge) and line.t[0] < edge < line.t[-1]:
            axes[0, 0].axvline(edge * 1e3, color="k", linestyle="--", linewidth=1)
    if zoom:
        keep = (line.t >= zoom[0]) & (line.t <= zoom[1])
        image = draw_bscan(axes[1, 0], line.t[keep], line.values[keep], along,
                           f"the last {ZOOM_PERIODS} periods of the analysis window")
        fig.colorbar(image, ax=axes[1, 0], label=f"{COMPONENTS.get(line.component, '')} [m/s]")
    for ax in axes[:, 0]:
        ax.set_ylabel(position, fontsize=8)
    fig.suptitle(f"{run.title}: sensor line {line.name}, B-scan of {line.label()}")
    fig.tight_layout()
    return run.save(fig, f"line_{line.name}_bscan.png")


def harmonics_figure(run, line):
    """A_1..A_n of the line's component against the position along it, and
    A_k / A_1 (k >= 2); from summary.json, else computed from the CSV file
    over the analysis window."""
    if not run.fundamental:
        return None
    along, position = line.positions()
    if line.harmonics is not None:
        amps = np.array([[math.nan if a is None else a for a in row] for row in line.harmonics],
                        float).reshape(len(along), -1)
        source = "summary.json"
    else:
        signals = [Windowed(line.t, line.values[:, i], run.window, run.taper)
                   for i in range(line.values.shape[1])]
        amps = np.array([[x.amplitude_at(k * run.fundamental) for k in
                          range(1, run.harmonics + 1)] for x in signals])
        source = f"computed from line_{line.name}.csv"
    with np.errstate(divide="ignore", invalid="ignore"):
        ratios = amps[:, 1:] / amps[:, :1]
    fig, axes = plt.subplots(1, 2 if amps.shape[1] > 1 else 1, squeeze=False, figsize=(11, 4.4))
    axes = axes[0]
    for ax, values, first in ((axes[0], amps, 1), (axes[-1], ratios, 2))[:len(axes)]:
        for k in range(values.shape[1]):
            label = f"A{k + first}" + ("/A1" if first == 2 else "")
            ax.plot(along, values[:, k], "o-", markersize=3, linewidth=0.9, label=label,
                    color=f"C{k + first - 1}")
        if np.any(values > 0):  # a log axis shows the orders the harmonics span
            ax.set_yscale("log")
        ax.set_xlabel(position, fontsize=8)
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel(f"amplitude at k f of {COMPONENTS.get(line.component, '')} [m/s]")
    axes[0].set_title("harmonic amplitudes", fontsize=10)
    if len(axes) > 1:
        axes[1].set_ylabel("ratio to A1")
        axes[1].set_title("harmonic ratios", fontsize=10)
    fig.suptitle(f"{run.title}: sensor line {line.name}, harmonics of {line.label()} "
                 f"({run.taper} window, {source})")
    fig.tight_layout()
    return run.save(fig, f"line_{line.name}_harmonics.png")
