"""What the scripts that write a docs page share (scripts/verification.py, scripts/extremes.py):
the build and the `ancf` to run, CSV and summary.json reading, markdown tables, the tables filled
in between their markers in a page, and a progress line on a terminal.

A page marks each generated table with two HTML comments; everything between them is replaced
by the file NAME (found in the table folder) when the page is filled:

    <!-- table NAME (scripts/SCRIPT.py) -->
    ...
    <!-- end table -->
"""
import csv
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


class Page:
    """One script's run: `Page("verification", "docs/verification")` goes to the repository root,
    builds (scripts/setup.sh) unless ANCF=path/to/ancf is given, makes the output folder (the
    first command-line argument, else `default_out`) and a scratch folder `self.work`, and puts the
    package (build/python, or the one beside $ANCF's build) on sys.path."""

    def __init__(self, name, default_out, threads=None):
        os.chdir(ROOT)
        self.name = name
        self.out = Path(sys.argv[1] if len(sys.argv) > 1 else default_out)
        self.ancf = os.environ.get("ANCF")
        if not self.ancf:
            subprocess.run(["bash", "scripts/setup.sh"], check=True)
            self.ancf = "build/app/ancf"
        python = Path(self.ancf).resolve().parent.parent / "python"
        sys.path.insert(0, str(python if (python / "ancf").is_dir() else ROOT / "build/python"))
        self.out.mkdir(parents=True, exist_ok=True)
        self._work = tempfile.TemporaryDirectory()
        self.work = Path(self._work.name)
        self.env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}  # headless, always
        self.env["OMP_WAIT_POLICY"] = "passive"
        if threads:
            self.env["OMP_NUM_THREADS"] = str(threads)
        os.environ.update({k: self.env[k] for k in ("OMP_WAIT_POLICY", "OMP_NUM_THREADS") if k in self.env})
        self.tty = sys.stderr.isatty()
        self.written = []

    def step(self, what):
        """The progress line, on a terminal only."""
        if self.tty:
            print(f"\r{self.name}: {what:<60}", end="", file=sys.stderr, flush=True)

    def done(self, message):
        if self.tty:
            print(f"\r{'':<72}\r", end="", file=sys.stderr)
        print(f"{self.name}: {message}", file=sys.stderr)

    def command(self, *args):
        """The `ancf` command line for args (each str()-ed)."""
        return [self.ancf] + [str(a) for a in args]

    def ancf_out(self, *args, check=True):
        """Runs `ancf ARGS...`; its standard output."""
        return subprocess.run(self.command(*args), env=self.env, check=check, stdout=subprocess.PIPE,
                              text=True).stdout

    def run(self, scene, out, *args, timeout=None):
        """`ancf run SCENE --quiet --out OUT ARGS...` (args: "--set", "k=v", ... or sets(...));
        the exit code, 124 when stopped by SIGTERM after `timeout` seconds (its files complete,
        as timeout(1) leaves them). Returns the run folder."""
        p = subprocess.Popen(self.command("run", scene, "--quiet", "--out", out, *args), env=self.env,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL if timeout else None)
        try:
            rc = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            p.terminate()
            p.wait()
            rc = 124
        if timeout is None and rc != 0:
            raise subprocess.CalledProcessError(rc, p.args)
        return Run(out, rc)

    def plot(self, csv_path, png, title, xlabel, ylabel):
        self.ancf_out("plot", csv_path, "--png", png, "--size", "1000x650", "--title", title, "--xlabel", xlabel,
                      "--ylabel", ylabel)

    def write(self, name, text):
        """OUTDIR/NAME, a table or CSV of this run."""
        (self.out / name).write_text(text)
        self.written.append(name)

    def fill(self, page, into=None):
        """The tables this run wrote, filled into `page` between their markers (fill_tables)."""
        fill_tables(page, self.out, self.written, into)


def overrides(*pairs):
    """--set arguments: overrides(("mesh.nx", 8), ("material.nu", 0.3)) -> ["--set", "mesh.nx=8", ...]."""
    args = []
    for key, value in pairs:
        args += ["--set", f"{key}={value}"]
    return args


class Run:
    """A run folder: its summary.json (`run["steps"]`, the raw JSON text by `run.text("steps")`),
    its CSVs (`run.csv("points")`: the rows as lists of strings, header first) and exit code."""

    def __init__(self, folder, rc=0):
        self.folder = Path(folder)
        self.rc = rc
        self._summary = None

    @property
    def summary(self):
        if self._summary is None:
            path = self.folder / "summary.json"
            self._summary = (path.read_text(), json.loads(path.read_text())) if path.exists() else ("", {})
        return self._summary

    def __getitem__(self, key):
        return self.summary[1][key]

    def get(self, key, default=None):
        return self.summary[1].get(key, default)

    def text(self, key):
        """A number of summary.json as written there (on the first line naming key; "" if none)."""
        m = re.search(r'"' + re.escape(key) + r'": *([^,\n]*)', self.summary[0])
        return m.group(1).strip() if m else ""

    def number(self, key):
        return num(self.text(key))

    def csv(self, name):
        """NAME.csv: the rows as lists of strings, header first ([] if there is none)."""
        path = self.folder / f"{name}.csv"
        return read_csv(path) if path.exists() else []

    def last(self, name="points"):
        """The last row of NAME.csv, as numbers."""
        return [num(x) for x in (self.csv(name) or [[]])[-1]]


def num(text):
    """A CSV or JSON number; 0 for anything else (an empty field, a header)."""
    try:
        return float(text)
    except ValueError:
        return 0.0


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(row) + "\n")


def table(header, rows):
    """A markdown table: header a list of cells, rows lists of cells (str)."""
    def line(cells):
        return "|" + "".join(f" {c} |" if c else " |" for c in cells)
    return "\n".join([line(header), "|" + "---|" * len(header)] + [line(row) for row in rows]) + "\n"


def g(x):
    """A number in at most 6 significant digits, an integer as one (%.6g without the exponent
    of an integer, as the pages have it)."""
    return "%d" % x if x == int(x) and abs(x) < 1e16 else "%.6g" % x


MARKER = re.compile(r"^<!-- table (\S+) .*-->$")
END = "<!-- end table -->"


def fill_tables(page, table_dir, names, into=None):
    """Each table of `page` whose marker names one of `names` replaced by the text of that file
    in table_dir (the markers kept); written to `into` (default: the page itself). The other
    tables are left as they are, so that scripts filling one page share it."""
    out, skip = [], False
    for line in Path(page).read_text().splitlines(keepends=True):
        if skip and line.rstrip("\n") == END:
            skip = False
        if skip:
            continue
        out.append(line)
        m = MARKER.match(line.rstrip("\n"))
        if m and m.group(1) in names:
            out.append((Path(table_dir) / m.group(1)).read_text())
            skip = True
    Path(into or page).write_text("".join(out))
