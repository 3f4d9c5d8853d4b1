"""A sweep's figures in the paper's layout (Gao et al.): every point's
spectrum together (Fig. 9); over a crack setting and a drive amplitude, the
matrix of spectra (Fig. 4) and, for each drive, traces and spectra of the
models side by side (Figs. 6-8); over a drive amplitude alone, the crack's
aperture, slip, forces and the spectrum for each drive (Figs. 10-11) and the
harmonics along the crack at the largest drive (Figs. 12-13)."""
import math
import os

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from report_figures import (draw_forces, draw_pair_harmonics, legend_outside, mark_harmonics,
                            pair_colors, pair_harmonics, plot_decibels, plot_spectra, save_figure,
                            sweep_fields_figure, ZOOM_PERIODS, zoom_span)
from report_files import NUMBER, TABLES
from report_geometry import pair_positions
from report_style import crack_title, distinct_colors, point_label

DRIVE_LABELS = {}  # drive value -> its words ("\u03b5 = 1e-08, A_d = 5e-07 mm")

DRIVES = ("displacement_amplitude", "velocity_amplitude", "strain")


def drive_key(sweep):
    return next((k for k in sweep.keys if k.split(".")[-1] in DRIVES), None)


def layout(sweep):
    """(drive key, [drive values ascending], [model labels in sweep order],
    {(model, drive): (label, Run)}): the points as a grid, the model being
    what the other swept keys set; None when the points are not one."""
    key = drive_key(sweep)
    if key is None or len(sweep.points) < 2:
        return None
    others = [k for k in sweep.keys if k != key]
    grid, models, drives = {}, [], set()
    for label, values, run in sweep.points:
        try:
            drive = float(values[key])
        except ValueError:
            return None
        model = point_label(others, [values[k] for k in others], run.height)
        models += [model] if model not in models else []
        drives.add(drive)
        grid[(model, drive)] = (label, run)
        DRIVE_LABELS[drive] = point_label([key], [values[key]], run.height)
    return key, sorted(drives), models, grid


def sweep_figure_tasks(sweep):
    """The keys of the paper's figures this sweep has: (key, argument)."""
    found = layout(sweep)
    if found is None:
        return []
    _, drives, models, _ = found
    if len(models) > 1:
        return [("fig04", None)] + [("fig06_08", i) for i in range(len(drives))]
    cracks = [c for c in sweep.points[0][2].crack_names()]
    return [(key, c) for c in cracks for key in ("fig10_11", "fig12_13")]


def draw_sweep_figure(sweep, key, arg):
    """The figures of one task of a sweep: their paths in the sweep folder
    (or, for the snapshots, the HTML that shows them)."""
    if key == "spectra":
        return [spectra_figure(sweep)]
    if key == "fields":  # the paper's Fig. 5 (report_figures.sweep_fields_figure)
        return [sweep_fields_figure(sweep.folder, sweep.runs())]
    draw = {"fig04": matrix_figure, "fig06_08": models_figure, "fig10_11": drives_figure,
            "fig12_13": along_crack_figure}[key]
    return [draw(sweep, arg)]


def save(sweep, fig, name):
    save_figure(fig, os.path.join(sweep.folder, "figures", name))
    return f"figures/{name}"


def first_spectrum(run):
    return next(iter(run.spectra.values()), None)


def spectra_figure(sweep):
    """Fig. 9: the first sensor's spectrum of every point, a colour each."""
    spectra = {label: first_spectrum(run) for label, _, run in sweep.points
               if first_spectrum(run) is not None}
    if not spectra:
        return None
    run = sweep.points[0][2]
    fig, ax = plt.subplots(figsize=(11, 5.5))
    plot_spectra(ax, spectra, run.fundamental, run.harmonics)
    ax.set_ylabel("|V_y| of the first sensor [m/s]")
    ax.set_title(f"{sweep.name}: spectra of every point", pad=14)
    legend_outside(ax)
    fig.subplots_adjust(left=0.08, right=0.66, top=0.9, bottom=0.1)
    return save(sweep, fig, "spectra.png")


def ratio(run):
    a = next(iter(run.amplitudes.values()), [])
    return a[1] / a[0] if len(a) > 1 and a[0] else math.nan


def expected(run, drive_key_name):
    """The paper's rule (Fig. 4): harmonics where a crack is there and the
    drive's displacement amplitude A_d is at least its aperture a."""
    if not drive_key_name.endswith("displacement_amplitude"):
        return False
    drive = run.from_case(tuple(int(p) if p.isdigit() else p for p in drive_key_name.split(".")),
                          NUMBER)
    for i, crack in enumerate(run.from_case(("geometry", "cracks"), TABLES, [])):
        aperture = run.from_case(("geometry", "cracks", i, "aperture"), NUMBER)
        if crack.get("enabled") is not False and aperture is not None and drive is not None \
                and drive >= aperture:
            return True
    return False


def matrix_figure(sweep, _):
    """Fig. 4: a spectrum in every cell of models x drives, A2/A1 printed,
    the cells where the paper expects harmonics framed (dashed)."""
    key, drives, models, grid = layout(sweep)
    fig, axes = plt.subplots(len(models), len(drives), squeeze=False, sharex=True,
                             figsize=(3.3 * len(drives) + 1.5, 2.3 * len(models) + 1))
    for r, model in enumerate(models):
        for c, drive in enumerate(drives):
            ax = axes[r, c]
            point = grid.get((model, drive))
            spectrum = point and first_spectrum(point[1])
            if not spectrum:
                ax.axis("off")
                continue
            run = point[1]
            plot_spectra(ax, {point[0]: spectrum}, run.fundamental, run.harmonics)
            ax.text(0.97, 0.95, f"A2/A1 = {ratio(run):.3g}", transform=ax.transAxes, ha="right",
                    va="top", fontsize=8, bbox={"facecolor": "white", "alpha": 0.8, "lw": 0})
            if expected(run, key):
                ax.add_patch(plt.Rectangle((-0.06, -0.12), 1.12, 1.3, transform=ax.transAxes,
                                           fill=False, linestyle="--", color="C3", linewidth=1.5,
                                           clip_on=False))
            ax.set_xlabel("f [kHz]" if r == len(models) - 1 else "")
            if r == 0:
                ax.set_title(DRIVE_LABELS[drive], fontsize=8, pad=14)
        axes[r, 0].set_ylabel(f"{model or 'model'}\n|V_y| [m/s]", fontsize=8)
    fig.suptitle(f"{sweep.name}: spectra of the sensor's v_y (dashed: harmonics expected, "
                 "A_d >= a)", fontsize=10)
    fig.subplots_adjust(left=0.08, right=0.98, top=0.88, bottom=0.08, hspace=0.45, wspace=0.3)
    return save(sweep, fig, "fig04_matrix.png")


def last_periods(run):
    """The sensor's (t, v_y) over the last ZOOM_PERIODS periods of the window."""
    if run.sensors is None or not run.sensor_names or len(run.sensors["t"]) < 2:
        return None
    t = run.sensors["t"]
    v = run.sensors[f"{run.sensor_names[0]}.vy"]
    zoom = zoom_span(run, t) or (t[0], t[-1])
    keep = (t >= zoom[0]) & (t <= zoom[1])
    return t[keep], v[keep]


def decibel_panel(ax, run, color="C0"):
    """The sensor's spectrum in dB re A1 with its noise floor, A2/A1 above."""
    spectrum = first_spectrum(run)
    if spectrum is not None and run.fundamental:
        floor = plot_decibels(ax, *spectrum, run.fundamental, run.harmonics, color)
        mark_harmonics(ax, run.fundamental, run.harmonics)
        ax.set_title(f"A2/A1 = {ratio(run):.3g}, floor {floor:.0f} dB", fontsize=8, pad=14)


def models_figure(sweep, column):
    """Figs. 6-8: for one drive, the sensor's v_y over the last periods (the
    intact model's overlaid in grey) above its spectrum in dB re A1 with the
    noise floor, a column per model."""
    _, drives, models, grid = layout(sweep)
    drive = drives[column]
    points = [grid[(m, drive)] for m in models if (m, drive) in grid]
    intact = grid.get(("intact", drive))
    reference = last_periods(intact[1]) if intact else None
    fig, axes = plt.subplots(2, len(points), squeeze=False, figsize=(3.4 * len(points) + 0.8, 6.4))
    colors = distinct_colors(len(points))
    for c, ((label, run), color) in enumerate(zip(points, colors)):
        trace = last_periods(run)
        if trace is not None:
            if reference is not None and intact[1] is not run:
                axes[0, c].plot(reference[0] * 1e3, reference[1], color="0.6", linewidth=0.9,
                                label="intact")
            axes[0, c].plot(trace[0] * 1e3, trace[1], color=color, linewidth=1)
            axes[0, c].set_xlabel("t [ms]")
            axes[0, c].grid(True, alpha=0.3)
            if reference is not None and intact[1] is not run:
                axes[0, c].legend(fontsize=7, loc="lower left")
        axes[0, c].set_title(models[c] if len(points) == len(models) else label, fontsize=9)
        decibel_panel(axes[1, c], run, color)
    axes[0, 0].set_ylabel("v_y at the sensor [m/s]")
    axes[1, 0].set_ylabel("|V_y| [dB re A1]")
    fig.suptitle(f"{sweep.name}: {DRIVE_LABELS[drive]}; the last {ZOOM_PERIODS} "
                 "periods of the window, and the spectrum", fontsize=10)
    fig.subplots_adjust(left=0.07, right=0.98, top=0.86, bottom=0.09, hspace=0.5, wspace=0.35)
    return save(sweep, fig, f"fig06_08_drive{column + 1}.png")


def drives_figure(sweep, crack):
    """Figs. 10-11: a column per drive: aperture a and slip s at every pair
    and F_N, F_T over the last periods of the window, and the spectrum."""
    _, drives, _, grid = layout(sweep)
    points = [grid[("", d)] for d in drives]
    fig, axes = plt.subplots(5, len(points), squeeze=False, figsize=(3.6 * len(points) + 0.8, 12))
    for c, (label, run) in enumerate(points):
        data = run.crack_data(crack)
        if data is None or len(data["t"]) < 2:
            continue
        t = data["t"]
        zoom = zoom_span(run, t) or (t[0], t[-1])
        keep = (t >= zoom[0]) & (t <= zoom[1])
        for row, q, what in ((0, "a", "aperture a [um]"), (1, "s", "slip s [um]")):
            columns = sorted(k for k in data if k.startswith(q) and k[1:].isdigit())
            for color, k in zip(pair_colors(len(columns)), columns):
                axes[row, c].plot(t[keep] * 1e3, data[k][keep] * 1e6, color=color, linewidth=0.7)
            axes[row, 0].set_ylabel(what)
            axes[row, c].grid(True, alpha=0.3)
        draw_forces(axes[2:4, c], run, t, data, zoom)
        axes[0, c].set_title(label, fontsize=9)
        decibel_panel(axes[4, c], run)
        for row in range(4):
            axes[row, c].set_xlabel("t [ms]", fontsize=8)
    axes[3, -1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    axes[4, 0].set_ylabel("sensor |V_y| [dB re A1]")
    fig.suptitle(f"{sweep.name}: {crack_title(crack)}, the last {ZOOM_PERIODS} periods of the "
                 "window (colours: pairs along the crack, violet to yellow)", fontsize=10)
    fig.subplots_adjust(left=0.08, right=0.85, top=0.94, bottom=0.05, hspace=0.6, wspace=0.35)
    return save(sweep, fig, f"fig10_11_{crack}.png")


def along_crack_figure(sweep, crack):
    """Figs. 12-13: at the largest drive, A_k of aperture and slip against
    the position along the crack [mm], centred on 0."""
    _, drives, _, grid = layout(sweep)
    label, run = grid[("", drives[-1])]
    data = run.crack_data(crack)
    if data is None or len(data["t"]) < 2 or not run.fundamental:
        return None
    a = sorted(k for k in data if k.startswith("a") and k[1:].isdigit())
    s = sorted(k for k in data if k.startswith("s") and k[1:].isdigit())
    xyz, source = pair_positions(run, crack, len(a))
    if xyz is None:
        return None
    fig, axes = plt.subplots(1, 2, sharey=True, figsize=(11, 4.6))
    for ax, columns, what in ((axes[0], a, "(a) aperture"), (axes[1], s, "(b) slip")):
        draw_pair_harmonics(ax, xyz[0], pair_harmonics(run, data["t"], data, columns), what)
    axes[0].set_ylabel("amplitude at k f [um]")
    legend_outside(axes[1])
    fig.suptitle(f"{sweep.name}: {crack_title(crack)}, {label} (positions: {source})",
                 fontsize=9)
    fig.subplots_adjust(left=0.08, right=0.9, top=0.86, bottom=0.13, wspace=0.08)
    return save(sweep, fig, f"fig12_13_{crack}.png")
