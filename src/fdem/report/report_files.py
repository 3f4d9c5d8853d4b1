"""The files of an fdem output folder as fdem report reads them (SPEC 3.3):
each one checked to be what fdem writes, or BadFile naming the file, the line
and the column where there is one (fdem_report.py exits 2 on it)."""
import array
import json
import os
import stat
import sys
import tomllib
import xml.etree.ElementTree as ElementTree

import numpy as np


class BadFile(Exception):
    """A file of the folder that is not what fdem writes: its message is
    "PATH[:LINE[:COLUMN]]: what is wrong" (exit status 2)."""

    def __init__(self, path, message, line=None, column=None):
        where = "".join(f":{n}" for n in (line, column) if n)
        super().__init__(path, message, line, column)  # so that it pickles (report_pool)
        self.text = f"{path}{where}: {message}"

    def __str__(self):
        return self.text


def clip(value):
    """repr(value) for a message, cut to 40 characters."""
    text = repr(value)
    return text if len(text) <= 40 else text[:40] + "..."


def open_file(path):
    """path opened to read bytes; BadFile unless it is a regular file (a FIFO
    or a device is refused, not waited on or read without end)."""
    try:
        f = open(path, "rb", opener=lambda name, flags: os.open(name, flags | os.O_NONBLOCK))
    except OSError as e:
        raise BadFile(path, e.strerror)
    if not stat.S_ISREG(os.fstat(f.fileno()).st_mode):
        f.close()
        raise BadFile(path, "not a regular file")
    return f


MAX_LINE = 1 << 24  # bytes; fdem's longest lines (CSV headers) are far shorter


def lines(path):
    """(line number, text with its newline) of each line of a UTF-8 text file."""
    with open_file(path) as f:
        for number, raw in enumerate(iter(lambda: f.readline(MAX_LINE), b""), start=1):
            if len(raw) == MAX_LINE and not raw.endswith(b"\n"):
                raise BadFile(path, f"a line longer than {MAX_LINE} bytes", number)
            try:
                yield number, raw.decode()
            except UnicodeDecodeError as e:
                raise BadFile(path, f"byte 0x{raw[e.start]:02x} is not UTF-8 text", number,
                              e.start + 1)


def read_text(path):
    return "".join(text for _, text in lines(path))


def list_folder(path):
    try:
        return os.listdir(path)
    except OSError as e:
        raise BadFile(path, e.strerror)


def read_json(path):
    """A JSON file that holds an object."""
    try:
        value = json.loads(read_text(path))
    except json.JSONDecodeError as e:
        raise BadFile(path, e.msg, e.lineno, e.colno)
    except RecursionError:
        raise BadFile(path, "nested too deeply")
    if not isinstance(value, dict):
        raise BadFile(path, "not a JSON object {...}")
    return value


def read_toml(path):
    try:
        return tomllib.loads(read_text(path))
    except tomllib.TOMLDecodeError as e:  # its message ends "(at line L, column C)"
        raise BadFile(path, str(e))


def read_xml(path):
    with open_file(path) as f:
        data = f.read()
    try:
        return ElementTree.fromstring(data)
    except ElementTree.ParseError as e:
        line, column = e.position
        raise BadFile(path, str(e).split(":")[0], line, column + 1)


def not_a_number(text):
    try:
        float(text)
        return False
    except ValueError:
        return True


def read_csv(path, columns):
    """The columns of a numeric CSV file that fdem writes, by header name
    (float arrays, empty when the file has no rows). columns(header) is the
    header expected. Every row ends in a newline and has the header's number
    of fields, each a number (nan allowed, not inf); the first column (t or f)
    increases. BadFile names the line otherwise."""
    rows = lines(path)
    _, text = next(rows, (1, ""))
    if not text:
        raise BadFile(path, "the file is empty")
    header = text.strip().split(",")
    expected = columns(header)
    for column, (name, want) in enumerate(zip(header, expected), start=1):
        if name != want:
            raise BadFile(path, f"column {column} is {clip(name)}, expected {clip(want)}", 1)
    if len(header) != len(expected):
        raise BadFile(path, f"{len(header)} columns, expected {len(expected)}", 1)
    values = array.array("d")
    for number, text in rows:
        if not text.endswith("\n"):
            raise BadFile(path, "the last row is cut short (no newline)", number)
        cells = text[:-1].split(",")
        if len(cells) != len(header):
            raise BadFile(path, f"{len(cells)} fields, the header has {len(header)}", number)
        try:
            values.extend(map(float, cells))
        except ValueError:
            column = next(i for i, cell in enumerate(cells) if not_a_number(cell))
            raise BadFile(path, f"column {column + 1} ({header[column]}): {clip(cells[column])} "
                          "is not a number", number)
    data = np.frombuffer(values, dtype=float).reshape(-1, len(header))
    infinite = np.argwhere(np.isinf(data))
    if len(infinite):
        row, column = infinite[0]
        raise BadFile(path, f"column {column + 1} ({header[column]}): {data[row, column]} is not "
                      "finite", row + 2)
    first = data[:, 0]
    increasing = np.isfinite(first) & np.append(True, first[1:] > first[:-1])
    if not increasing.all():
        row = int(np.argmin(increasing))
        raise BadFile(path, f"column 1 ({header[0]}) must increase from row to row, not be "
                      f"{first[row]:.17g} here", row + 2)
    return {name: data[:, i] for i, name in enumerate(header)}


def sensor_columns(header, sensors):
    """The header of sensors.csv for these sensor names (None: those of the header)."""
    if sensors is None:
        sensors = [c.removesuffix(".ux") for c in header[1::4]]
    return ["t"] + [f"{s}.{q}" for s in sensors for q in ("ux", "uy", "vx", "vy")]


def spectrum_columns(header, sensors):
    """The header of spectrum.csv for these sensor names (None: those of the header)."""
    if sensors is None:
        sensors = [c.removesuffix(".vy_amp") for c in header[1:(len(header) + 1) // 2]]
    return ["f"] + [f"{s}.vy_amp" for s in sensors] + [f"{s}.vx_amp" for s in sensors]


def crack_columns(header):
    """The header of crack_<C>.csv with as many monitor pairs as header holds."""
    pairs = range(1, (len(header) - 1) // 2)
    return ["t"] + [f"{q}{i:02d}" for q in "as" for i in pairs] + ["FN", "FT"]


def line_column(i, points):
    """The column of point i of a sensor line of `points`: p000, p001, ... (at
    least 3 digits, more when points - 1 has more), as fdem names them."""
    return f"p{i:0{max(3, len(str(points - 1)))}d}"


def line_columns(header):
    """The header of line_<L>.csv with as many points as header holds."""
    points = len(header) - 1
    return ["t"] + [line_column(i, points) for i in range(points)]


def is_finite(value):
    """A JSON or TOML number that is a finite double (not nan, inf or a longer integer)."""
    return (isinstance(value, (int, float)) and not isinstance(value, bool)
            and abs(value) <= sys.float_info.max)


# What a setting must be: (said in a message, test).
TEXT = ("text", lambda v: isinstance(v, str))
NUMBER = ("a finite number", is_finite)
POSITIVE = ("a positive number", lambda v: is_finite(v) and v > 0)
WHOLE = ("a whole number from 1 to 1000", lambda v: type(v) is int and 1 <= v <= 1000)
COUNT = ("a whole number above 0", lambda v: type(v) is int and v > 0)
WINDOW = ("[start, end] [s]",
          lambda v: isinstance(v, list) and len(v) == 2 and all(map(is_finite, v)))
TAPER = ('"rectangular" or "hann"', lambda v: v in ("rectangular", "hann"))
TABLE = ("a table", lambda v: isinstance(v, dict))
TABLES = ("an array of tables",
          lambda v: isinstance(v, list) and all(isinstance(x, dict) for x in v))
AMPLITUDES = ("an array of numbers",
              lambda v: isinstance(v, list) and all(x is None or is_finite(x) for x in v))
POINT = ("[x, y] [m]", lambda v: isinstance(v, list) and len(v) == 2 and all(map(is_finite, v)))
POINTS = ("an array of [x, y] [m]", lambda v: isinstance(v, list) and all(POINT[1](p) for p in v))
AMPLITUDE_ROWS = ("an array of arrays of numbers",
                  lambda v: isinstance(v, list) and all(AMPLITUDES[1](row) for row in v))


def setting(path, table, keys, kind, default=None):
    """The value at keys (table names and array indices) in the JSON or TOML
    table read from path; default when it is absent or null; BadFile when it
    is not of kind."""
    value = table
    for depth, key in enumerate(keys):
        holder = list if isinstance(key, int) else dict
        if not isinstance(value, holder):
            raise BadFile(path, f"{'.'.join(map(str, keys[:depth]))} is not "
                          f"{'an array' if holder is list else 'a table'}")
        if (key >= len(value) if holder is list else key not in value) or value[key] is None:
            return default
        value = value[key]
    what, test = kind
    if not test(value):
        raise BadFile(path, f"{'.'.join(map(str, keys))} should be {what}, not {clip(value)}")
    return value


def note_skip(notes, folder, message):
    """Notes what the report leaves out, for stderr and index.html (said
    once, by the main process, when the figures are drawn: say_skipped)."""
    if message not in notes:
        notes.append(message)


def say_skipped(folder, notes):
    for message in notes:
        print(f"fdem report: {folder}: {message}", file=sys.stderr)


# numpy's dtype of each VTK type fdem writes (without the byte order).
VTK_TYPES = {"Float64": "f8", "Float32": "f4", "Int64": "i8", "Int32": "i4", "UInt64": "u8",
             "UInt32": "u4", "UInt8": "u1"}


class VtuFile:
    """The XML of a VTU file and its raw appended block, if any (what fdem
    writes since issue 16: docs/vtu-fields.md), or an ASCII file (earlier
    fdem)."""

    def __init__(self, path):
        self.path = path
        with open_file(path) as f:
            data = f.read()
        start = data.find(b"<AppendedData")
        self.block = None
        if start >= 0:
            underscore = data.find(b"_", start)
            if underscore < 0 or b'encoding="raw"' not in data[start:underscore]:
                raise BadFile(path, "the AppendedData should be raw, after an underscore")
            self.block = memoryview(data)[underscore + 1:]
            data = data[:start] + b"</VTKFile>"
        try:
            root = ElementTree.fromstring(data)
        except ElementTree.ParseError as e:
            line, column = e.position
            raise BadFile(path, str(e).split(":")[0], line, column + 1)
        order = {"LittleEndian": "<", "BigEndian": ">"}.get(root.get("byte_order", "LittleEndian"))
        self.header = VTK_TYPES.get(root.get("header_type", "UInt32"))
        if order is None or self.header not in ("u4", "u8"):
            raise BadFile(path, "byte_order should be LittleEndian or BigEndian and "
                          "header_type UInt32 or UInt64")
        self.order = order
        self.piece = root.find("UnstructuredGrid/Piece")

    def array(self, where, components):
        """The values of a DataArray of the piece, `components` to a row."""
        element = None if self.piece is None else self.piece.find(where)
        if element is None:
            raise BadFile(self.path, f"no UnstructuredGrid/Piece/{where}")
        kind = VTK_TYPES.get(element.get("type"))
        if kind is None:
            raise BadFile(self.path, f"{where} has an unknown type {clip(element.get('type'))}")
        try:
            if element.get("format") == "appended":
                if self.block is None:
                    raise ValueError("no AppendedData")
                offset = int(element.get("offset"))
                header = np.dtype(self.order + self.header)
                size = int(np.frombuffer(self.block, header, 1, offset)[0])
                values = np.frombuffer(self.block, self.order + kind, size // np.dtype(kind).itemsize,
                                       offset + header.itemsize)
            else:
                values = np.array((element.text or "").split(), kind)
            return values.reshape(-1, components)
        except (ValueError, TypeError, OverflowError):
            raise BadFile(self.path, f"{where} should hold {components} numbers to a row")


def read_vtu(path):
    """Points (x, y) [m], triangles and velocity (vx, vy) [m/s] of a VTU file.
    The points are the reference positions in what fdem writes since issue 16
    (the displacement is a point array); ASCII files of earlier fdem had them
    deformed, by displacements far below what a figure shows."""
    vtu = VtuFile(path)
    points = vtu.array("Points/DataArray", 3)
    cells = vtu.array("Cells/DataArray[@Name='connectivity']", 3)
    v = vtu.array("PointData/DataArray[@Name='velocity']", 3)
    if len(cells) == 0 or cells.min() < 0 or cells.max() >= len(points):
        raise BadFile(path, f"the triangles should join the {len(points)} points")
    if len(v) != len(points):
        raise BadFile(path, f"{len(v)} velocities for {len(points)} points")
    if not (np.isfinite(points).all() and np.isfinite(v).all()):
        raise BadFile(path, "a point or a velocity is not finite")
    return points[:, :2], cells.astype(int), v[:, :2]


def pvd_series(path, folder):
    """(t [s], VTU path) of each DataSet of a fields.pvd file."""
    series = []
    for number, dataset in enumerate(read_xml(path).iter("DataSet"), start=1):
        try:
            series.append((float(dataset.get("timestep")),
                           os.path.join(folder, dataset.get("file"))))
        except (TypeError, ValueError):
            raise BadFile(path, f"DataSet {number} should have a file and a numeric timestep")
    return series
