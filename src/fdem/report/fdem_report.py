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
  line_<L>_bscan.png       B-scan of sensor line L: its velocity component against time
                           and the position along the line (the whole record, and the
                           last periods of the analysis window)
  line_<L>_harmonics.png   A_1..A_n of that component, and A_k/A_1, along the line; from
                           summary.json, else computed from line_<L>.csv over the window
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

summary.json makes a folder a run folder, sweep.csv a sweep folder; every other
file is optional. A missing one, or a CSV file with a header and no rows, leaves
out what is drawn from it, and stderr and the top of index.html say what. A file
that is there must be as fdem writes it: CSV files have the header SPEC 3.3 gives
(for the sensors, monitors.crack_pairs and sensor_lines.i.points of
case.resolved.toml; line_<L>.csv: t, p000, p001, ...), every row that
header's number of fields, each a number (nan allowed, not inf), t or f
increasing; JSON, TOML and XML files parse and hold the types the report reads.

Exit status: 0, also when something was left out; 2 when OUTDIR is neither kind
of folder, when one of its files is not as fdem writes it (the message names the
file, and the line where there is one), or when numpy or matplotlib is missing;
4 when a figure or index.html cannot be written; 1 for an error in this script.
"""
import csv
import html
import io
import math
import os
import sys

try:
    import numpy  # noqa: F401 (checked here; the modules below use it)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as missing:
    print(f"fdem report: {sys.executable} cannot import {missing.name}: install Debian's "
          "python3-numpy and python3-matplotlib (apt-get install python3-numpy python3-matplotlib)",
          file=sys.stderr)
    sys.exit(2)

from report_files import (
    AMPLITUDES,
    BadFile,
    clip,
    COUNT,
    crack_columns,
    list_folder,
    note_skip,
    NUMBER,
    POSITIVE,
    read_csv,
    read_json,
    read_text,
    read_toml,
    sensor_columns,
    setting,
    spectrum_columns,
    TABLE,
    TABLES,
    TAPER,
    TEXT,
    WHOLE,
    WINDOW,
)

from report_lines import sensor_line_figures

from report_growth import growth_section

from report_figures import (
    crack_figures,
    fields_figure,
    plot_spectra,
    replacing,
    save_figure,
    snapshots,
    spectrum_figure,
    sweep_fields_figure,
    traces_figure,
    Windowed,
)



def fail(message):
    print(f"fdem report: {message}", file=sys.stderr)
    sys.exit(2)


class Run:
    """One run's output folder: what it holds, loaded once. summary.json must
    be there; what a missing or empty optional file leaves out is noted in
    skipped."""

    def __init__(self, folder):
        self.folder = folder
        self.figures = os.path.join(folder, "figures")
        self.skipped = []
        self.summary = read_json(self.path("summary.json"))
        if os.path.exists(self.path("case.resolved.toml")):
            self.case = read_toml(self.path("case.resolved.toml"))
        else:
            self.case = {}
            self.skip("case.resolved.toml is missing: drawn with the default analysis settings")
        self.name = (self.from_summary(("case",), TEXT) or self.from_case(("name",), TEXT)
                     or os.path.basename(folder))
        self.window = self.from_case(("analysis", "window"), WINDOW, [-math.inf, math.inf])
        self.taper = self.from_case(("analysis", "taper"), TAPER, "rectangular")
        self.harmonics = self.from_case(("analysis", "harmonics"), WHOLE, 5)
        self.fundamental = (self.from_summary(("analysis", "fundamental"), POSITIVE)
                            or self.from_case(("analysis", "fundamental"), POSITIVE)
                            or self.from_case(("excitation", 0, "frequency"), POSITIVE))
        self.friction = self.from_case(("contact", "friction"), NUMBER)
        self.crack_pairs = self.from_case(("monitors", "crack_pairs"), COUNT)
        self.amplitudes = {  # sensor -> its A_k in summary.json (null: nan)
            s: [math.nan if a is None else a
                for a in self.from_summary(("sensors", s, "vy", "harmonics"), AMPLITUDES, [])]
            for s in self.from_summary(("sensors",), TABLE, {})}
        sensors = self.from_case(("sensors",), TABLES)
        self.sensor_names = None if sensors is None else [
            self.from_case(("sensors", i, "name"), TEXT, "") for i in range(len(sensors))]
        if os.path.exists(self.path("sensors.csv")):
            self.sensors = read_csv(self.path("sensors.csv"),
                                    lambda header: sensor_columns(header, self.sensor_names))
            self.sensor_names = [c[:-3] for c in self.sensors if c.endswith(".vy")]
        else:
            self.sensors = None
            self.skip("sensors.csv is missing: no traces.png")
        self.snapshots = snapshots(self)

    def path(self, name):
        return os.path.join(self.folder, name)

    def from_summary(self, keys, kind, default=None):
        return setting(self.path("summary.json"), self.summary, keys, kind, default)

    def from_case(self, keys, kind, default=None):
        return setting(self.path("case.resolved.toml"), self.case, keys, kind, default)

    def skip(self, message):
        note_skip(self.skipped, self.folder, message)

    def crack_names(self):
        """The cracks the run monitors, as summary.json and case.resolved.toml name them."""
        cracks = self.from_case(("geometry", "cracks"), TABLES, [])
        names = {self.from_case(("geometry", "cracks", i, "name"), TEXT, "")
                 for i, crack in enumerate(cracks) if crack.get("enabled") is not False}
        return (names | set(self.from_summary(("cracks",), TABLE, {}))) - {""}

    def spectra(self):
        """Sensor name -> (f [Hz], |V_y| [m/s]) from spectrum.csv, else computed."""
        path = self.path("spectrum.csv")
        if os.path.exists(path):
            table = read_csv(path, lambda header: spectrum_columns(header, self.sensor_names))
            if len(table["f"]):
                return {c[:-7]: (table["f"], table[c]) for c in table if c.endswith(".vy_amp")}
            self.skip("spectrum.csv has no rows: the spectrum is computed from sensors.csv")
        if self.sensors is None:
            self.skip("spectrum.csv and sensors.csv are missing: no spectrum.png")
            return {}
        spectra = {}
        for s in self.sensor_names:
            spectrum = Windowed(self.sensors["t"], self.sensors[f"{s}.vy"], self.window,
                                self.taper).spectrum()
            if spectrum is not None:
                spectra[s] = spectrum
        return spectra

    def save(self, fig, name):
        save_figure(fig, os.path.join(self.figures, name))
        return f"figures/{name}"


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
    if isinstance(value, list):  # nested lists (per point, per pair) keep their brackets
        return ", ".join(f"[{show(v)}]" if isinstance(v, list) else show(v) for v in value)
    return str(value)


def show_cell(text):
    """A sweep.csv cell: numbers to 6 digits, words (the contact class) as they are."""
    try:
        return show(float(text))
    except ValueError:
        return text


def key_numbers(run):
    rows = list(flatten(run.summary))
    for s, h in run.amplitudes.items():
        if len(h) >= 2 and h[0]:
            rows.append((f"sensors.{s}.vy.A2/A1", h[1] / h[0]))
    return rows


def write_html(folder, title, body, skipped):
    """index.html; skipped: what the report left out, said at the top."""
    if skipped:
        body = ("<div class='skipped'><b>Missing or empty files</b><ul>"
                + "".join(f"<li>{html.escape(m)}</li>" for m in skipped) + "</ul></div>\n" + body)
    page = ("<!DOCTYPE html>\n<html><head><meta charset='utf-8'>"
            f"<title>{html.escape(title)}</title><style>"
            "body{font-family:sans-serif;margin:2em;max-width:1100px}"
            "img{max-width:100%;display:block;margin:1em 0}"
            "table{border-collapse:collapse;font-size:90%}"
            "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}"
            ".skipped{background:#fff4d6;border:1px solid #e0b84c;padding:0.3em 1em}"
            f"</style></head><body>\n<h1>{html.escape(title)}</h1>\n{body}</body></html>\n")
    # A folder name that is not UTF-8 is written escaped, not refused.
    with replacing(os.path.join(folder, "index.html")) as f:
        f.write(page.encode("utf-8", errors="backslashreplace"))


def table_html(header, rows):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>\n" for row in rows)
    return f"<table><tr>{head}</tr>\n{body}</table>\n"


def run_report(folder):
    """Figures and index.html of one run folder; returns the Run and its spectra."""
    run = Run(folder)
    spectra = run.spectra()
    figures = [traces_figure(run), spectrum_figure(run, spectra)]
    cracks = {n[6:-4] for n in list_folder(folder) if n.startswith("crack_") and n.endswith(".csv")}
    for crack in sorted(cracks | run.crack_names()):
        path = run.path(f"crack_{crack}.csv")
        if not os.path.exists(path):
            run.skip(f"crack_{crack}.csv is missing: no crack_{crack}*.png")
            continue
        data = read_csv(path, crack_columns)
        pairs = (len(data) - 3) // 2
        if run.crack_pairs not in (None, pairs):
            raise BadFile(path, f"{pairs} monitor pairs, case.resolved.toml has "
                          f"monitors.crack_pairs = {run.crack_pairs}", 1)
        figures += crack_figures(run, crack, data)
    figures += sensor_line_figures(run)
    figures.append(fields_figure(run))
    numbers = table_html(["summary.json", "value"],
                         [(html.escape(k), html.escape(show(v))) for k, v in key_numbers(run)])
    images = "".join(f"<img src='{f}' alt='{f}'>\n" for f in figures if f)
    write_html(folder, f"fdem run: {run.name}", images + "<h2>Key numbers</h2>\n" + numbers,
               run.skipped)
    return run, spectra


def read_sweep_csv(path):
    """The header and the rows of a sweep.csv, each row as long as the header
    and naming a point's folder."""
    reader = csv.reader(io.StringIO(read_text(path), newline=""), strict=True)
    try:
        header = next(reader, [])
        if (header[:1] != ["point"] or "status" not in header[:-1]
                or header[header.index("status") + 1] != "exit"):
            raise BadFile(path, "the header should be point, the swept keys, status, exit, ...", 1)
        rows = []
        for row in reader:
            if len(row) != len(header):
                raise BadFile(path, f"{len(row)} fields, the header has {len(header)}",
                              reader.line_num)
            if row[0] in ("", ".", "..") or "/" in row[0] or "\0" in row[0]:
                raise BadFile(path, f"point {clip(row[0])} is not a folder name", reader.line_num)
            rows.append(row)
    except csv.Error as e:
        raise BadFile(path, str(e), reader.line_num)
    return header, rows


def sweep_report(folder):
    header, rows = read_sweep_csv(os.path.join(folder, "sweep.csv"))
    keys = header[1:header.index("status")]
    spectra = {}
    fundamental, count = None, 5
    cells = []
    runs = []
    skipped = []
    for row in rows:
        point = row[0]
        link = html.escape(point)
        if os.path.exists(os.path.join(folder, point, "summary.json")):
            run, run_spectra = run_report(os.path.join(folder, point))
            link = f"<a href='{html.escape(point)}/index.html'>{link}</a>"
            label = ", ".join(f"{k.split('.')[-1]}={v}" for k, v in zip(keys, row[1:]) if v)
            runs.append((label or point, run))
            if run_spectra:  # the first sensor's
                spectra[label or point] = next(iter(run_spectra.values()))
                fundamental = fundamental or run.fundamental
                count = run.harmonics
        elif row[header.index("status")] == "complete":
            note_skip(skipped, folder, f"{point}/summary.json is missing: no report of {point}")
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
        save_figure(fig, os.path.join(folder, "figures", "spectra.png"))
        body += "<img src='figures/spectra.png' alt='spectra'>\n"
    body += sweep_fields_figure(folder, runs)
    body += growth_section(folder)
    body += "<h2>sweep.csv</h2>\n" + table_html(header, cells)
    write_html(folder, f"fdem sweep: {os.path.basename(os.path.abspath(folder))}", body, skipped)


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
    write_html(folder, f"fdem: {os.path.basename(os.path.abspath(folder))}", body, [])


def main(argv):
    if len(argv) != 2:
        fail("usage: fdem_report.py OUTDIR")
    folder = argv[1]
    parts = sorted(d for d in list_folder(folder) if kind(os.path.join(folder, d))) \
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
    try:
        main(sys.argv)
    except BadFile as bad:
        fail(bad)
    except OSError as e:  # reading errors are BadFile: this is a figure or index.html
        where = e.filename if e.filename is not None else "standard output"
        print(f"fdem report: cannot write {where}: {e.strerror}", file=sys.stderr)
        sys.exit(4)
    except Exception as e:
        message = f"{type(e).__name__}: {e}".replace("\n", " ")
        print(f"fdem report: internal error (a bug in fdem_report.py): {message}", file=sys.stderr)
        sys.exit(1)
