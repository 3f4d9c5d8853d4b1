"""How fdem report names, colours and prints things: distinct colours for any
number of lines, the swept values of a point in the paper's words (strain,
displacement amplitude, aperture), values and units in tables, and the noise
floor of a spectrum."""
import colorsys
import math

import numpy as np

# The first lines get matplotlib's tab10; beyond 10 lines every hue is spread
# evenly, at three lightnesses in turn, so no two lines share a colour.
TAB10 = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
         "#7f7f7f", "#bcbd22", "#17becf"]
LIGHTNESS = (0.3, 0.45, 0.6)


def distinct_colors(count):
    """`count` colours as (r, g, b) in [0, 1], pairwise distinct for any count."""
    if count <= len(TAB10):
        return [tuple(int(c[i:i + 2], 16) / 255 for i in (1, 3, 5)) for c in TAB10[:count]]
    return [colorsys.hls_to_rgb(i / count, LIGHTNESS[i % len(LIGHTNESS)], 0.9)
            for i in range(count)]


def show(value):
    """A value of summary.json or of a table as the page prints it: numbers to
    6 digits, booleans as JSON writes them (true, false), null as a dash."""
    if value is None:
        return "\u2014"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):  # nested lists (per point, per pair) keep their brackets
        return ", ".join(f"[{show(v)}]" if isinstance(v, list) else show(v) for v in value)
    return str(value)


def show_cell(text):
    """A sweep.csv cell: numbers to 6 digits, an empty cell as a dash, words
    (true, the contact class) as they are."""
    if text == "":
        return "\u2014"
    try:
        return show(float(text))
    except ValueError:
        return text


# Units by the last part of a key of summary.json or a column of sweep.csv
# (SPEC 3.3: forces are per unit thickness); "" for ratios and counts.
UNITS = {"peak": "m/s", "window_peak": "m/s", "A1": "m/s", "A2": "m/s", "A3": "m/s",
         "A4": "m/s", "A5": "m/s", "dc": "m/s", "subharmonic": "m/s", "lower": "m/s",
         "upper": "m/s", "beta_prime": "s/m", "FN_max": "N/m", "FT_max": "N/m",
         "aperture_harmonics": "m", "slip_harmonics": "m", "mean_aperture": "m",
         "dt": "s", "dt_stable": "s", "duration": "s", "wall_s": "s", "min_altitude": "m",
         "ns_per_element_step": "ns", "peak_rss_mb": "MB", "fundamental": "Hz",
         "displacement_amplitude": "m", "velocity_amplitude": "m/s", "aperture": "m",
         "frequency": "Hz", "length": "m", "angle": "degree", "s": "m", "x": "m", "y": "m",
         "kinetic": "J/m", "strain": "J/m", "contact": "", "damping_dissipated": "J/m",
         "friction_dissipated": "J/m", "external_work": "J/m", "window": "s"}
HARMONIC_COLUMN = ("A1", "A2", "A3", "A4", "A5", "A6", "A7", "A8", "A9")


def unit(key):
    """The unit of a dotted key ("" for ratios, counts and words)."""
    parts = key.split(".")
    last = parts[-1]
    if "/" in last or last.endswith(("ratio", "ratios", "fraction", "error", "index")):
        return ""
    if parts[0] == "energy" and last in UNITS:
        return UNITS[last] if last != "contact" else "J/m"
    if parts[0] == "performance" and len(parts) > 2 and parts[1] == "phases_s":
        return "s"
    if last == "harmonics" and parts[0] == "sensors":
        return "m/s"
    if last in HARMONIC_COLUMN:
        return "m/s"
    return UNITS.get(last, "")


def with_unit(key):
    u = unit(key)
    return f"{key} [{u}]" if u else key


def crack_title(name):
    """"the crack" for the paper's crack named crack (not "crack crack")."""
    return "the crack" if name == "crack" else f"crack {name}"


def sensor_title(name):
    return "the sensor" if name in ("sensor", "") else f"sensor {name}"


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def point_label(keys, values, height=None):
    """The swept values of a point in words: "intact", "a = 5e-05 mm",
    "eps = 1e-08 (A_d = 5e-07 mm)" (eq. 6 of the paper: A_d = H eps), others
    as "name = value unit"."""
    parts = []
    drives = [(k, v) for k, v in zip(keys, values)
              if k.split(".")[-1].endswith("_amplitude") or k.split(".")[-1] == "strain"]
    for key, text in [(k, v) for k, v in zip(keys, values) if (k, v) not in drives] + drives:
        if text == "":
            continue
        last = key.split(".")[-1]
        x = number(text)
        if last == "enabled":
            if text in ("false", "0"):
                parts.insert(0, "intact")
            continue
        if last == "strain" and x is not None:
            parts.append(f"\u03b5 = {x:.2g}")
        elif last == "displacement_amplitude" and x is not None:
            strain = f"\u03b5 = {x / height:.2g}, " if height else ""
            parts.append(f"{strain}A_d = {x * 1e3:.2g} mm")
        elif last == "velocity_amplitude" and x is not None:
            parts.append(f"A_v = {x:.2g} m/s")
        elif last == "aperture" and x is not None:
            parts.append(f"a = {x * 1e3:.2g} mm")
        elif last == "angle" and x is not None:
            parts.append(f"angle = {x:g}\u00b0")
        else:
            u = unit(key)
            parts.append(f"{last} = {show_cell(text)}" + (f" {u}" if u else ""))
    return ", ".join(parts)


# Bins within this many bin spacings of a harmonic are left out of the noise
# floor: the Hann main lobe is 2 bins wide each side, the rectangular 1.
FLOOR_GUARD_BINS = 4


def noise_floor(f, amp, fundamental, count):
    """The spectrum's noise floor: the median amplitude over the bins from
    f/2 to (count + 1/2) f that lie farther than FLOOR_GUARD_BINS bins from
    every harmonic k f (k = 1..count); nan when no bin is left. A median is
    not moved by the few leakage bins that stay, as a mean would be."""
    if not fundamental or len(f) < 2:
        return math.nan
    df = f[1] - f[0]
    k = np.arange(1, count + 1) * fundamental
    far = np.min(np.abs(f[:, None] - k[None, :]), axis=1) > FLOOR_GUARD_BINS * df
    keep = far & (f >= fundamental / 2) & (f <= (count + 0.5) * fundamental) & np.isfinite(amp)
    return float(np.median(amp[keep])) if keep.any() else math.nan


def decibels(amp, reference):
    """20 log10(amp / reference) [dB], -inf for amp = 0."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return 20 * np.log10(np.asarray(amp, float) / reference)
