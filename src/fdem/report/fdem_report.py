"""fdem report: PNG figures and an index.html for an fdem output folder.

Usage: /usr/bin/python3 fdem_report.py [--jobs J] OUTDIR   (what `fdem report OUTDIR` runs)

The figures are drawn side by side by J processes (default: the cores this
process may use; report_pool.py), with a progress line on stderr.

A run folder (summary.json, sensors.csv, ...; SPEC 3.3) gets, in OUTDIR/figures:
  geometry.png             the plate, its mesh (from a VTU file of the folder), cracks,
                           monitor pairs, sensors, the driven boundary (the paper's Fig. 3)
  traces.png               v_y of every sensor against time, the analysis window shaded,
                           and the last 5 periods of the window
  spectrum.png             amplitude spectrum of every sensor's v_y (log scale), the
                           harmonics k f marked, and in dB re A1 with the noise floor;
                           read from spectrum.csv, else computed here from sensors.csv
                           over analysis.window
  crack_<C>.png            aperture and slip at the monitor pairs against time
  crack_<C>_forces.png     F_N, and F_T inside the friction bound +-mu F_N, against time
  crack_<C>_harmonics.png  harmonic amplitudes of aperture and slip against the position
                           along the crack [mm] (Figs. 12-13)
  line_<L>_bscan.png       B-scan of sensor line L: its velocity component against time
                           and the position along the line (the whole record, and the
                           last periods of the analysis window)
  line_<L>_harmonics.png   A_1..A_n of that component, and A_k/A_1, along the line; from
                           summary.json, else computed from line_<L>.csv over the window
  fields.png               v_y on the deformed mesh at up to 4 snapshots over the last
                           excitation cycle (when fields/*.vtu exist)
and OUTDIR/index.html shows them with the numbers of summary.json.

A sweep folder (sweep.csv, from `fdem sweep`) gets a run report in every point's
folder, figures/spectra.png (the first sensor's spectrum of every point together:
Fig. 9) and an index.html with the table, linked to the points' reports; with two
or more points that have snapshots, also figures/fields.png (a row per point, one
colour scale: the paper's Fig. 5); and the paper's layouts (report_paper.py):
over a drive amplitude and a crack setting, fig04_matrix.png and
fig06_08_drive<i>.png; over a drive amplitude alone with a crack,
fig10_11_<C>.png and fig12_13_<C>.png.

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
import functools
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
    read_toml,
    say_skipped,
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
    save_figure,
    snapshots,
    spectrum_figure,
    sweep_fields_figure,
    traces_figure,
    Windowed,
)
from report_geometry import geometry_figure
from report_pages import collection_page, read_sweep_csv, run_page, sweep_page
from report_paper import sweep_figure_tasks, draw_sweep_figure
from report_pool import default_jobs, run_tasks
from report_style import point_label


def fail(message):
    print(f"fdem report: {message}", file=sys.stderr)
    sys.exit(2)


class Run:
    """One run's output folder: what it holds, each file read when first
    needed. summary.json must be there; what a missing or empty optional file
    leaves out is noted in skipped. label: the point's swept values."""

    def __init__(self, folder, label=""):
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
        self.label = label
        self.title = f"{self.name}, {label}" if label else self.name
        self.window = self.from_case(("analysis", "window"), WINDOW, [-math.inf, math.inf])
        self.taper = self.from_case(("analysis", "taper"), TAPER, "rectangular")
        self.harmonics = self.from_case(("analysis", "harmonics"), WHOLE, 5)
        self.fundamental = (self.from_summary(("analysis", "fundamental"), POSITIVE)
                            or self.from_case(("analysis", "fundamental"), POSITIVE)
                            or self.from_case(("excitation", 0, "frequency"), POSITIVE))
        self.friction = self.from_case(("contact", "friction"), NUMBER)
        self.crack_pairs = self.from_case(("monitors", "crack_pairs"), COUNT)
        self.height = self.from_case(("geometry", "height"), POSITIVE)
        self.amplitudes = {  # sensor -> its A_k in summary.json (null: nan)
            s: [math.nan if a is None else a
                for a in self.from_summary(("sensors", s, "vy", "harmonics"), AMPLITUDES, [])]
            for s in self.from_summary(("sensors",), TABLE, {})}
        sensors = self.from_case(("sensors",), TABLES)
        self.case_sensors = None if sensors is None else [
            self.from_case(("sensors", i, "name"), TEXT, "") for i in range(len(sensors))]
        self.snapshots = snapshots(self)
        self._cracks = {}

    @functools.cached_property
    def sensors(self):
        if not os.path.exists(self.path("sensors.csv")):
            self.skip("sensors.csv is missing: no traces.png")
            return None
        return read_csv(self.path("sensors.csv"),
                        lambda header: sensor_columns(header, self.case_sensors))

    @property
    def sensor_names(self):
        if self.sensors is None:
            return self.case_sensors
        return [c[:-3] for c in self.sensors if c.endswith(".vy")]

    def path(self, name):
        return os.path.join(self.folder, name)

    def from_summary(self, keys, kind, default=None):
        return setting(self.path("summary.json"), self.summary, keys, kind, default)

    def from_case(self, keys, kind, default=None):
        return setting(self.path("case.resolved.toml"), self.case, keys, kind, default)

    def skip(self, message):
        note_skip(self.skipped, self.folder, message)

    def crack_names(self):
        """The cracks of the run: those of case.resolved.toml in its order,
        then those only summary.json or a crack_<C>.csv file names."""
        cracks = self.from_case(("geometry", "cracks"), TABLES, [])
        names = [self.from_case(("geometry", "cracks", i, "name"), TEXT, "")
                 for i, crack in enumerate(cracks) if crack.get("enabled") is not False]
        files = {n[6:-4] for n in list_folder(self.folder)
                 if n.startswith("crack_") and n.endswith(".csv")}
        others = sorted((set(self.from_summary(("cracks",), TABLE, {})) | files) - set(names))
        return [n for n in dict.fromkeys(names + others) if n]

    def crack_data(self, crack):
        """crack_<C>.csv's columns, or None (said) when it is missing."""
        if crack not in self._cracks:
            path = self.path(f"crack_{crack}.csv")
            if not os.path.exists(path):
                self.skip(f"crack_{crack}.csv is missing: no crack_{crack}*.png")
                self._cracks[crack] = None
            else:
                data = read_csv(path, crack_columns)
                pairs = (len(data) - 3) // 2
                if self.crack_pairs not in (None, pairs):
                    raise BadFile(path, f"{pairs} monitor pairs, case.resolved.toml has "
                                  f"monitors.crack_pairs = {self.crack_pairs}", 1)
                self._cracks[crack] = data
        return self._cracks[crack]

    @functools.cached_property
    def spectra(self):
        """Sensor name -> (f [Hz], |V_y| [m/s]) from spectrum.csv, else computed."""
        path = self.path("spectrum.csv")
        if os.path.exists(path):
            table = read_csv(path, lambda header: spectrum_columns(header, self.case_sensors))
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


RUNS = {}  # folder -> Run, in each process (forked workers start with the main one's)


def load_run(folder, label=""):
    if folder not in RUNS:
        RUNS[folder] = Run(folder, label)
    return RUNS[folder]


def run_figure_tasks(run):
    """The figure tasks of a run folder: (name for the progress line, task)."""
    keys = [("geometry", None), ("traces", None), ("spectrum", None)]
    keys += [("crack", c) for c in run.crack_names()]
    keys += [("lines", None), ("fields", None)]
    return [(f"{os.path.basename(run.folder)}/{key}" + (f" {arg}" if arg else ""),
             ("run", run.folder, key, arg)) for key, arg in keys]


def draw_run_figure(run, key, arg):
    """The figures of one task of a run: their paths in the folder."""
    if key == "geometry":
        return [geometry_figure(run)[0]]
    if key == "traces":
        return [traces_figure(run)]
    if key == "spectrum":
        return [spectrum_figure(run, run.spectra)]
    if key == "crack":
        data = run.crack_data(arg)
        return [] if data is None else crack_figures(run, arg, data)
    if key == "lines":
        return sensor_line_figures(run)
    return [fields_figure(run)]  # the velocity snapshots (report_figures.fields_figure)


def perform(task):
    """One task, in a worker: (what it drew, the notes of the folders it read)."""
    if task[0] == "run":
        _, folder, key, arg = task
        run = load_run(folder)
        drawn = draw_run_figure(run, key, arg)
    else:
        _, folder, key, arg = task
        sweep = SWEEPS[folder]
        if key == "growth":  # the harmonic growth (report_growth.py): its own HTML
            drawn = [growth_section(folder)]
        else:
            drawn = draw_sweep_figure(sweep, key, arg)
    return drawn, {f: r.skipped for f, r in RUNS.items() if r.skipped}


class Sweep:
    """A sweep folder: sweep.csv, the swept keys and the points that have a
    summary.json as (label, values by key, Run)."""

    def __init__(self, folder):
        self.folder = folder
        self.name = os.path.basename(os.path.abspath(folder))
        self.header, self.rows = read_sweep_csv(os.path.join(folder, "sweep.csv"))
        self.keys = self.header[1:self.header.index("status")]
        self.skipped = []
        self.points = []
        status = self.header.index("status")
        for row in self.rows:
            path = os.path.join(folder, row[0])
            if os.path.exists(os.path.join(path, "summary.json")):
                values = dict(zip(self.keys, row[1:status]))
                run = Run(path)  # the label needs the plate's height (strain = A_d / H)
                label = point_label(self.keys, row[1:status], run.height) or row[0]
                run.label, run.title = label, f"{run.name}, {label}"
                RUNS[path] = run
                self.points.append((label, values, run))
            elif row[status] == "complete":
                note_skip(self.skipped, folder, f"{row[0]}/summary.json is missing: "
                          f"no report of {row[0]}")

    def runs(self):
        return [(label, run) for label, _, run in self.points]


SWEEPS = {}


def sweep_tasks(sweep):
    """The sweep's own figures: the spectra of every point (Fig. 9), the
    snapshots (Fig. 5, report_figures.sweep_fields_figure), the paper's layouts."""
    keys = [("spectra", None), ("fields", None), ("growth", None)] + sweep_figure_tasks(sweep)
    return [(f"{sweep.name}/{key}" + (f" {arg}" if arg is not None else ""),
             ("sweep", sweep.folder, key, arg)) for key, arg in keys]


def kind(folder):
    if os.path.exists(os.path.join(folder, "sweep.csv")):
        return "sweep"
    if os.path.exists(os.path.join(folder, "summary.json")):
        return "run"
    return None


def plan(folder, parts):
    """The pages to write (("run"|"sweep"|"collection", ...)) and the figure
    tasks they need, in the order they are written."""
    pages, tasks = [], []

    def add_sweep(path, up):
        sweep = SWEEPS[path] = Sweep(path)
        runs = sweep.runs()
        for i, (label, run) in enumerate(runs):
            across = [(runs[j][1].folder, ("previous: " if j < i else "next: ") + runs[j][0])
                      for j in (i - 1, i + 1) if 0 <= j < len(runs)]
            run_tasks_of = run_figure_tasks(run)
            pages.append(("run", run, run_tasks_of, path, across))
            tasks.extend(run_tasks_of)
        own = sweep_tasks(sweep)
        pages.append(("sweep", sweep, own, up))
        tasks.extend(own)

    if kind(folder) == "sweep":
        add_sweep(folder, None)
    elif kind(folder) == "run":
        run = load_run(folder)
        own = run_figure_tasks(run)
        pages.append(("run", run, own, None, []))
        tasks.extend(own)
    else:
        for name in parts:
            path = os.path.join(folder, name)
            if kind(path) == "sweep":
                add_sweep(path, folder)
            else:
                run = load_run(path)
                own = run_figure_tasks(run)
                pages.append(("run", run, own, folder, []))
                tasks.extend(own)
        pages.append(("collection", folder, parts))
    return pages, tasks


def main(argv):
    args = argv[1:]
    jobs = default_jobs()
    if len(args) == 3 and args[0] == "--jobs" and args[1].isdigit() and int(args[1]) > 0:
        jobs, args = int(args[1]), args[2:]
    if len(args) != 1:
        fail("usage: fdem_report.py [--jobs J] OUTDIR")
    folder = args[0]
    parts = sorted(d for d in list_folder(folder) if kind(os.path.join(folder, d))) \
        if os.path.isdir(folder) else []
    if not kind(folder) and not parts:
        fail(f"'{folder}' holds neither summary.json (a run), sweep.csv (a sweep) "
             "nor folders of either")
    pages, tasks = plan(folder, parts)
    # The heaviest first (the sweeps' figures read every point), so that the
    # last to finish are short.
    order = sorted(range(len(tasks)), key=lambda i: tasks[i][1][0] != "sweep")
    results = run_tasks(perform, [tasks[i] for i in order], jobs)
    drawn = {}
    for i, (figures, notes) in zip(order, results):
        drawn[tasks[i][1]] = figures
        for path, messages in notes.items():
            for m in messages:
                RUNS[path].skip(m)
    for run in RUNS.values():
        say_skipped(run.folder, run.skipped)
    for page in pages:
        if page[0] == "run":
            _, run, own, up, across = page
            run_page(run, [f for _, t in own for f in drawn[t] if f], up, across)
        elif page[0] == "sweep":
            _, sweep, own, up = page
            say_skipped(sweep.folder, sweep.skipped)
            siblings = [p[1].folder for p in pages if p[0] == "sweep"]
            sweep_page(sweep, {t[2:]: drawn[t] for _, t in own}, up, siblings)
        else:
            collection_page(page[1], page[2], [p[1] for p in pages if p[0] == "sweep"])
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
