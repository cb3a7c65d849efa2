"""The repaired listings, run in PC-BASIC, print what the port prints.

PC-BASIC (PyPI ``pcbasic``) emulates GW-BASIC, another Microsoft BASIC, which computes in
Microsoft binary format (MBF) single precision (4 bytes, a 24-bit mantissa as N88-BASIC's); the
port computes in IEEE float32.  Each listing runs at its
defaults in the emulator (``basic.run_in_pcbasic``, STOPs continued with CONT) and every field
of every row it prints is compared with the port's printout (``Run.printout``).  A field is

- ``exact``: the same digits;
- ``zero in PC-BASIC``: PC-BASIC 2.0.8's PRINT USING prints a number smaller in magnitude than
  one unit of the field's last digit as 0 (``PRINT USING "#.###";.0006`` gives 0.000, see
  ``test_pcbasic_prints_sub_unit_numbers_as_zero``) where the port rounds it (0.001);
- ``one unit``: the two printed numbers differ by one unit of the last printed digit (the two
  arithmetics round differently and drift apart by some ulps; the rounding to the printed
  digits then falls on either side of a half for a few rows);
- anything else fails.

The number of ``one unit`` fields in each table is bounded (``MAX_ONE_UNIT``): a changed
constant gives many more, or fields that differ by more.  Both programs take about 25 s
together in the emulator.
"""
from __future__ import annotations

import collections
import dataclasses
import io
import re
import warnings

import pytest

with warnings.catch_warnings():               # pcbasic 2.0.8 uses deprecated importlib APIs
    warnings.simplefilter("ignore", DeprecationWarning)
    import pcbasic

from rocketbook.reference import basic

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning:pcbasic.*")

PROGRAMS = {
    # listing, port, the listing lines that print each table (in the order they print)
    "WROCKET": (basic.WROCKET_BAS, basic.wrocket_run,
                {"pass1": ("370",), "pass2": ("530",), "apex": ("620",), "coast": ("670",)}),
    "GROCKET": (basic.GROCKET_BAS, basic.grocket_run,
                {"pass1": ("400", "630"), "pass2": ("830",), "apex": ("920",)}),
}

# Fields one unit off, at most, per table.  Observed with pcbasic 2.0.8 and the pinned numpy:
# WROCKET pass 1: 10 (P 9, A 1); GROCKET pass 1: 58 (all P: ###### prints 6 of float32's ~7
# digits, and the two P's drift apart by up to 37 float32 ulps); none elsewhere.  The bounds
# leave room for another platform's libm, not for another computation.
MAX_ONE_UNIT = {
    "WROCKET": {"pass1": 20, "pass2": 5, "apex": 0, "coast": 5},
    "GROCKET": {"pass1": 80, "pass2": 5, "apex": 0},
}

FIELD = re.compile(r"#+\.?#*")              # the numeric fields the listings use


def _ascii(text: str) -> str:
    return "".join(c for c in text if c.isascii())


def _row_pattern(fmt: str) -> re.Pattern:
    """A printed row of PRINT USING ``fmt``, one group per field (a leading % marks a number
    too wide for its field)."""
    parts = FIELD.split(fmt.rstrip())
    fields = FIELD.findall(fmt)
    rx = "".join(re.escape(t) + r"\s*(%?-?[0-9.]+)" for t in parts[:-1]) + re.escape(parts[-1])
    assert len(fields) == len(parts) - 1
    return re.compile(rx + r"\s*$")


def _decimals(spec: str) -> int:
    return len(spec) - spec.index(".") - 1 if "." in spec else 0


def _using(listing: str) -> dict[str, tuple[str, list[str]]]:
    """line number -> (format, the expressions printed) of every PRINT #1, USING."""
    out = {}
    for ln in listing.splitlines():
        m = re.match(r'(\d+) PRINT #1, USING "([^"]*)";(.*)$', ln)
        if m:
            out[m.group(1)] = (m.group(2), [e.strip() for e in m.group(3).split(",")])
    return out


def _headers(listing: str) -> list[str]:
    """What the PRINTs without USING print, in listing order (each runs once)."""
    out = []
    for ln in listing.splitlines():
        m = re.match(r'\d+ PRINT #1,\s*(?:"([^"]*)")?\s*$', ln)
        if m:
            out.append(m.group(1) or "")
    return out


@dataclasses.dataclass(repr=False)        # the rows would fill a failure report
class Comparison:
    program: str
    rows: dict                  # table -> (port rows, PC-BASIC rows)
    headers: tuple              # (expected, printed) non-row lines
    fields: collections.Counter  # (table, label, kind) -> count
    exact_rows: dict            # table -> rows with every field exact
    examples: list              # (table, row, label, port, PC-BASIC, kind) of non-exact fields

    def count(self, kind: str, table: str | None = None) -> int:
        return sum(n for (t, _, k), n in self.fields.items()
                   if k == kind and table in (None, t))

    def summary(self) -> str:
        lines = [f"{self.program}: rows (port, PC-BASIC), rows exact, non-exact fields"]
        for table, (port, got) in self.rows.items():
            kinds = {f"{lab} {k}": n for (t, lab, k), n in sorted(self.fields.items())
                     if t == table and k != "exact"}
            lines.append(f"  {table}: {len(port)}, {len(got)}; {self.exact_rows[table]} exact;"
                         f" {kinds or 'none'}")
        return "\n".join(lines)


def _classify(port: str, got: str, spec: str, value) -> str:
    if port == got:
        return "exact"
    unit = 10.0 ** -_decimals(spec)
    a, b = float(port.lstrip("%")), float(got.lstrip("%"))
    if b == 0 and value is not None and abs(value) < unit:
        return "zero in PC-BASIC"
    if abs(abs(a - b) / unit - 1) < 1e-6:
        return "one unit"
    return "differs"


def compare(program: str, workdir, **overrides) -> Comparison:
    """Run the listing in PC-BASIC and compare its printout with the port's (``overrides``
    go to the port only: a way to see this comparison fail)."""
    listing, port_run, tables = PROGRAMS[program]
    # chapter 15 runs WROCKET too: whichever comes second reads the other's printout
    text = basic.run_in_pcbasic(listing, workdir, cache=True)
    converted = basic.pcbasic_listing(listing)
    using = _using(converted)
    printout = port_run(**overrides).printout

    # the port's rows: (labels, format, raw values or None, printed fields)
    port = {}
    for table, lines in tables.items():
        fmt, exprs = using[lines[0]]
        assert all(using[ln][0] == fmt for ln in lines)
        if table == "apex":
            m = _row_pattern(fmt).match(_ascii(printout.apex))
            assert m, (fmt, printout.apex)
            port[table] = (exprs, fmt, [None], [[g.strip() for g in m.groups()]])
        else:
            tab = getattr(printout, table)
            assert _ascii(tab.fmt) == fmt, (table, tab.fmt, fmt)
            port[table] = (tab.labels, fmt, list(tab.rows), tab.cells())

    # PC-BASIC's rows: each line is a row of the first table, from the current one on, whose
    # format it matches (WROCKET's coast rows would also match pass 2's format)
    order = list(tables)
    got = {t: [] for t in order}
    other = []
    current = 0
    for line in text.splitlines():
        for k in range(current, len(order)):
            m = _row_pattern(port[order[k]][1]).match(line)
            if m:
                current = k
                got[order[k]].append([g.strip() for g in m.groups()])
                break
        else:
            other.append(line)

    fields = collections.Counter()
    exact_rows = {}
    examples = []
    for table in order:
        labels, fmt, values, cells = port[table]
        specs = FIELD.findall(fmt)
        exact_rows[table] = 0
        for i, (p_row, g_row) in enumerate(zip(cells, got[table])):
            kinds = []
            for j, (lab, spec, p, g) in enumerate(zip(labels, specs, p_row, g_row)):
                value = None if values[0] is None else values[i][j]
                kind = _classify(p, g, spec, value)
                fields[table, lab, kind] += 1
                kinds.append(kind)
                if kind != "exact":
                    examples.append((table, i, lab, p, g, kind))
            exact_rows[table] += all(k == "exact" for k in kinds)
    return Comparison(program, {t: (port[t][3], got[t]) for t in order},
                      (tuple(_headers(converted)), tuple(other)), fields, exact_rows, examples)


@pytest.fixture(scope="module", params=list(PROGRAMS))
def comparison(request, tmp_path_factory):
    return compare(request.param, tmp_path_factory.mktemp(request.param))


# --- the listing PC-BASIC runs -----------------------------------------------------------------

def _statement(code: str) -> str:
    """The code before its comment (a ' outside string literals)."""
    return re.match(r"""(?:"[^"]*"|[^"'])*""", code).group(0)


def _strings(code: str) -> list[str]:
    return re.findall(r'"([^"]*)"', code)


def _squeezed(code: str) -> str:
    """Without string literals and blanks."""
    return re.sub(r"\s+", "", re.sub(r'"[^"]*"', '""', code))


@pytest.mark.parametrize("program", list(PROGRAMS))
def test_pcbasic_listing_changes_nothing_numerical(program):
    listing = PROGRAMS[program][0]
    converted = basic.pcbasic_listing(listing).splitlines()
    original = listing.splitlines()
    first = int(original[0].split()[0])
    assert converted[0] == f'{first - 1} OPEN "O",#1,"OUT.TXT"'
    assert all(ln.isascii() for ln in converted)
    assert [ln.split()[0] for ln in converted[1:]] == [ln.split()[0] for ln in original]
    for old, new in zip(original, converted[1:]):
        old_code, new_code = old.split(" ", 1)[1], new.split(" ", 1)[1]
        assert _statement(new_code) == new_code, f"a comment is left: {new}"
        expected = _squeezed(_statement(old_code)) or "REM"
        if expected == "CLS3:SCREEN3,0,0,1:CONSOLE0,25,0,1":
            expected = "REM"
        assert _squeezed(new_code).replace("PRINT#1,", "PRINT") == expected, new
        # string literals lose their non-ASCII characters only: every numeric field stays
        old_strings = _strings(_statement(old_code))
        assert _strings(new_code) == [_ascii(s) for s in old_strings], new
        assert [FIELD.findall(s) for s in _strings(new_code)] == \
               [FIELD.findall(s) for s in old_strings]
    assert sum(ln.endswith(" STOP") for ln in converted) == listing.count(" STOP")


def test_pcbasic_prints_sub_unit_numbers_as_zero():
    """The formatting rule the comparison allows for (the port rounds these: 0.001, 0.01)."""
    with pcbasic.Session(output_streams=[io.BytesIO()], input_streams=[]) as s:
        assert s.execute('PRINT USING "#.###";.0006;.00099;.0012').strip() == "0.0000.0000.001"
        assert s.execute('PRINT USING "###.##";.0075;.015').strip() == "0.00  0.02"


# --- the printouts -----------------------------------------------------------------------------

def test_pcbasic_prints_the_same_rows(comparison):
    expected, printed = comparison.headers
    assert printed == expected, "PC-BASIC printed lines that are neither rows nor headers"
    for table, (port, got) in comparison.rows.items():
        assert len(got) == len(port), f"{comparison.program} {table}: {len(got)} rows in " \
                                      f"PC-BASIC, {len(port)} in the port"
        assert len(got) > 0


def test_every_field_agrees_to_the_last_printed_digit(comparison):
    print(comparison.summary())
    differs = [e for e in comparison.examples if e[-1] == "differs"]
    assert not differs, f"{len(differs)} fields differ by more than one unit, e.g. {differs[:5]}"
    for table, bound in MAX_ONE_UNIT[comparison.program].items():
        n = comparison.count("one unit", table)
        assert n <= bound, (f"{comparison.program} {table}: {n} fields one unit off, more than "
                            f"{bound}\n{comparison.summary()}")


def test_a_kept_printout_is_served_only_for_the_same_listing(tmp_path, monkeypatch):
    """run_in_pcbasic(cache=True): the emulator runs once per listing; another listing
    (one constant changed) runs again."""
    monkeypatch.setattr(basic, "pcbasic_cache_dir", lambda: tmp_path / "kept")
    runs = []

    def emulator(program, workdir):
        runs.append(program)
        return f"printout {len(runs)}\n"
    monkeypatch.setattr(basic, "_run_in_pcbasic", emulator)
    first = basic.run_in_pcbasic(basic.WROCKET_BAS, tmp_path, cache=True)
    again = basic.run_in_pcbasic(basic.WROCKET_BAS, tmp_path, cache=True)
    assert first == again == "printout 1\n" and len(runs) == 1
    changed = basic.WROCKET_BAS.replace("T0=300", "T0=301")
    assert changed != basic.WROCKET_BAS
    assert basic.run_in_pcbasic(changed, tmp_path, cache=True) == "printout 2\n"
    assert basic.run_in_pcbasic(basic.WROCKET_BAS, tmp_path) == "printout 3\n"   # no cache
