"""Verification and validation: every comparison the book makes, as one catalogue (chapter 15).

Each entry of the catalogue is a small *check*: a function, registered with :func:`check`,
that calls the same package functions the chapters and the tests call, compares two things
and returns one or more :class:`Row`.  Nothing physical is computed here that the package
does not compute; the only numbers typed in are tolerances and the chapters' choice of
cases.  Expected values come from where the package holds them: the paper's printed readings
(``rocketbook.paper``), the peer model's published figures (``rocketbook.reference.asen2012``) and the
measured records (``rocketbook.measurements.data``).

A row says what is compared with what, the tolerance (a number and its meaning), the result
(the number obtained, computed when the catalogue is evaluated), a verdict from
:data:`VERDICTS`, and where the book shows it (:func:`link`).  A verdict of
``differs — explained`` needs a *computed* explanation (a second comparison that holds);
without one a difference is ``differs — not explained``.  A check that cannot run raises:
nothing is skipped silently.  The one exception is a check that ``requires`` a module
(:func:`check`), which is left out while that module does not exist (the wind-tunnel drag
band, ``rocketbook.measurements.tunnel``); :func:`missing_optional` lists what was left out, so a page can
say so.

    rows = evaluate()                 # or evaluate(groups=["readings", "ports"])
    print(markdown_table(rows))
    counts(rows)["verdict"]           # rows per verdict; counts(rows)["area"] per area

Adding a row: write a function returning ``Row``s (use :func:`row`), decorate it with
``@check(area, group)``, and give it a link to where a chapter shows the comparison.

The catalogue's modules: ``registry`` (areas, verdicts, rows, evaluation, the table, links)
and one module of checks per area, registered in the order the table lists them:
``readings_and_ports``, ``closed_forms``, ``convergence``, ``references``, ``measurements``.
"""
# the check modules register their checks when imported, in the table's order
from rocketbook.validation.vv import (readings_and_ports, closed_forms, convergence,  # noqa: F401
                                      references, measurements)
from rocketbook.validation.vv.registry import (AGREES, AREAS, BOOK_DIR, CHECKS, CLOSED,
                                               CONVERGENCE, EXPLAINED, MEASUREMENTS, PORTS,
                                               READINGS, REFERENCES, UNEXPLAINED, VERDICTS,
                                               Row, check, counts, evaluate, groups, headings,
                                               link, markdown_table, missing_optional, row,
                                               slug, within)
from rocketbook.validation.vv.readings_and_ports import water_readings

__all__ = ["AGREES", "AREAS", "BOOK_DIR", "CHECKS", "CLOSED", "CONVERGENCE", "EXPLAINED",
           "MEASUREMENTS", "PORTS", "READINGS", "REFERENCES", "UNEXPLAINED", "VERDICTS", "Row",
           "check", "counts", "evaluate", "groups", "headings", "link", "markdown_table",
           "missing_optional", "row", "slug", "water_readings", "within"]
