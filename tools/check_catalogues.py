"""Check the Japanese edition's catalogues (book/locales/ja/LC_MESSAGES/*.po).

    python tools/check_catalogues.py [PO ...]      (default: every catalogue)

A message is wrong when it is untranslated, fuzzy, or when its translation's markup differs
from the English: MyST roles ({glue:text}`..`, {eq}`..`, {doc}`..`, {cite:p}`..` identical;
{ref}/{numref} the same target), display $$..$$ and inline $..$ mathematics identical (as a
multiset), inline code identical, and ** paired. A translator runs it after editing; the
tests (tests/test_japanese.py) run it too. Exit status 1 when anything is wrong.
"""
from __future__ import annotations

import re
import sys
from collections import Counter
from pathlib import Path

LOCALE_DIR = Path(__file__).resolve().parent.parent / "book" / "locales" / "ja" / "LC_MESSAGES"

_ROLE = re.compile(r"\{([\w:-]+)\}`([^`]*)`")
_MATH2 = re.compile(r"\$\$.*?\$\$", re.S)
_MATH1 = re.compile(r"(?<![\\$])\$(?!\$)(.+?)(?<![\\$])\$")
_CODE = re.compile(r"``?([^`]+)``?")


def markup(text: str) -> dict:
    """The parts of a message a translation must keep."""
    roles = Counter()
    for name, body in _ROLE.findall(text):
        if name in ("ref", "numref", "doc"):
            target = re.search(r"<([^>]+)>\s*$", body)
            roles[(name, target.group(1) if target else body)] += 1
        else:
            roles[(name, body)] += 1
    rest = _ROLE.sub("", text)
    display = Counter(_MATH2.findall(rest))
    rest = _MATH2.sub("", rest)
    inline = Counter(_MATH1.findall(rest))
    code = Counter(_CODE.findall(_MATH1.sub("", rest)))
    return {"roles": roles, "display math": display, "inline math": inline, "code": code,
            "unpaired **": rest.count("**") % 2}


def problems(path: Path) -> tuple[int, list[str]]:
    """(messages, problems) of one catalogue; the header entry is not a message."""
    from babel.messages import pofile

    with open(path, "rb") as f:
        catalog = pofile.read_po(f)
    out, count = [], 0
    for m in catalog:
        if not m.id:
            continue
        count += 1
        where = f"{path.name}: {str(m.id)[:70]!r}"
        if not m.string:
            out.append(f"untranslated {where}")
        elif m.fuzzy:
            out.append(f"fuzzy {where}")
        else:
            en, ja = markup(str(m.id)), markup(str(m.string))
            out += [f"{name} differ {where}: {en[name]} vs {ja[name]}"
                    for name in en if en[name] != ja[name]]
    return count, out


def main(argv: list[str]) -> int:
    paths = [Path(a) for a in argv] or sorted(LOCALE_DIR.glob("*.po"))
    total, wrong = 0, []
    for path in paths:
        n, found = problems(path)
        total += n
        wrong += found
    print("\n".join(wrong))
    print(f"{len(paths)} catalogues, {total} messages, {len(wrong)} problems")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
