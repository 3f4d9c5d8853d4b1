"""fdem report: PNG figures and an index.html for an fdem output folder.

Usage: /usr/bin/python3 fdem_report.py OUTDIR      (what `fdem report OUTDIR` runs)

A run folder (summary.json, sensors.csv, ...; SPEC 3.3) gets, in OUTDIR/figures:
  traces.png               v_y of every sensor against time, the analysis window shaded
  spectrum.png             amplitude spectrum of every sensor's v_y (log scale), the
                           harmonics k f marked; read from spectrum.csv, else computed
                           here from sensors.csv over analysis.window
  crack_<C>.png            aperture and slip at the monitor pairs against time
  crack_<C>_forces.png     F_N, F_T and mu F_N against time
  crack_<C>_harmonics.png  harmonic amplitudes of aperture and slip against the pair
  fields.png               v_y on the deformed mesh at up to 4 snapshots over the last
                           excitation cycle (when fields/*.vtu exist)
and OUTDIR/index.html shows them with the numbers of summary.json.

A sweep folder (sweep.csv, from `fdem sweep`) gets a run report in every point's
folder, figures/spectra.png (the first sensor's spectrum of every point together)
and an index.html with the table, linked to the points' reports; with two or
more points that have snapshots, also figures/fields.png (a row per point, one
colour scale: the paper's Fig. 5).

A folder of such folders (what `make run` writes: one sweep per figure) gets a
report in each and an index.html linking them with their spectra.

Exit status: 0; 2 when OUTDIR is neither kind of folder, or numpy or matplotlib
is missing.
"""
import csv
import html
import json
import math
import os
import sys
import tomllib
import warnings
import xml.etree.ElementTree as ElementTree

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as missing:
    print(f"fdem report: {sys.executable} cannot import {missing.name}: install Debian's "
          "python3-numpy and python3-matplotlib (apt-get install python3-numpy python3-matplotlib)",
          file=sys.stderr)
    sys.exit(2)

DPI = 110
MICRO = 1e6  # m -> um


def fail(message):
    print(f"fdem report: {message}", file=sys.stderr)
    sys.exit(2)


def read_csv(path):
    """The columns of a numeric CSV file by header name (empty when it has no rows)."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # loadtxt warns on a file with no rows
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return {name: data[:, i] for i, name in enumerate(header)}


class Windowed:
    """The samples of x with window[0] <= t < window[1] (to 1e-9 dt, as fdem
    takes them), times the taper: "rectangular", or "hann" (periodic)."""

    def __init__(self, t, x, window, taper):
        self.dt = t[1] - t[0] if len(t) > 1 else math.nan
        tolerance = 1e-9 * self.dt
        x = x[(t >= window[0] - tolerance) & (t < window[1] - tolerance)]
        n = len(x)
        w = 0.5 * (1 - np.cos(2 * np.pi * np.arange(n) / n)) if taper == "hann" else np.ones(n)
        self.tapered, self.weight = x * w, w.sum()

    def spectrum(self):
        """(f [Hz], single-sided amplitude in the units of x), or None below 4 samples."""
        n = len(self.tapered)
        if n < 4:
            return None
        amp = 2 * np.abs(np.fft.rfft(self.tapered)) / self.weight
        amp[0] /= 2
        if n % 2 == 0:
            amp[-1] /= 2
        return np.fft.rfftfreq(n, self.dt), amp

    def amplitude_at(self, f):
        """The amplitude at f > 0 (on a bin or between bins), nan beyond Nyquist
        or below 4 samples."""
        if len(self.tapered) < 4 or f > 0.5 / self.dt:
            return math.nan
        phase = np.exp(-2j * np.pi * f * self.dt * np.arange(len(self.tapered)))
        return 2 * abs(np.sum(self.tapered * phase)) / self.weight


class Run:
    """One run's output folder: what it holds, loaded once."""

    def __init__(self, folder):
        self.folder = folder
        self.figures = os.path.join(folder, "figures")
        self.summary = self._json("summary.json")
        self.case = self._toml("case.resolved.toml")
        self.name = self.summary.get("case", self.case.get("name", os.path.basename(folder)))
        analysis = self.case.get("analysis", {})
        self.window = analysis.get("window", [-math.inf, math.inf])
        self.taper = analysis.get("taper", "rectangular")
        self.harmonics = analysis.get("harmonics", 5)
        excitation = self.case.get("excitation", [])
        self.fundamental = (self.summary.get("analysis", {}).get("fundamental")
                            or analysis.get("fundamental")
                            or (excitation[0].get("frequency") if excitation else None))
        path = os.path.join(folder, "sensors.csv")
        self.sensors = read_csv(path) if os.path.exists(path) else {}
        self.sensor_names = [c[:-3] for c in self.sensors if c.endswith(".vy")]

    def _json(self, name):
        path = os.path.join(self.folder, name)
        if not os.path.exists(path):
            return {}
        with open(path) as f:
            return json.load(f)

    def _toml(self, name):
        path = os.path.join(self.folder, name)
        if not os.path.exists(path):
            return {}
        with open(path, "rb") as f:
            return tomllib.load(f)

    def spectra(self):
        """Sensor name -> (f [Hz], |V_y| [m/s]) from spectrum.csv, else computed."""
        path = os.path.join(self.folder, "spectrum.csv")
        if os.path.exists(path):
            table = read_csv(path)
            return {s: (table["f"], table[f"{s}.vy_amp"])
                    for s in self.sensor_names if f"{s}.vy_amp" in table}
        spectra = {}
        for s in self.sensor_names:
            spectrum = Windowed(self.sensors["t"], self.sensors[f"{s}.vy"], self.window,
                                self.taper).spectrum()
            if spectrum is not None:
                spectra[s] = spectrum
        return spectra

    def save(self, fig, name):
        os.makedirs(self.figures, exist_ok=True)
        fig.savefig(os.path.join(self.figures, name), dpi=DPI)
        plt.close(fig)
        return f"figures/{name}"


def shade_window(ax, run):
    if all(math.isfinite(t) for t in run.window):
        ax.axvspan(run.window[0] * 1e3, run.window[1] * 1e3, color="0.9", label="analysis window")


def mark_harmonics(ax, fundamental, count):
    """Dotted lines at k f for k = 1..count, labelled on top; x in kHz."""
    for k in range(1, count + 1):
        ax.axvline(k * fundamental / 1e3, color="0.6", linestyle=":", linewidth=1)
        ax.text(k * fundamental / 1e3, 1.0, f"{k}f", transform=ax.get_xaxis_transform(),
                ha="center", va="bottom", fontsize=8, color="0.4")


def plot_spectra(ax, spectra, fundamental, count):
    """Spectra on a log amplitude axis, labels -> (f, amp); harmonics marked."""
    f_max = (count + 1) * fundamental if fundamental else math.inf
    shown = []
    for label, (f, amp) in spectra.items():
        ax.semilogy(f / 1e3, amp, linewidth=1, label=label)
        shown.append(amp[(f <= f_max) & (amp > 0)])
    if fundamental:
        mark_harmonics(ax, fundamental, count)
        ax.set_xlim(0, f_max / 1e3)
    shown = np.concatenate(shown)
    if shown.size:  # fit the amplitudes shown, down to 1e-12 of the largest
        top = float(shown.max())
        ax.set_ylim(max(float(shown.min()) / 2, top * 1e-12), top * 3)
    ax.set_xlabel("f [kHz]")
    ax.grid(True, which="major", alpha=0.3)


def traces_figure(run):
    names = run.sensor_names
    if not names or len(run.sensors["t"]) == 0:
        return None
    fig, axes = plt.subplots(len(names), 1, sharex=True, squeeze=False,
                             figsize=(8, 1.2 + 2.2 * len(names)))
    t = run.sensors["t"] * 1e3
    for ax, s in zip(axes[:, 0], names):
        shade_window(ax, run)
        ax.plot(t, run.sensors[f"{s}.vy"], linewidth=0.8, color="C0")
        ax.set_ylabel(f"{s}: v_y [m/s]")
        ax.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("t [ms]")
    axes[0, 0].set_title(f"{run.name}: sensor velocity v_y")
    fig.tight_layout()
    return run.save(fig, "traces.png")


def spectrum_figure(run, spectra):
    if not spectra:
        return None
    fig, ax = plt.subplots(figsize=(8, 4.5))
    plot_spectra(ax, spectra, run.fundamental, run.harmonics)
    for i, s in enumerate(spectra):
        harmonics = run.summary.get("sensors", {}).get(s, {}).get("vy", {}).get("harmonics")
        if harmonics and run.fundamental:
            k = np.arange(1, len(harmonics) + 1)
            ax.plot(k * run.fundamental / 1e3, harmonics, "o", markerfacecolor="none",
                    color=f"C{i}", label=f"{s}: A_k (summary.json)")
    ax.set_ylabel("|V_y| [m/s]")
    ax.set_title(f"{run.name}: amplitude spectrum of v_y ({run.taper} window)", pad=14)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return run.save(fig, "spectrum.png")


def pair_colors(count):
    return plt.cm.viridis(np.linspace(0, 1, max(count, 1)))


def pair_colorbar(fig, axes, count):
    mappable = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(1, max(count, 2)))
    fig.colorbar(mappable, ax=axes, label="monitor pair (along the crack)")


def crack_figures(run, crack, data):
    """Aperture/slip traces, forces and (with a fundamental) harmonics of one crack."""
    a = sorted(c for c in data if c.startswith("a") and c[1:].isdigit())
    s = sorted(c for c in data if c.startswith("s") and c[1:].isdigit())
    t = data["t"]
    if len(t) == 0:
        return []
    figures = []
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(9, 6.5))
    for ax, columns, what in ((axes[0], a, "aperture a"), (axes[1], s, "slip s")):
        for color, c in zip(pair_colors(len(columns)), columns):
            ax.plot(t * 1e3, data[c] * MICRO, linewidth=0.7, color=color)
        shade_window(ax, run)
        ax.set_ylabel(f"{what} [um]")
        ax.grid(True, alpha=0.3)
    axes[1].set_xlabel("t [ms]")
    axes[0].set_title(f"{run.name}: crack {crack}, {len(a)} monitor pairs")
    pair_colorbar(fig, axes, len(a))
    figures.append(run.save(fig, f"crack_{crack}.png"))

    fig, ax = plt.subplots(figsize=(9, 4))
    mu = run.case.get("contact", {}).get("friction")
    if mu is not None:
        ax.plot(t * 1e3, mu * data["FN"], color="0.6", linestyle="--", linewidth=1.5,
                label=f"mu F_N (mu = {mu:g})")
    ax.plot(t * 1e3, data["FN"], linewidth=0.8, label="F_N")
    ax.plot(t * 1e3, data["FT"], linewidth=0.8, label="F_T")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("contact force [N/m]")
    ax.set_title(f"{run.name}: crack {crack}, normal and tangential contact force")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    figures.append(run.save(fig, f"crack_{crack}_forces.png"))

    if run.fundamental:
        fig, axes = plt.subplots(1, 2, sharey=True, figsize=(10, 4.2))
        for ax, columns, what in ((axes[0], a, "aperture"), (axes[1], s, "slip")):
            signals = [Windowed(t, data[c], run.window, run.taper) for c in columns]
            pairs = np.arange(1, len(columns) + 1)
            for k in range(1, run.harmonics + 1):
                amps = [x.amplitude_at(k * run.fundamental) * MICRO for x in signals]
                ax.semilogy(pairs, amps, "o-", markersize=3, linewidth=0.8, label=f"A{k}")
            ax.set_xlabel("monitor pair (along the crack)")
            ax.set_title(f"{what} harmonics")
            ax.grid(True, alpha=0.3)
        axes[0].set_ylabel("amplitude at k f [um]")
        axes[1].legend(fontsize=8)
        fig.suptitle(f"{run.name}: crack {crack}")
        fig.tight_layout()
        figures.append(run.save(fig, f"crack_{crack}_harmonics.png"))
    return figures


def read_vtu(path):
    """Points (x, y) [m], triangles and velocity (vx, vy) [m/s] of an ASCII VTU file."""
    piece = ElementTree.parse(path).getroot().find("UnstructuredGrid/Piece")
    points = np.array(piece.find("Points/DataArray").text.split(), float).reshape(-1, 3)
    cells = np.array(piece.find("Cells/DataArray[@Name='connectivity']").text.split(), int)
    velocity = piece.find("PointData/DataArray[@Name='velocity']")
    v = np.array(velocity.text.split(), float).reshape(-1, int(velocity.get("NumberOfComponents")))
    return points[:, :2], cells.reshape(-1, 3), v[:, :2]


def snapshots(run):
    """(time or None, vtu path) of the snapshots to show: up to 4, evenly over
    the last excitation period when the series spans one."""
    pvd = os.path.join(run.folder, "fields.pvd")
    if os.path.exists(pvd):
        series = [(float(d.get("timestep")), os.path.join(run.folder, d.get("file")))
                  for d in ElementTree.parse(pvd).getroot().iter("DataSet")]
    else:
        folder = os.path.join(run.folder, "fields")
        series = [(None, os.path.join(folder, f)) for f in
                  sorted(os.listdir(folder)) if f.endswith(".vtu")] if os.path.isdir(folder) else []
    series = [x for x in series if os.path.exists(x[1])]
    if run.fundamental and series and series[-1][0] is not None:
        start = series[-1][0] - 1 / run.fundamental
        series = [x for x in series if x[0] > start] or series
    if len(series) > 4:
        series = [series[i] for i in np.linspace(0, len(series) - 1, 4).round().astype(int)]
    return series


def plot_fields_row(axes, shots, meshes, limit):
    """One row of v_y snapshots on the deformed mesh; returns the last image."""
    for ax, (t, _), (xy, cells, v) in zip(axes, shots, meshes):
        image = ax.tripcolor(xy[:, 0] * 1e3, xy[:, 1] * 1e3, cells, v[:, 1], shading="gouraud",
                             cmap="RdBu_r", vmin=-limit, vmax=limit)
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]")
        ax.set_title(f"t = {t * 1e3:.4g} ms" if t is not None else "", fontsize=9)
    axes[0].set_ylabel("y [mm]")
    return image


def fields_figure(run):
    shots = snapshots(run)
    if not shots:
        return None
    meshes = [read_vtu(path) for _, path in shots]
    limit = max(float(np.max(np.abs(v[:, 1]))) for _, _, v in meshes) or 1.0
    fig, axes = plt.subplots(1, len(shots), squeeze=False, figsize=(2.6 * len(shots) + 1.2, 5))
    image = plot_fields_row(axes[0], shots, meshes, limit)
    fig.colorbar(image, ax=axes[0].tolist(), label="v_y [m/s]")
    fig.suptitle(f"{run.name}: velocity field v_y")
    return run.save(fig, "fields.png")


def sweep_fields_figure(folder, runs):
    """The paper's Fig. 5: one row of snapshots per point that has them, on
    one colour scale, so the intact plate and the cracked one compare."""
    rows = [(label, snapshots(run)) for label, run in runs]
    rows = [(label, shots) for label, shots in rows if shots]
    if len(rows) < 2:
        return ""
    meshes = [[read_vtu(path) for _, path in shots] for _, shots in rows]
    limit = max(float(np.max(np.abs(v[:, 1]))) for row in meshes for _, _, v in row) or 1.0
    columns = max(len(shots) for _, shots in rows)
    fig, axes = plt.subplots(len(rows), columns, squeeze=False,
                             figsize=(2.6 * columns + 1.2, 4.6 * len(rows)))
    for r, ((label, shots), row) in enumerate(zip(rows, meshes)):
        image = plot_fields_row(axes[r], shots, row, limit)
        axes[r, 0].set_ylabel(f"{label}\ny [mm]", fontsize=8)
        for ax in axes[r, len(shots):]:
            ax.axis("off")
    fig.colorbar(image, ax=axes.ravel().tolist(), label="v_y [m/s]")
    fig.suptitle("velocity field v_y over the last cycle")
    os.makedirs(os.path.join(folder, "figures"), exist_ok=True)
    fig.savefig(os.path.join(folder, "figures", "fields.png"), dpi=DPI)
    plt.close(fig)
    return "<img src='figures/fields.png' alt='velocity snapshots'>\n"


def flatten(value, prefix=""):
    """summary.json as (dotted key, value) rows."""
    if isinstance(value, dict):
        for k, v in value.items():
            yield from flatten(v, f"{prefix}.{k}" if prefix else k)
    else:
        yield prefix, value


def show(value):
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return ", ".join(show(v) for v in value)
    return str(value)


def show_cell(text):
    """A sweep.csv cell: numbers to 6 digits, words (the contact class) as they are."""
    try:
        return show(float(text))
    except ValueError:
        return text


def key_numbers(run):
    rows = list(flatten(run.summary))
    for s, v in run.summary.get("sensors", {}).items():
        h = v.get("vy", {}).get("harmonics")
        if h and len(h) >= 2 and h[0]:
            rows.append((f"sensors.{s}.vy.A2/A1", h[1] / h[0]))
    return rows


def write_html(folder, title, body):
    page = ("<!DOCTYPE html>\n<html><head><meta charset='utf-8'>"
            f"<title>{html.escape(title)}</title><style>"
            "body{font-family:sans-serif;margin:2em;max-width:1100px}"
            "img{max-width:100%;display:block;margin:1em 0}"
            "table{border-collapse:collapse;font-size:90%}"
            "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}"
            f"</style></head><body>\n<h1>{html.escape(title)}</h1>\n{body}</body></html>\n")
    with open(os.path.join(folder, "index.html"), "w") as f:
        f.write(page)


def table_html(header, rows):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>\n" for row in rows)
    return f"<table><tr>{head}</tr>\n{body}</table>\n"


def run_report(folder):
    """Figures and index.html of one run folder; returns the Run and its spectra."""
    run = Run(folder)
    spectra = run.spectra()
    figures = [traces_figure(run), spectrum_figure(run, spectra)]
    for name in sorted(os.listdir(folder)):
        if name.startswith("crack_") and name.endswith(".csv"):
            figures += crack_figures(run, name[6:-4], read_csv(os.path.join(folder, name)))
    figures.append(fields_figure(run))
    numbers = table_html(["summary.json", "value"],
                         [(html.escape(k), html.escape(show(v))) for k, v in key_numbers(run)])
    images = "".join(f"<img src='{f}' alt='{f}'>\n" for f in figures if f)
    write_html(folder, f"fdem run: {run.name}", images + "<h2>Key numbers</h2>\n" + numbers)
    return run, spectra


def sweep_report(folder):
    with open(os.path.join(folder, "sweep.csv"), newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = list(reader)
    keys = header[1:header.index("status")]
    spectra = {}
    fundamental, count = None, 5
    cells = []
    runs = []
    for row in rows:
        point = row[0]
        link = html.escape(point)
        if os.path.exists(os.path.join(folder, point, "summary.json")):
            run, run_spectra = run_report(os.path.join(folder, point))
            link = f"<a href='{html.escape(point)}/index.html'>{link}</a>"
            label = ", ".join(f"{k.split('.')[-1]}={v}" for k, v in zip(keys, row[1:]) if v)
            runs.append((label or point, run))
            if run.sensor_names and run.sensor_names[0] in run_spectra:
                spectra[label or point] = run_spectra[run.sensor_names[0]]
                fundamental = fundamental or run.fundamental
                count = run.harmonics
        measured = header.index("exit") + 1
        cells.append([link] + [html.escape(c) for c in row[1:measured]] +
                     [html.escape(show_cell(c)) for c in row[measured:]])
    body = ""
    if spectra:
        fig, ax = plt.subplots(figsize=(9, 5.5))
        plot_spectra(ax, spectra, fundamental, count)
        ax.set_ylabel("|V_y| of the first sensor [m/s]")
        ax.set_title(f"{os.path.basename(os.path.abspath(folder))}: spectra of every point", pad=14)
        ax.legend(fontsize=7)
        fig.tight_layout()
        os.makedirs(os.path.join(folder, "figures"), exist_ok=True)
        fig.savefig(os.path.join(folder, "figures", "spectra.png"), dpi=DPI)
        plt.close(fig)
        body += "<img src='figures/spectra.png' alt='spectra'>\n"
    body += sweep_fields_figure(folder, runs)
    body += "<h2>sweep.csv</h2>\n" + table_html(header, cells)
    write_html(folder, f"fdem sweep: {os.path.basename(os.path.abspath(folder))}", body)


def kind(folder):
    if os.path.exists(os.path.join(folder, "sweep.csv")):
        return "sweep"
    if os.path.exists(os.path.join(folder, "summary.json")):
        return "run"
    return None


def collection_report(folder, parts):
    body = ""
    for name in parts:
        path = os.path.join(folder, name)
        if kind(path) == "sweep":
            sweep_report(path)
            images = ["figures/spectra.png", "figures/fields.png"]
        else:
            run_report(path)
            images = ["figures/spectrum.png"]
        body += f"<h2><a href='{html.escape(name)}/index.html'>{html.escape(name)}</a></h2>\n"
        for image in images:
            if os.path.exists(os.path.join(path, image)):
                src = html.escape(f"{name}/{image}")
                body += f"<a href='{html.escape(name)}/index.html'><img src='{src}' alt='{src}'></a>\n"
    write_html(folder, f"fdem: {os.path.basename(os.path.abspath(folder))}", body)


def main(argv):
    if len(argv) != 2:
        fail("usage: fdem_report.py OUTDIR")
    folder = argv[1]
    parts = sorted(d for d in os.listdir(folder) if kind(os.path.join(folder, d))) \
        if os.path.isdir(folder) else []
    if kind(folder) == "sweep":
        sweep_report(folder)
    elif kind(folder) == "run":
        run_report(folder)
    elif parts:
        collection_report(folder, parts)
    else:
        fail(f"'{folder}' holds neither summary.json (a run), sweep.csv (a sweep) "
             "nor folders of either")
    print(f"fdem report: wrote {os.path.join(folder, 'index.html')}")


if __name__ == "__main__":
    main(sys.argv)
