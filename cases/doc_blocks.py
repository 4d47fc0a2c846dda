#!/usr/bin/python3
"""The generated blocks of the Markdown files: tables rendered from the records in cases/results/.

usage: doc_blocks.py --write | --check [--rsph PATH] [FILE.md ...]
       doc_blocks.py --self-test

A block is the lines between two marker lines, each a line of its own:

    <!-- BEGIN GENERATED test1 (python3 cases/doc_blocks.py --write) -->
    | run | L1(rho) | ... |
    <!-- END GENERATED test1 -->

--write replaces every block's lines with what its name renders; --check exits 1, naming the file
and the block and showing the difference, where one differs. Nothing outside the blocks is
compared or changed, so prose may be reflowed freely. Markers inside fenced code (``` or ~~~) are text.
Files: README.md, CHANGELOG.md and docs/**/*.md of the repository, or the FILEs given.
An unknown block name, a malformed marker, an END without its BEGIN or a block left open is an
error (exit 1). --rsph: the binary whose `rsph keys --markdown` renders the blocks `keys` and `keys_shared`
(default build/rsph); no other block runs anything. --self-test checks this script on a
temporary file.

Blocks, each rendered from its record under cases/results/, and the command that makes the record:
  test1                  Test 1: L1 of every field and steps per scheme   shock_tubes.json
  table1                 L1(rho) of the six tests of Table 1              shock_tubes.json
      python3 cases/shock_tube_results.py
  test1_properties       Test 1: shock width and contact wiggle           test1_properties.json
      RSPH_WRITE_RECORDS=1 build/tests/rsph_validation_tests -tc='Test 1: RSPH resolves*'
  convergence            L1(rho) over five masses, observed orders        convergence.csv
  error_regions          RSPH's L1(rho) split by waves, its orders        error_regions.csv
  fan_bias               RSPH's mean bias inside the rarefaction fan      error_regions.csv
      /usr/bin/python3 cases/convergence_results.py   (numpy, h5py)
  free_jet_fronts        jet fronts of the default free jet               free_jet/<run>/jet_front.csv
  free_jet_ambient       ambient check of RSPH's and GSPH's runs          free_jet/<run>/ambient.csv
      RSPH_COMPARISON_RECORD=cases/results/free_jet bash cases/free_jet_comparison.sh cases/free_jet.yaml DIR
  free_jet_small_fronts  jet fronts of the small preset                   free_jet_small/<run>/jet_front.csv
      RSPH_COMPARISON_FRONTS=cases/results/free_jet_small bash cases/free_jet_comparison.sh cases/free_jet_small.yaml DIR
  free_jet_small_kernels, free_jet_small_kernels_ambient
                         the small preset with the Gaussian and Wendland C2  free_jet_small_kernels/<run>/
      bash cases/free_jet_kernels.sh DIR   (numpy, h5py; about 6 minutes on 2 cores)
  multid_claim           the multi-D suite's headline numbers per scheme  multid/<case>.jsonl
  multid_kh, multid_gresho, multid_gresho_energy, multid_sound, multid_shear, multid_noh, multid_sedov
                         each case's metric over its resolution ladder    multid/<case>.jsonl
      bash cases/multid_suite.sh   (numpy, h5py; about 30 minutes on 2 cores)
  keys                   every case-file key                              `rsph keys --markdown`
  keys_shared            the keys every case has alike                    `rsph keys --markdown --shared`
"""
import argparse
import csv
import difflib
import glob
import json
import math
import os
import re
import subprocess
import sys
import tempfile

CASES = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(CASES)
RESULTS = os.path.join(CASES, "results")
sys.path.insert(0, CASES)

COMMAND = "python3 cases/doc_blocks.py --write"
BEGIN = re.compile(r"<!-- BEGIN GENERATED (\S+) \(" + re.escape(COMMAND) + r"\) -->")
END = re.compile(r"<!-- END GENERATED (\S+) -->")
MARKER = re.compile(r"<!--\s*(BEGIN|END)\s+GENERATED\b")
FENCE = re.compile(r"\s{0,3}(```|~~~)")


class BlockError(Exception):
    pass


def table(header, rows):
    """Markdown table lines: header cells, then rows of cells."""
    return ["| " + " | ".join(header) + " |", "|---" * len(header) + "|"] + \
        ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]


def f5(x):
    return f"{x:.5f}"


def orders(values):
    return ", ".join(f"{math.log2(a / b):.2f}" for a, b in zip(values, values[1:]))


def read_json(name):
    with open(os.path.join(RESULTS, name)) as f:
        return json.load(f)


def read_csv(name):
    with open(os.path.join(RESULTS, name)) as f:
        return list(csv.DictReader(f))


# ---- the renderers: block name -> lines -------------------------------------------------------

def render_test1(_):
    test = read_json("shock_tubes.json")["tests"]["1"]
    rows = [(label, *(f5(test[v]["l1"][k]) for k in ("rho", "v", "p", "e")), test[v]["steps"])
            for label, v in (("RSPH", "rsph"), ("GSPH (order 1, HLLC)", "gsph"), ("GSPH (order 2, HLLC)", "gsph2"),
                             ("SPH (alpha=1, beta=2)", "sph"))]
    return table(["run", "L1(rho)", "L1(v)", "L1(p)", "L1(e)", "steps"], rows)


def render_table1(_):
    tests = read_json("shock_tubes.json")["tests"]
    rows = [(t, *(f5(tests[t][v]["l1"]["rho"]) for v in ("rsph", "sph", "gsph", "gsph2")))
            for t in sorted(tests, key=int)]
    return table(["test", "RSPH", "SPH (alpha=1)", "GSPH order 1", "GSPH order 2"], rows)


def render_test1_properties(_):
    rec = read_json("test1_properties.json")
    digits = rec["decimals"]
    rows = [(s["label"], f"{s['shock_width']:.{digits['shock_width']}f}",
             f"{s['contact_wiggle']:.{digits['contact_wiggle']}f}") for s in rec["schemes"].values()]
    return table(["scheme", "shock 10-90 % density rise [pre-shock spacings]",
                  "contact wiggle max \\|p - p*\\|/p* within 0.03"], rows)


CONVERGENCE_LABELS = {"rsph": "RSPH", "sph": "SPH", "gsph": "GSPH (HLLC)", "gsph-roe": "GSPH (Roe)",
                      "gsph2": "GSPH order 2"}


def render_convergence(_):
    by_scheme = {}
    for r in read_csv("convergence.csv"):
        by_scheme.setdefault(r["scheme"], []).append(r)
    masses = [f"{float(r['mass']):g}" for r in next(iter(by_scheme.values()))]
    rows = []
    for scheme, levels in by_scheme.items():
        if [f"{float(r['mass']):g}" for r in levels] != masses:
            raise BlockError(f"convergence.csv: {scheme} has other masses than {masses}")
        rows.append((CONVERGENCE_LABELS.get(scheme, scheme), *(f5(float(r["l1_rho"])) for r in levels),
                     ", ".join(f"{float(r['order_rho']):.2f}" for r in levels[1:])))
    return table(["scheme", f"m = {masses[0]}", *masses[1:], "observed orders"], rows)


# table row -> the regions of error_regions.py it sums (None: all of them)
REGIONS = {"rarefaction head": ["left head"], "inside the fan": ["left head .. left tail"],
           "rarefaction tail": ["left tail"], "contact": ["contact"], "shock": ["right shock"], "all (L1)": None}


def render_error_regions(_):
    runs = read_csv("error_regions.csv")
    names = [c for c in runs[0] if c not in ("mass", "l1_rho") and not c.startswith("fan_")]
    rows = []
    for row, parts in REGIONS.items():
        missing = [p for p in parts or [] if p not in names]
        if missing:
            raise BlockError(f"error_regions.csv: no region {missing}")
        values = [sum(float(r[n]) for n in names if parts is None or n in parts) for r in runs]
        rows.append((row, *(f"{v:.2e}" for v in values), orders(values)))
    masses = [f"{float(r['mass']):g}" for r in runs]
    return table(["region", f"m = {masses[0]}", *masses[1:], "orders"], rows)


def render_fan_bias(_):
    rows = [(f"{float(r['mass']):g}", f"{float(r['fan_mean_drho']):+.1e}", f"{float(r['fan_mean_dv']):+.2e}",
             f"{float(r['fan_mean_dentropy']):.1e}", f"{float(r['fan_mean_abs_drho']):.2e}")
            for r in read_csv("error_regions.csv")]
    return table(["m", "mean rho - rho_exact", "mean v - v_exact", "mean \\|entropy / entropy_L - 1\\|",
                  "mean \\|rho - rho_exact\\|"], rows)


JET_RUNS = ["sph_a0.3", "sph_a1", "sph_a2", "gsph", "rsph"]
JET_LABELS = {"sph_a0.3": "SPH alpha 0.3", "sph_a1": "SPH alpha 1", "sph_a2": "SPH alpha 2", "gsph": "GSPH",
              "rsph": "RSPH"}


def jet_front_table(record):
    import jet_fronts
    out = os.path.join(RESULTS, record)
    return jet_fronts.markdown(jet_fronts.read(out, JET_RUNS), JET_RUNS, JET_LABELS, "estimate", ".1f")


def render_free_jet_fronts(_):
    return jet_front_table("free_jet")


def render_free_jet_small_fronts(_):
    return jet_front_table("free_jet_small")


KERNEL_RUNS = [f"{k}_{r}" for r in ("sph_a1", "gsph", "rsph") for k in ("gaussian", "wendland_c2")]


def kernel_label(run):
    kernel, scheme = run.split("_", 1) if run.startswith("gaussian") else ("wendland_c2", run[len("wendland_c2_"):])
    return f"{JET_LABELS[scheme]}, {'Gaussian' if kernel == 'gaussian' else 'Wendland C2'}"


def render_free_jet_small_kernels(_):
    import jet_fronts
    out = os.path.join(RESULTS, "free_jet_small_kernels")
    return jet_fronts.markdown(jet_fronts.read(out, KERNEL_RUNS), KERNEL_RUNS, {r: kernel_label(r) for r in KERNEL_RUNS},
                               "estimate", ".1f")


def render_free_jet_small_kernels_ambient(_):
    import free_jet_ambient
    rows = []
    for run in KERNEL_RUNS:
        folder = os.path.join(RESULTS, "free_jet_small_kernels", run)
        last = free_jet_ambient.read_csv(os.path.join(folder, "ambient.csv"))[-1]
        summary = read_json(os.path.join(folder, "summary.json"))
        c = free_jet_ambient.cells(last)
        rows.append((kernel_label(run), f"{last['time']:g}", f"{c['far_p']} ({c['far_p_sd']})", c["speed"], c["side_un"],
                     str(summary["steps"]), f"{summary['wall_seconds']:.0f}",
                     f"{summary['particle_updates_per_second'] / summary['threads']:.3g}"))
    return table(["run", "t [s]", "far p [kPa] (sd)", "median speed [m/s]", "side-face u_n median (5 %, 95 %)",
                  "steps", "wall [s]", "updates/s per core"], rows)


def render_free_jet_ambient(_):
    import free_jet_ambient
    runs = [free_jet_ambient.read_csv(os.path.join(RESULTS, "free_jet", r, "ambient.csv")) for r in ("rsph", "gsph")]
    if [r["time"] for r in runs[0]] != [r["time"] for r in runs[1]]:
        raise BlockError("free_jet/rsph and free_jet/gsph: ambient.csv at different times")
    rows = []
    for a, b in zip(*runs):
        if a["time"] == 0:
            continue
        ca, cb = free_jet_ambient.cells(a), free_jet_ambient.cells(b)
        rows.append((f"{a['time']:.1f}", *(x for c in (ca, cb) for x in
                                           (f"{c['far_p']} ({c['far_p_sd']})", c["speed"], c["side_un"]))))
    return table(["t [s]", "RSPH far p [kPa] (sd)", "median speed [m/s]", "side-face u_n median (5 %, 95 %)",
                  "GSPH far p (sd)", "median speed", "side-face u_n"], rows)


def render_multid_claim(_):
    import multid_results
    header, rows = multid_results.claim_table()
    return table(header, rows)


def multid_ladder(case, key, fmt):
    import multid_results
    cols, rows = multid_results.ladder_table(case, key, fmt)
    return table(["scheme"] + cols, rows)


def render_keys(opts, shared=False):
    cmd = [opts.rsph, "keys", "--markdown"] + (["--shared"] if shared else [])
    try:
        r = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as e:
        raise BlockError(f"{' '.join(cmd)}: {e}")
    if r.returncode != 0:
        raise BlockError(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    return r.stdout.rstrip("\n").split("\n")


RENDERERS = {
    "test1": render_test1,
    "table1": render_table1,
    "test1_properties": render_test1_properties,
    "convergence": render_convergence,
    "error_regions": render_error_regions,
    "fan_bias": render_fan_bias,
    "free_jet_fronts": render_free_jet_fronts,
    "free_jet_ambient": render_free_jet_ambient,
    "free_jet_small_fronts": render_free_jet_small_fronts,
    "free_jet_small_kernels": render_free_jet_small_kernels,
    "free_jet_small_kernels_ambient": render_free_jet_small_kernels_ambient,
    "multid_claim": render_multid_claim,
    "multid_kh": lambda _: multid_ladder("kelvin_helmholtz", "M(1.5)", ".4f"),
    "multid_gresho": lambda _: multid_ladder("gresho", "l1_vphi", ".4f"),
    "multid_gresho_energy": lambda _: multid_ladder("gresho", "kinetic_loss", ".3f"),
    "multid_sound": lambda _: multid_ladder("sound_wave", "nu_eff_over_ch", ".4f"),
    "multid_shear": lambda _: multid_ladder("shear_wave", "nu_eff_over_ch", ".4f"),
    "multid_noh": lambda _: multid_ladder("noh", "l1_rho", ".3f"),
    "multid_sedov": lambda _: multid_ladder("sedov", "shock_radius", ".3f"),
    "keys": render_keys,
    "keys_shared": lambda opts: render_keys(opts, shared=True),
}


# ---- the blocks of a file ---------------------------------------------------------------------

def parse(text, path, known):
    """The file's lines (with their ends) and its blocks: (name, line index of BEGIN, of END)."""
    lines = text.splitlines(keepends=True)
    blocks, open_block, fence = [], None, None
    for i, line in enumerate(lines):
        body = line.rstrip("\r\n")
        f = FENCE.match(body)
        if f:
            if fence is None:
                fence = f.group(1)
            elif f.group(1) == fence:
                fence = None
            continue
        if fence is not None or not MARKER.search(body):
            continue
        where = f"{path}:{i + 1}"
        b, e = BEGIN.fullmatch(body), END.fullmatch(body)
        if b:
            if open_block:
                raise BlockError(f"{where}: BEGIN of {b.group(1)} inside block {open_block[0]} (line {open_block[1] + 1})")
            if b.group(1) not in known:
                raise BlockError(f"{where}: unknown block {b.group(1)!r} (known: {', '.join(known)})")
            open_block = (b.group(1), i)
        elif e:
            if not open_block:
                raise BlockError(f"{where}: END of {e.group(1)} without its BEGIN")
            if e.group(1) != open_block[0]:
                raise BlockError(f"{where}: END of {e.group(1)} closes block {open_block[0]} (line {open_block[1] + 1})")
            blocks.append((open_block[0], open_block[1], i))
            open_block = None
        else:
            raise BlockError(f"{where}: malformed marker (a line of its own: "
                             f"'<!-- BEGIN GENERATED NAME ({COMMAND}) -->' or '<!-- END GENERATED NAME -->'): {body}")
    if open_block:
        raise BlockError(f"{path}:{open_block[1] + 1}: block {open_block[0]} has no END line")
    return lines, blocks


def regenerate(text, path, render):
    """(the text with every block rendered anew, [(name, BEGIN line, old lines, new lines)] of the
    blocks that differ, [errors of the blocks that could not be rendered: left as they are]).
    render: name -> lines."""
    lines, blocks = parse(text, path, render.names)
    out, changed, errors, at = [], [], [], 0
    for name, b, e in blocks:
        out += lines[at:b + 1]
        end = lines[b][len(lines[b].rstrip("\r\n")):] or "\n"
        try:
            new = [line + end for line in render(name)]
        except BlockError as err:
            errors.append(f"{path}:{b + 1}: {err}")
            new = lines[b + 1:e]
        if new != lines[b + 1:e]:
            changed.append((name, b + 1, lines[b + 1:e], new))
        out += new
        at = e
    out += lines[at:]
    return "".join(out), changed, errors


class Renderer:
    """name -> lines, each block name rendered at most once per invocation."""

    def __init__(self, renderers, opts):
        self.renderers, self.opts, self.done = renderers, opts, {}
        self.names = list(renderers)

    def __call__(self, name):
        if name not in self.done:
            try:
                self.done[name] = self.renderers[name](self.opts)
            except BlockError as e:
                raise BlockError(f"block {name}: {e}")
            except (OSError, KeyError, ValueError, IndexError, ArithmeticError) as e:
                raise BlockError(f"block {name}: cannot render it from its record: {type(e).__name__}: {e}")
        return self.done[name]


def default_files():
    files = [os.path.join(ROOT, "README.md"), os.path.join(ROOT, "CHANGELOG.md")]
    files += sorted(glob.glob(os.path.join(ROOT, "docs", "**", "*.md"), recursive=True))
    return [f for f in files if os.path.isfile(f)]


def run(files, write, render, out=sys.stdout):
    """--write or --check over files; returns the exit status."""
    status = 0
    for path in files:
        name = os.path.relpath(path, ROOT) if path.startswith(ROOT + os.sep) else path
        try:
            with open(path, newline="") as f:
                text = f.read()
            new, changed, errors = regenerate(text, name, render)
        except BlockError as e:
            errors, changed = [str(e)], None
        for e in errors:
            print(f"doc_blocks.py: {e}", file=out)
            status = 1
        if changed is None:
            continue
        if write:
            if new != text:
                with open(path, "w", newline="") as f:
                    f.write(new)
                print(f"{name}: rewrote {', '.join(c[0] for c in changed)}", file=out)
            continue
        for block, line, old, lines in changed:
            status = 1
            print(f"{name}:{line}: block {block} is not what `{COMMAND}` makes:", file=out)
            out.writelines(difflib.unified_diff(old, lines, f"{name} (block {block})", "generated", lineterm="\n"))
    return status


def self_test():
    """The machinery on a temporary file with a block of a made-up record."""
    import io
    record = ["| a | b |", "|---|---|", "| 1 | 2 |"]
    render = Renderer({"demo": lambda _: record}, None)
    begin, end = f"<!-- BEGIN GENERATED demo ({COMMAND}) -->\n", "<!-- END GENERATED demo -->\n"
    good = "# Title\n\nA paragraph\nof prose.\n\n" + begin + "\n".join(record) + "\n" + end + "\nMore prose.\n"
    failures = []

    def expect(what, ok):
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "doc.md")

        def check(text, write=False):
            with open(path, "w", newline="") as f:
                f.write(text)
            log = io.StringIO()
            status = run([path], write, render, log)
            with open(path, newline="") as f:
                return status, log.getvalue(), f.read()

        status, _, _ = check(good)
        expect("a block as rendered passes", status == 0)
        status, _, _ = check(good.replace("A paragraph\nof prose.", "A paragraph of\n   prose,  reflowed."))
        expect("prose reflowed outside the block passes", status == 0)
        stale = good.replace("| 1 | 2 |", "| 1 | 3 |")
        status, log, _ = check(stale)
        expect("a changed table cell fails", status == 1)
        expect("the failure names the file and the block", "doc.md:6: block demo" in log)
        expect("the failure shows the difference", "-| 1 | 3 |" in log and "+| 1 | 2 |" in log)
        status, _, text = check(stale.replace("More prose.", "More  prose,\nchanged."), write=True)
        expect("--write renders the block and keeps the rest", status == 0 and
               text == good.replace("More prose.", "More  prose,\nchanged."))
        crlf = good.replace("\n", "\r\n")
        status, _, text = check(crlf.replace("| 1 | 2 |", "| 9 |"), write=True)
        expect("--write keeps CRLF line ends", status == 0 and text == crlf)
        fenced = good + "```\n" + begin + "| x |\n" + end + "```\n"
        expect("markers in fenced code are text", check(fenced)[0] == 0)
        for what, text, message in (
                ("an unknown block fails", good.replace("demo", "nope"), "unknown block 'nope'"),
                ("a block left open fails", good.replace(end, ""), "block demo has no END line"),
                ("an END without BEGIN fails", good.replace(begin, ""), "END of demo without its BEGIN"),
                ("an END of another block fails", good.replace(end, "<!-- END GENERATED other -->\n"),
                 "END of other closes block demo"),
                ("a malformed marker fails", good.replace(begin, "<!-- BEGIN GENERATED demo -->\n"), "malformed marker")):
            status, log, _ = check(text)
            expect(what, status == 1 and message in log)
        # the command line on a real block
        with open(path, "w") as f:
            f.write(f"<!-- BEGIN GENERATED table1 ({COMMAND}) -->\n| stale |\n<!-- END GENERATED table1 -->\n")
        r = subprocess.run([sys.executable, os.path.abspath(__file__), "--check", path], capture_output=True, text=True)
        expect("--check exits 1 on a stale block", r.returncode == 1 and "block table1 is not what" in r.stdout)
        r = subprocess.run([sys.executable, os.path.abspath(__file__), "--write", path], capture_output=True, text=True)
        r2 = subprocess.run([sys.executable, os.path.abspath(__file__), "--check", path], capture_output=True, text=True)
        expect("--write then --check passes", r.returncode == 0 and r2.returncode == 0)
    for f in failures:
        print(f"doc_blocks.py --self-test: FAILED: {f}")
    if not failures:
        print("doc_blocks.py --self-test: ok")
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true", help="rewrite every generated block")
    mode.add_argument("--check", action="store_true", help="exit 1 where a block differs from its record")
    mode.add_argument("--self-test", action="store_true", help="check this script on a temporary file")
    ap.add_argument("--rsph", default=os.path.join(ROOT, "build", "rsph"), help="the binary for the block keys")
    ap.add_argument("files", nargs="*", help="Markdown files (default: README.md, CHANGELOG.md, docs/**/*.md)")
    opts = ap.parse_args()
    if opts.self_test:
        return self_test()
    return run([os.path.abspath(f) for f in opts.files] or default_files(), opts.write, Renderer(RENDERERS, opts))


if __name__ == "__main__":
    sys.exit(main())
