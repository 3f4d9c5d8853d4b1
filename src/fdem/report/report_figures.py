"""The figures of fdem report (matplotlib, PNG), and the writing of every
file it makes: through a temporary file renamed over its name."""
import contextlib
import math
import os

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from report_fields import draw_geometry, frame_title, model_geometry, quarter_frames
from report_files import NUMBER, list_folder, pvd_series, read_vtu
from report_geometry import pair_positions
from report_style import crack_title, decibels, distinct_colors, noise_floor

DPI = 110
MICRO = 1e6  # m -> um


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


@contextlib.contextmanager
def replacing(path):
    """A binary file to write that replaces `path` once whole: written to
    path + ".tmp" (a link or a hard link planted there is removed, never
    written through: O_EXCL | O_NOFOLLOW), then renamed over `path`, which
    replaces a link there instead of following it (docs/output-folders.md)."""
    tmp = path + ".tmp"
    try:
        os.unlink(tmp)
    except FileNotFoundError:
        pass
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC, 0o644)
    with os.fdopen(fd, "wb") as f:
        yield f
    os.replace(tmp, path)


def save_figure(fig, path):
    """`fig` as a PNG at `path` (its folder made if missing), then closed."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with replacing(path) as f:
        fig.savefig(f, dpi=DPI, format="png")
    plt.close(fig)


ZOOM_PERIODS = 5  # the zoomed panels: the last periods of the analysis window


def zoom_span(run, t):
    """(t0, t1) [s] of the last ZOOM_PERIODS periods of the analysis window
    (of the record where the window is not finite), or None when the record
    is not much longer than that."""
    if not run.fundamental or len(t) < 2:
        return None
    end = min(run.window[1], t[-1]) if math.isfinite(run.window[1]) else t[-1]
    start = end - ZOOM_PERIODS / run.fundamental
    return (start, end) if start > t[0] + (t[-1] - t[0]) / 4 else None


def margins(fig, left=0.9, right=0.25, top=0.75, bottom=0.55, hspace=0.35, wspace=0.3):
    """Fixed margins [inch] around the axes: tight_layout measures every tick
    label first, a quarter of a figure's time."""
    w, h = fig.get_size_inches()
    fig.subplots_adjust(left=left / w, right=1 - right / w, top=1 - top / h, bottom=bottom / h,
                        hspace=hspace, wspace=wspace)


def shade_window(ax, run):
    if all(math.isfinite(t) for t in run.window):
        ax.axvspan(run.window[0] * 1e3, run.window[1] * 1e3, color="0.9", label="analysis window")


def mark_harmonics(ax, fundamental, count):
    """Dotted lines at k f for k = 1..count, labelled on top; x in kHz."""
    for k in range(1, count + 1):
        ax.axvline(k * fundamental / 1e3, color="0.6", linestyle=":", linewidth=1)
        ax.text(k * fundamental / 1e3, 1.0, f"{k}f", transform=ax.get_xaxis_transform(),
                ha="center", va="bottom", fontsize=8, color="0.4")


def legend_outside(ax, **options):
    """The legend to the right of the axes, off the data."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0, fontsize=7,
              **options)


def plot_spectra(ax, spectra, fundamental, count):
    """Spectra on a log amplitude axis, labels -> (f, amp), each in its own
    colour; harmonics marked."""
    f_max = (count + 1) * fundamental if fundamental else math.inf
    shown = []
    for color, (label, (f, amp)) in zip(distinct_colors(len(spectra)), spectra.items()):
        ax.semilogy(f / 1e3, amp, linewidth=1, label=label, color=color)
        shown.append(amp[(f <= f_max) & (amp > 0)])
    if fundamental:
        mark_harmonics(ax, fundamental, count)
        ax.set_xlim(0, f_max / 1e3)
    shown = np.concatenate(shown) if shown else np.array([])
    if shown.size:  # fit the amplitudes shown, down to 1e-12 of the largest
        top = float(shown.max())
        ax.set_ylim(max(float(shown.min()) / 2, top * 1e-12), top * 3)
    ax.set_xlabel("f [kHz]")
    ax.grid(True, which="major", alpha=0.3)


def first_harmonic(f, amp, fundamental):
    """A1: the largest amplitude within 2 bins of the fundamental."""
    df = f[1] - f[0] if len(f) > 1 else math.inf
    near = np.abs(f - fundamental) <= 2 * df
    return float(np.max(amp[near])) if near.any() else math.nan


def plot_decibels(ax, f, amp, fundamental, count, color="C0", label=None):
    """One spectrum in dB relative to its A1, with its noise floor (the
    median away from the harmonics, report_style.noise_floor) dashed;
    returns the floor [dB re A1]."""
    a1 = first_harmonic(f, amp, fundamental)
    floor = decibels(noise_floor(f, amp, fundamental, count), a1)
    keep = f <= (count + 1) * fundamental
    ax.plot(f[keep] / 1e3, decibels(amp[keep], a1), linewidth=0.9, color=color, label=label)
    if math.isfinite(floor):
        ax.axhline(floor, color=color, linestyle="--", linewidth=0.9)
    ax.set_xlim(0, (count + 1) * fundamental / 1e3)
    ax.set_ylim(max(np.nanmin(decibels(amp[keep & (amp > 0)], a1), initial=0) - 5, -200), 8)
    ax.set_xlabel("f [kHz]")
    ax.grid(True, alpha=0.3)
    return floor


def traces_figure(run):
    """v_y of every sensor: the whole record (the window shaded) and, beside
    it, the last ZOOM_PERIODS periods of the window, where the distortion shows."""
    names = run.sensor_names
    if run.sensors is None or not names:
        return None
    if len(run.sensors["t"]) == 0:
        run.skip("sensors.csv has no rows: no traces.png")
        return None
    t = run.sensors["t"]
    zoom = zoom_span(run, t)
    fig, axes = plt.subplots(len(names), 2 if zoom else 1, squeeze=False,
                             figsize=(11 if zoom else 8, 1.4 + 2.2 * len(names)),
                             gridspec_kw={"width_ratios": [1.6, 1]} if zoom else None)
    for row, s in zip(axes, names):
        shade_window(row[0], run)
        row[0].plot(t * 1e3, run.sensors[f"{s}.vy"], linewidth=0.6, color="C0")
        row[0].set_ylabel(f"{s}: v_y [m/s]")
        if zoom:
            keep = (t >= zoom[0]) & (t <= zoom[1])
            row[1].plot(t[keep] * 1e3, run.sensors[f"{s}.vy"][keep], linewidth=1, color="C0")
        for ax in row:
            ax.grid(True, alpha=0.3)
            ax.set_xlabel("t [ms]")
    axes[0, 0].set_title("whole record (grey: the analysis window)", fontsize=9)
    if zoom:
        axes[0, 1].set_title(f"the last {ZOOM_PERIODS} periods of the window", fontsize=9)
    fig.suptitle(f"{run.title}: sensor velocity v_y")
    margins(fig, hspace=0.45)
    return run.save(fig, "traces.png")


def spectrum_figure(run, spectra):
    """The amplitude spectrum on a log axis with summary.json's A_k, and in
    dB relative to A1 with the window's noise floor."""
    if not spectra:
        return None
    db = bool(run.fundamental)
    fig, axes = plt.subplots(1, 2 if db else 1, squeeze=False, figsize=(13 if db else 8, 4.8))
    ax = axes[0, 0]
    plot_spectra(ax, spectra, run.fundamental, run.harmonics)
    colors = distinct_colors(len(spectra))
    for color, s in zip(colors, spectra):
        harmonics = run.amplitudes.get(s)
        if harmonics and run.fundamental:
            k = np.arange(1, len(harmonics) + 1)
            ax.plot(k * run.fundamental / 1e3, harmonics, "o", markerfacecolor="none",
                    color=color, label=f"{s}: A_k (summary.json)")
    ax.set_ylabel("|V_y| [m/s]")
    ax.set_title(f"amplitude ({run.taper} window)", fontsize=9, pad=14)
    legend_outside(ax) if not db else ax.legend(fontsize=7, loc="lower left")
    if db:
        floors = [plot_decibels(axes[0, 1], f, amp, run.fundamental, run.harmonics, color, s)
                  for color, (s, (f, amp)) in zip(colors, spectra.items())]
        mark_harmonics(axes[0, 1], run.fundamental, run.harmonics)
        axes[0, 1].set_ylabel("|V_y| [dB re A1]")
        axes[0, 1].set_title("dB re A1; dashed: noise floor = " +
                             ", ".join(f"{x:.0f} dB" for x in floors), fontsize=9, pad=14)
    fig.suptitle(f"{run.title}: amplitude spectrum of v_y")
    margins(fig, right=0.3, top=0.85, wspace=0.22)
    return run.save(fig, "spectrum.png")


def pair_colors(count):
    return plt.cm.viridis(np.linspace(0, 1, max(count, 1)))


def pair_colorbar(fig, axes, positions):
    """The colour scale of the pairs: their position along the crack [mm]."""
    mappable = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(
        positions[0] * 1e3, positions[-1] * 1e3 if len(positions) > 1 else positions[0] * 1e3 + 1))
    fig.colorbar(mappable, ax=axes, label="monitor pair: position along the crack s [mm]")


def draw_forces(axes, run, t, data, zoom=None):
    """F_N on axes[0]; F_T on axes[1] inside the friction bound +-mu F_N,
    shaded (with mu = 1 a line of mu F_N would hide F_N)."""
    keep = np.ones(len(t), bool) if zoom is None else (t >= zoom[0]) & (t <= zoom[1])
    tk = t[keep] * 1e3
    axes[0].plot(tk, data["FN"][keep], linewidth=0.8, color="C0", label="F_N")
    mu = run.friction
    if mu is not None:
        axes[1].fill_between(tk, -mu * data["FN"][keep], mu * data["FN"][keep], color="0.85",
                             linewidth=0, label=f"|F_T| <= mu F_N (mu = {mu:g})")
    axes[1].plot(tk, data["FT"][keep], linewidth=0.8, color="C1", label="F_T")
    for ax, what in zip(axes, ("F_N [N/m]", "F_T [N/m]")):
        ax.set_ylabel(what)
        ax.grid(True, alpha=0.3)


def crack_figures(run, crack, data):
    """Aperture/slip traces, forces and (with a fundamental) harmonics of one crack."""
    a = sorted(c for c in data if c.startswith("a") and c[1:].isdigit())
    s = sorted(c for c in data if c.startswith("s") and c[1:].isdigit())
    t = data["t"]
    if len(t) == 0:
        run.skip(f"crack_{crack}.csv has no rows: no crack_{crack}*.png")
        return []
    xyz, source = pair_positions(run, crack, len(a))
    positions = xyz[0] if xyz is not None else np.arange(1, len(a) + 1) / 1e3
    figures = []
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(9, 6.5))
    for ax, columns, what in ((axes[0], a, "aperture a"), (axes[1], s, "slip s")):
        for color, c in zip(pair_colors(len(columns)), columns):
            ax.plot(t * 1e3, data[c] * MICRO, linewidth=0.7, color=color)
        shade_window(ax, run)
        ax.set_ylabel(f"{what} [um]")
        ax.grid(True, alpha=0.3)
    axes[1].set_xlabel("t [ms]")
    axes[0].set_title(f"{run.title}: {crack_title(crack)}, {len(a)} monitor pairs", fontsize=10)
    pair_colorbar(fig, axes, positions)
    figures.append(run.save(fig, f"crack_{crack}.png"))

    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(9, 5.5))
    draw_forces(axes, run, t, data)
    for ax in axes:
        legend_outside(ax)
    axes[1].set_xlabel("t [ms]")
    axes[0].set_title(f"{run.title}: {crack_title(crack)}, normal and tangential contact force",
                      fontsize=10)
    margins(fig, right=2.3, top=0.5, hspace=0.15)
    figures.append(run.save(fig, f"crack_{crack}_forces.png"))

    if run.fundamental:
        figures.append(crack_harmonics_figure(run, crack, data, a, s, positions, source))
    return figures


def pair_harmonics(run, t, data, columns):
    """A_k [m] of each column over the window: rows pairs, columns k = 1..n."""
    signals = [Windowed(t, data[c], run.window, run.taper) for c in columns]
    return np.array([[x.amplitude_at(k * run.fundamental) for k in range(1, run.harmonics + 1)]
                     for x in signals]).reshape(len(columns), run.harmonics)


def draw_pair_harmonics(ax, positions, amps, what):
    """A_k [um] against the pairs' position along the crack [mm], centred on 0."""
    for k in range(amps.shape[1]):
        ax.semilogy(positions * 1e3, amps[:, k] * MICRO, "o-", markersize=3, linewidth=0.8,
                    label=f"A{k + 1}", color=f"C{k}")
    half = max(abs(positions[0]), abs(positions[-1])) * 1e3 * 1.08 or 1.0
    ax.set_xlim(-half, half)
    ax.axvline(0, color="0.5", linewidth=0.6)
    ax.set_xlabel("position along the crack from its centre s [mm]")
    ax.set_title(f"{what} harmonics", fontsize=10)
    ax.grid(True, alpha=0.3)


def crack_harmonics_figure(run, crack, data, a, s, positions, source):
    """The paper's Figs. 12-13: A_k of aperture and slip along the crack."""
    t = data["t"]
    fig, axes = plt.subplots(1, 2, sharey=True, figsize=(11, 4.4))
    for ax, columns, what in ((axes[0], a, "aperture"), (axes[1], s, "slip")):
        draw_pair_harmonics(ax, positions, pair_harmonics(run, t, data, columns), what)
    axes[0].set_ylabel("amplitude at k f [um]")
    legend_outside(axes[1])
    fig.suptitle(f"{run.title}: {crack_title(crack)} (positions: {source or 'pair number'})",
                 fontsize=10)
    margins(fig, right=0.8, top=0.6, wspace=0.08)
    return run.save(fig, f"crack_{crack}_harmonics.png")


def snapshots(run):
    """(time or None, vtu path) of the snapshots to show: those at 0, T/4, T/2
    and 3T/4 of the last excitation cycle T = 1 / fundamental
    (report_fields.quarter_frames), else up to 4 evenly over the last period."""
    pvd = run.path("fields.pvd")
    if os.path.exists(pvd):
        series = pvd_series(pvd, run.folder)
    else:
        folder = run.path("fields")
        series = [(None, os.path.join(folder, f)) for f in sorted(list_folder(folder))
                  if f.endswith(".vtu")] if os.path.isdir(folder) else []
    missing = [path for _, path in series if not os.path.exists(path)]
    if missing:
        run.skip(f"{len(missing)} snapshot file(s) of fields.pvd are missing (the first: "
                 f"{os.path.relpath(missing[0], run.folder)}): fields.png leaves them out")
    series = [x for x in series if os.path.exists(x[1])]
    period = 1 / run.fundamental if run.fundamental else None
    t0, frames = quarter_frames(series, period, drive_start(run))
    if frames:
        return frames
    if period and series and series[-1][0] is not None:
        start = series[-1][0] - period
        series = [x for x in series if x[0] > start] or series
    if len(series) > 4:
        series = [series[i] for i in np.linspace(0, len(series) - 1, 4).round().astype(int)]
    return series


def drive_start(run):
    """When the first excitation starts [s] (its cycles count from there)."""
    return run.from_case(("excitation", 0, "start"), NUMBER, 0.0)


def cycle_start(run, shots):
    """t0 of the quarter frames `shots` (None when they are not quarter frames)."""
    period = 1 / run.fundamental if run.fundamental else None
    t0, frames = quarter_frames(shots, period, drive_start(run))
    return t0 if frames == list(shots) else None


def plot_fields_row(axes, shots, meshes, limit, run):
    """One row of v_y snapshots on the reference mesh with the model's
    geometry, each titled by its time in periods; returns the last image."""
    period = 1 / run.fundamental if run.fundamental else None
    t0 = cycle_start(run, shots)
    geometry = model_geometry(run)
    for ax, (t, _), (xy, cells, v) in zip(axes, shots, meshes):
        image = ax.tripcolor(xy[:, 0] * 1e3, xy[:, 1] * 1e3, cells, v[:, 1], shading="gouraud",
                             cmap="RdBu_r", vmin=-limit, vmax=limit)
        draw_geometry(ax, geometry)
        ax.set_aspect("equal")
        ax.set_xlabel("x [mm]")
        ax.set_title(frame_title(t, t0, period), fontsize=9)
    axes[0].set_ylabel("y [mm]")
    return image, t0


def fields_suptitle(what, t0, run):
    if t0 is None:
        return f"{what}: velocity field v_y on the reference mesh"
    return (f"{what}: velocity field v_y over the last cycle, from t0 = {t0 * 1e3:.5g} ms "
            f"(T = 1/f = {1e6 / run.fundamental:.4g} us), on the reference mesh")


def geometry_legend(fig, axes):
    """One legend of the geometry's markers, below the frames."""
    handles = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(label, handle)
    if handles:
        fig.legend(handles.values(), handles.keys(), loc="lower center", ncol=len(handles),
                   fontsize=8, frameon=False)


def fields_figure(run):
    shots = run.snapshots
    if not shots:
        return None
    meshes = [read_vtu(path) for _, path in shots]
    limit = max(float(np.max(np.abs(v[:, 1]))) for _, _, v in meshes) or 1.0
    fig, axes = plt.subplots(1, len(shots), squeeze=False, figsize=(2.6 * len(shots) + 1.2, 5.6))
    image, t0 = plot_fields_row(axes[0], shots, meshes, limit, run)
    fig.colorbar(image, ax=axes[0].tolist(), label="v_y [m/s]")
    fig.suptitle(fields_suptitle(run.name, t0, run), fontsize=10)
    geometry_legend(fig, axes[0])
    return run.save(fig, "fields.png")


def sweep_fields_figure(folder, runs):
    """The paper's Fig. 5: one row of snapshots per point that has them, at
    the same fractions of the last cycle, on one colour scale, so the intact
    plate and the cracked one compare."""
    rows = [(label, run) for label, run in runs if run.snapshots]
    if len(rows) < 2:
        return ""
    meshes = [[read_vtu(path) for _, path in run.snapshots] for _, run in rows]
    limit = max(float(np.max(np.abs(v[:, 1]))) for row in meshes for _, _, v in row) or 1.0
    columns = max(len(run.snapshots) for _, run in rows)
    fig, axes = plt.subplots(len(rows), columns, squeeze=False,
                             figsize=(2.6 * columns + 1.2, 4.8 * len(rows) + 0.6))
    starts = []
    for r, ((label, run), row) in enumerate(zip(rows, meshes)):
        image, t0 = plot_fields_row(axes[r], run.snapshots, row, limit, run)
        starts.append(t0)
        axes[r, 0].set_ylabel(f"{label}\ny [mm]", fontsize=8)
        for ax in axes[r, len(run.snapshots):]:
            ax.axis("off")
    fig.colorbar(image, ax=axes.ravel().tolist(), label="v_y [m/s]")
    same = len(set(starts)) == 1 and starts[0] is not None
    fig.suptitle(fields_suptitle("Fig. 5", starts[0], rows[0][1]) if same else
                 "Fig. 5: velocity field v_y on the reference mesh (the rows' frames differ "
                 "in time: see their titles)", fontsize=10)
    geometry_legend(fig, axes.ravel())
    save_figure(fig, os.path.join(folder, "figures", "fields.png"))
    return "<img src='figures/fields.png' alt='velocity snapshots'>\n"
