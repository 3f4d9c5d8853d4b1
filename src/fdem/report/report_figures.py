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
    if run.sensors is None or not names:
        return None
    if len(run.sensors["t"]) == 0:
        run.skip("sensors.csv has no rows: no traces.png")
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
        harmonics = run.amplitudes.get(s)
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
        run.skip(f"crack_{crack}.csv has no rows: no crack_{crack}*.png")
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
    mu = run.friction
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
