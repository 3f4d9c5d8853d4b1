"""The index.html pages of fdem report: a run's, a sweep's (its table with
units, its figures beside the paper's captions) and a folder of sweeps';
each with links up and across."""
import csv
import html
import io
import os

from report_figures import replacing
from report_files import BadFile, clip, read_text
from report_style import show, show_cell, with_unit

# The paper's captions (Gao et al.), shortened, by figure key.
CAPTIONS = {
    "geometry": "Fig. 3. Illustration of the FDEM model of a solid plate with a single crack: "
                "(a) horizontal crack in the centre of the plate and the mesh; (b) crack inclined "
                "30\u00b0. <i>Here:</i> the plate, the mesh (where the folder has a VTU file), "
                "the crack, its monitor pairs, the sensor and the driven boundary, and the "
                "aperture along the crack with its chamfered tips.",
    "fig04": "Fig. 4. Models with increasing crack aperture subjected to excitation waves with "
             "increasing amplitudes; \u201cthe models located in the dashed rectangles are "
             "expected to generate nonlinear phenomena\u201d. <i>Here:</i> the spectrum of every "
             "cell, A2/A1 printed, the cells with A_d \u2265 a framed.",
    "fig06_08": "Figs. 6-8. \u201cTime evolutions of y-velocity at the sensor point (top row) and "
                "their FFTs (bottom row) for the intact model and cracked models\u201d at one "
                "excitation amplitude each (Fig. 6: \u03b5 = 1e-8, 7: 1e-6, 8: 1e-4). "
                "<i>Here:</i> the last periods of the window with the intact trace in grey, and "
                "the spectrum in dB re A1 with its noise floor dashed.",
    "spectra": "Fig. 9. \u201cCollection of the FFTs of y-velocity at the sensor point for all "
               "the simulation cases\u201d.",
    "fig10_11": "Figs. 10-11. Response of the cracked model (a = 5e-5 mm; Fig. 10 horizontal, "
                "Fig. 11 inclined 30\u00b0) to A_d = 2.5e-5, 5e-5 and 2.5e-4 mm: aperture a and "
                "relative tangential displacement s at the 15 positions, F_N and F_T, and the "
                "FFT of y-velocity at the sensor. <i>Here:</i> a column per drive over the last "
                "periods of the window (the paper's insets), F_T inside the band |F_T| \u2264 "
                "\u03bc F_N, the spectrum in dB re A1 with its noise floor dashed.",
    "fig12_13": "Figs. 12-13. \u201cFFTs of crack aperture change (and relative shear "
                "displacement) at the 15 positions on the crack interface\u201d at A_d = "
                "2.5e-4 mm. <i>Here:</i> A_k of aperture and slip against the position along "
                "the crack from its centre [mm], positive along the crack's tangent.",
    "fields": "Fig. 5. \u201cEvolution of y-velocity within an excitation cycle T for (a) intact "
              "model and (b) model with a closed horizontal crack\u201d.",
}
ORDER = ["fig04", "fields", "fig06_08", "spectra", "fig10_11", "fig12_13", "growth"]  # the paper's
STYLE = ("body{font-family:sans-serif;margin:2em;max-width:1400px}"
         "img{max-width:100%;display:block;margin:1em 0}"
         "figure{display:flex;gap:1.5em;align-items:flex-start;margin:1em 0}"
         "figure img{max-width:70%;margin:0}figcaption{font-size:90%;max-width:28em}"
         ".wide{overflow-x:auto;max-width:100%}"
         "table{border-collapse:collapse;font-size:85%}"
         "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}"
         "td{white-space:nowrap}th{max-width:12em;vertical-align:bottom}"
         "nav{margin:0.5em 0 1em 0}"
         ".skipped{background:#fff4d6;border:1px solid #e0b84c;padding:0.3em 1em}")


def write_html(folder, title, body, skipped, nav=""):
    """index.html; skipped: what the report left out, said at the top."""
    if skipped:
        body = ("<div class='skipped'><b>Missing or empty files</b><ul>"
                + "".join(f"<li>{html.escape(m)}</li>" for m in skipped) + "</ul></div>\n" + body)
    page = ("<!DOCTYPE html>\n<html><head><meta charset='utf-8'>"
            f"<title>{html.escape(title)}</title><style>{STYLE}</style></head><body>\n"
            f"{nav}<h1>{html.escape(title)}</h1>\n{body}</body></html>\n")
    # A folder name that is not UTF-8 is written escaped, not refused.
    with replacing(os.path.join(folder, "index.html")) as f:
        f.write(page.encode("utf-8", errors="backslashreplace"))


def table_html(header, rows):
    """A table; the header's dotted names may break after each dot."""
    head = "".join(f"<th>{html.escape(h).replace('.', '.<wbr>')}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>\n" for row in rows)
    return f"<div class='wide'><table><tr>{head}</tr>\n{body}</table></div>\n"


def link(here, there, text):
    href = os.path.relpath(os.path.join(there, "index.html"), here)
    return f"<a href='{html.escape(href)}'>{html.escape(text)}</a>"


def nav_html(here, up, across):
    """Links up (to the sweep or the folder of sweeps) and across (the
    neighbouring points or sweeps: (folder, name))."""
    parts = []
    if up:
        parts.append("up: " + link(here, up, os.path.basename(os.path.abspath(up))))
    if across:
        parts.append("across: " + " \u00b7 ".join(link(here, a, name) for a, name in across))
    return f"<nav>{' | '.join(parts)}</nav>\n" if parts else ""


def flatten(value, prefix=""):
    """summary.json as (dotted key, value) rows."""
    if isinstance(value, dict):
        for k, v in value.items():
            yield from flatten(v, f"{prefix}.{k}" if prefix else k)
    else:
        yield prefix, value


def key_numbers(run):
    rows = list(flatten(run.summary))
    for s, h in run.amplitudes.items():
        if len(h) >= 2 and h[0]:
            rows.append((f"sensors.{s}.vy.A2/A1", h[1] / h[0]))
    return rows


def figure_html(src, caption):
    img = f"<img src='{html.escape(src)}' alt='{html.escape(src)}'>"
    return f"<figure>{img}<figcaption>{caption}</figcaption></figure>\n" if caption else img + "\n"


def run_page(run, figures, up, across):
    images = "".join(figure_html(f, CAPTIONS["geometry"] if f.endswith("/geometry.png") else "")
                     for f in figures)
    numbers = table_html(["summary.json", "value"],
                         [(html.escape(with_unit(k)), html.escape(show(v)))
                          for k, v in key_numbers(run)])
    nav = nav_html(run.folder, up, across)
    write_html(run.folder, f"fdem run: {run.title}",
               images + "<h2>Key numbers</h2>\n" + numbers, run.skipped, nav)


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


def sweep_page(sweep, drawn, up, siblings):
    """The sweep's index.html: its figures beside the paper's captions, then
    sweep.csv with units, each point linked to its report. drawn: (key,
    argument) -> the figures drawn."""
    body = ""
    matrix = any(key == "fig04" for key, _ in drawn)
    order = ORDER if matrix else [k for k in ORDER if k != "spectra"] + ["spectra"]
    for (key, _), figures in sorted(drawn.items(), key=lambda item: order.index(item[0][0])
                                    if item[0][0] in order else len(order)):
        caption = CAPTIONS.get(key, "") if key != "spectra" or matrix else \
            "The first sensor's spectrum of every point, a colour each."
        for f in figures:
            if f and key == "fields":  # sweep_fields_figure's own HTML
                body += f"<figure>{f.strip()}<figcaption>{caption}</figcaption></figure>\n"
            elif f and key == "growth":  # growth_section's own HTML
                body += f
            elif f:
                body += figure_html(f, caption)
    labels = {os.path.basename(run.folder): label for label, _, run in sweep.points}
    measured = sweep.header.index("exit") + 1
    cells = [[link(sweep.folder, os.path.join(sweep.folder, row[0]), row[0].split("_")[0])
              if row[0] in labels else html.escape(row[0]), html.escape(labels.get(row[0], ""))]
             + [html.escape(show_cell(c)) for c in row[1:]] for row in sweep.rows]
    header = ["point", "swept values"] + [
        with_unit(h) if i >= measured or 0 < i < measured - 2 else h
        for i, h in enumerate(sweep.header) if i > 0]
    body += "<h2>sweep.csv</h2>\n" + table_html(header, cells)
    across = [(s, os.path.basename(s)) for s in siblings if s != sweep.folder]
    nav = nav_html(sweep.folder, up, across)
    write_html(sweep.folder, f"fdem sweep: {sweep.name}", body, sweep.skipped, nav)


def collection_images(path):
    """The figures of a sweep (or a run) that the folder of sweeps shows."""
    if not os.path.exists(os.path.join(path, "sweep.csv")):
        return ["figures/spectrum.png"]
    figures = os.path.join(path, "figures")
    paper = sorted(f for f in os.listdir(figures) if f.startswith(("fig10", "fig12"))) \
        if os.path.isdir(figures) else []
    return ["figures/fig04_matrix.png", "figures/spectra.png", "figures/fields.png"] + \
        [f"figures/{f}" for f in paper]


def collection_page(folder, parts, sweeps):
    """A folder of sweeps (what `make run` writes): the geometry of each case
    (Fig. 3), then each sweep with its figures, linked."""
    body, cases = "", {}
    for sweep in sweeps:
        for _, _, run in sweep.points:
            if run.case and os.path.exists(run.path("figures/geometry.png")):
                has_mesh = os.path.isdir(run.path("fields"))
                if run.name not in cases or has_mesh:
                    cases[run.name] = run
    for name, run in cases.items():
        src = os.path.relpath(run.path("figures/geometry.png"), folder)
        body += f"<h2>Geometry: {html.escape(name)}</h2>\n" + figure_html(src, CAPTIONS["geometry"])
    for name in parts:
        path = os.path.join(folder, name)
        body += f"<h2>{link(folder, path, name)}</h2>\n"
        for image in collection_images(path):
            if os.path.exists(os.path.join(path, image)):
                src = html.escape(f"{name}/{image}")
                body += (f"<a href='{html.escape(name)}/index.html'>"
                         f"<img src='{src}' alt='{src}'></a>\n")
    write_html(folder, f"fdem: {os.path.basename(os.path.abspath(folder))}", body, [])
