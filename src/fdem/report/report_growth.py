"""The harmonic growth of a sweep over a drive amplitude (fdem sweep's
growth.csv and sweep.json, docs/sweep-and-report.md): A_k against A_1 on
log-log axes, one panel per group of points that differ only in the drive,
with the fitted slopes and the slope-k lines of classical nonlinearity."""
import csv
import html
import io
import math
import os

import matplotlib.pyplot as plt

from report_files import BadFile, read_json, read_text
from report_figures import save_figure
from report_style import point_label

PANEL = (6.6, 3.8)  # inches: one panel and its legend beside it
COLUMNS = 2  # panels side by side


def read_growth_csv(path):
    """The header and the rows of growth.csv, each row a dict of its cells."""
    reader = csv.reader(io.StringIO(read_text(path), newline=""), strict=True)
    try:
        header = next(reader, [])
        if header[:1] != ["point"]:
            raise BadFile(path, "the header should be point, the swept keys, <S>.vy.A1, ...", 1)
        rows = {}
        for row in reader:
            if len(row) != len(header):
                raise BadFile(path, f"{len(row)} fields, the header has {len(header)}",
                              reader.line_num)
            rows[row[0]] = dict(zip(header, row))
    except csv.Error as e:
        raise BadFile(path, str(e), reader.line_num)
    return header, rows


def amplitude(path, row, column):
    """The number in `column` of `row`, nan when the cell is empty (a point
    without harmonics)."""
    text = row.get(column, "")
    if text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise BadFile(path, f"{column} of {row['point']}: {text!r} is not a number")


def group_title(group):
    """The values that the group's points set besides the drive (a list's
    point may leave a key to the base case), or "all points"."""
    fixed = group.get("fixed") or {}
    return point_label(list(fixed), list(fixed.values())) or "all points"


def slope_text(fit, against):
    """"1.00 [0.98, 1.02]", the slope and its 95% interval, or "n/a"."""
    slope, ci = fit.get(f"slope_vs_{against}"), fit.get(f"ci95_vs_{against}")
    if not isinstance(slope, (int, float)):
        return "n/a"
    if isinstance(ci, list) and len(ci) == 2 and all(isinstance(c, (int, float)) for c in ci):
        return f"{slope:.3f} [{ci[0]:.3f}, {ci[1]:.3f}]"
    return f"{slope:.3f}"


def growth_panel(ax, path, rows, group, sensor, fits):
    """A_k (k >= 2) of `sensor` against its A_1 at the group's points, each
    with its fitted slope, and a dashed line of slope k through its first
    point (classical nonlinearity: A_k proportional to A_1^k)."""
    colors = plt.get_cmap("tab10")
    a1_column = f"{sensor}.vy.A1"
    points = [p for p in group.get("points", []) if p in rows]
    drawn = False
    measured = []  # the amplitudes drawn, which set the y range
    for k in range(2, len(fits) + 1):
        pairs = sorted((amplitude(path, rows[p], a1_column),
                        amplitude(path, rows[p], f"{sensor}.vy.A{k}")) for p in points)
        pairs = [(x, y) for x, y in pairs if x > 0 and y > 0]  # nan compares False
        if not pairs:
            continue
        color = colors((k - 2) % 10)
        fit = fits.get(f"A{k}", {})
        x, y = zip(*pairs)
        measured += y
        ax.plot(x, y, "o-", color=color, label=f"A{k}: slope {slope_text(fit, 'A1')}")
        if len(pairs) > 1:
            ax.plot([x[0], x[-1]], [y[0], y[0] * (x[-1] / x[0]) ** k], "--", color=color,
                    lw=1, label=f"slope {k} (classical)")
        drawn = True
    ax.set_xscale("log")
    ax.set_yscale("log")
    if measured:  # a decade beyond the data: the slope-k lines leave it, not stretch it
        ax.set_ylim(min(measured) / 10, max(measured) * 10)
    ax.set_xlabel(f"A1 of {sensor}.vy [m/s]")
    ax.set_ylabel(f"Ak of {sensor}.vy [m/s]")
    ax.set_title(group_title(group), fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    if drawn:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    return drawn


def slope_table(growth):
    """The fitted slopes as an HTML table: group, sensor, k, slope against
    A_1 and against the drive, with their 95% intervals, and the points."""
    cells = []
    for group in growth.get("groups", []):
        for sensor, values in (group.get("sensors") or {}).items():
            for name, fit in ((values or {}).get("vy") or {}).items():
                cells.append([group_title(group), sensor, name, slope_text(fit, "A1"),
                              slope_text(fit, "drive"), str(fit.get("points", ""))])
    header = ["group", "sensor", "A_k", "slope vs A1 [95% CI]",
              f"slope vs {growth.get('drive', 'drive')} [95% CI]", "points"]
    rows = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>\n"
                   for row in cells)
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    return f"<table>\n<tr>{head}</tr>\n{rows}</table>\n"


def growth_section(folder):
    """figures/growth_<S>.png for each sensor of a sweep over a drive
    amplitude and the HTML that shows them with the slopes' table; "" when
    the sweep wrote no growth.csv and sweep.json (it sweeps no drive)."""
    csv_path, json_path = (os.path.join(folder, n) for n in ("growth.csv", "sweep.json"))
    if not (os.path.exists(csv_path) and os.path.exists(json_path)):
        return ""
    growth = read_json(json_path).get("growth")
    if not isinstance(growth, dict) or not isinstance(growth.get("groups"), list):
        raise BadFile(json_path, "growth.groups should be a list of groups of points")
    header, rows = read_growth_csv(csv_path)
    sensors = list(dict.fromkeys(c.split(".vy.A")[0] for c in header if ".vy.A" in c))
    body = "<h2>Harmonic growth</h2>\n"
    groups = growth["groups"]
    columns = max(min(len(groups), COLUMNS), 1)
    rows_of_panels = max(math.ceil(len(groups) / columns), 1)
    for sensor in sensors:
        fig, axes = plt.subplots(rows_of_panels, columns, squeeze=False,
                                 figsize=(PANEL[0] * columns, PANEL[1] * rows_of_panels))
        for ax in axes.flat[len(groups):]:
            ax.set_visible(False)
        drawn = False
        for ax, group in zip(axes.flat, groups):
            fits = ((group.get("sensors") or {}).get(sensor) or {}).get("vy") or {}
            drawn |= growth_panel(ax, csv_path, rows, group, sensor, fits)
        # Two lines: a one-panel figure is narrower than the title on one.
        fig.suptitle(f"{os.path.basename(os.path.abspath(folder))}: harmonics of {sensor}.vy "
                     f"against A1\nas {growth.get('drive', 'the drive')} varies", fontsize=10)
        fig.tight_layout()
        name = f"growth_{sensor}.png"
        if drawn:
            save_figure(fig, os.path.join(folder, "figures", name))
            body += f"<img src='figures/{html.escape(name)}' alt='harmonic growth of " \
                    f"{html.escape(sensor)}'>\n"
        else:
            plt.close(fig)
    return body + slope_table(growth)
