"""Small helpers for writing REPORT.md: tables, figure links, numbers, and the check rows."""
from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from enum import Enum, auto
from pathlib import Path

PASS, FAIL, SHOWN, NOT_RUN = "PASS", "FAIL", "shown (not tested)", "not run"
ERROR = "error"  # the check raised; the report says so instead of stopping
CASES = Path(__file__).resolve().parents[2] / "docs" / "cases.md"  # where the cases are defined


class Reading(Enum):
    """What a failed check most likely means, as the report reads it (report.failure_reading)."""

    FRONT_FLANK = auto()  # two fronts differ most on their flanks
    BRANCH_ORDER = auto()  # the comb's branches fill in another order
    BRANCH_SPREAD = auto()  # three gates do not fill the comb faster or more evenly
    PRESSURE_RATIO = auto()  # the centre gate's pressure not above the side gates'
    RESOLUTION_FIELDS = auto()  # the fields of the two resolutions differ


@dataclass
class Check:
    """One row of the Checks table, and what the report makes of it if it fails (None: no
    reading)."""

    name: str
    value: str
    expected: str
    result: str  # PASS, FAIL, SHOWN or NOT_RUN
    reading: Reading | None = None

    def row(self):
        result = f"**{self.result}**" if self.result in (PASS, FAIL) else self.result
        return [self.name, self.value, self.expected, result]


def verdict(ok: bool) -> str:
    return PASS if ok else FAIL


def not_run(name: str, expected: str, missing: list[str]) -> Check:
    return Check(name, "not run: " + ", ".join(f"`{m}`" for m in missing), expected, NOT_RUN)


def table(headers: list[str], rows: list[list]) -> str:
    def cell(v):
        return str(v).replace("|", "\\|").replace("\n", " ")
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    lines += ["| " + " | ".join(cell(v) for v in r) + " |" for r in rows]
    return "\n".join(lines)


def image(path, base_dir, alt: str, width: str | None = None) -> str:
    """A figure link relative to the markdown file's folder; width (e.g. "49%") gives an HTML
    <img>, so that two figures can sit side by side."""
    rel = os.path.relpath(path, base_dir).replace(os.sep, "/")
    if width:
        return f'<img src="{rel}" alt="{alt}" width="{width}">'
    return f"![{alt}]({rel})"


def link(path, base_dir, text: str, fragment: str = "") -> str:
    """A link relative to the markdown file's folder, to `#fragment` in the file if given."""
    target = os.path.relpath(path, base_dir).replace(os.sep, "/")
    return f"[{text}]({target}{'#' + fragment if fragment else ''})"


def cases_link(base_dir, heading: str = "") -> str:
    """A link to docs/cases.md, at the given heading (its text, e.g. "Case 1: single gate")."""
    return link(CASES, base_dir, "docs/cases.md", heading_anchor(heading))


def heading_anchor(heading: str) -> str:
    """The anchor a markdown renderer gives a heading: lower case, punctuation dropped, spaces as
    hyphens ("Case 1: single gate" -> "case-1-single-gate")."""
    return re.sub(r"[^\w\- ]", "", heading.lower()).replace(" ", "-")


def num(v, digits: int = 3) -> str:
    """A number with `digits` significant digits (no exponent for ordinary magnitudes)."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    v = float(v)
    if v == 0:
        return "0"
    mag = math.floor(math.log10(abs(v)))
    if -3 <= mag < 6:
        decimals = max(0, digits - 1 - mag)
        return f"{v:.{decimals}f}"
    return f"{v:.{digits - 1}e}"


def pct(v, digits: int = 2) -> str:
    """A fraction as a percentage: 0.0123 -> '1.23 %'."""
    if v is None or not math.isfinite(v):
        return "n/a"
    return f"{100 * v:.{digits}f} %"


def seconds(v) -> str:
    if v is None or not math.isfinite(v):
        return "n/a"
    if v >= 3600:
        return f"{v / 3600:.1f} h"
    if v >= 120:
        return f"{v / 60:.0f} min"
    return f"{v:.3g} s"


def kpa(v_pa) -> str:
    return "n/a" if v_pa is None or not math.isfinite(v_pa) else f"{num(v_pa * 1e-3)} kPa"
