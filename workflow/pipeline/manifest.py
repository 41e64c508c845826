"""The build's artefacts as a committed manifest of sha256 hashes: a gate across commits.

``tests/expected/artefacts.sha256`` holds one ``sha256  path`` line per artefact of the shipped
build (paths under ``results/``, sorted): every CSV, JSON, LaTeX macro and table file, the
scorecard page, the figures' PDFs (written byte for byte the same on any machine:
``pipeline.figures``), and the text of the report (``report/report.pdf:text``, extracted by
poppler's ``pdftotext``; the PDF's bytes carry its date). A build whose artefacts differ from the
manifest fails the gate, and the message names every changed, added and missing artefact. The
manifest changes only on purpose (``make manifest-expect``), so that the diff of the commit that
changes an artefact shows which ones.

Left out: what is not a result (logs, benchmarks, the bench's and mutation runs' records, the
report's LaTeX working files and preamble format, the copy of the last good build and its list)
and writers' temporary files. Three artefacts carry, besides their content, the commit they are
built from or its date: the provenance table (``report/provenance.tex``), its JSON
(``report/provenance.json``) and the report's text (the title page's date, the provenance
appendix's commit). Those values are replaced by a placeholder before hashing (``NORMALISATIONS``),
each rule required to find its value exactly once, so that a changed layout stops the gate
rather than hiding the value or anything beside it.

    python workflow/pipeline/manifest.py check RESULTS MANIFEST   (make check-manifest)
    python workflow/pipeline/manifest.py write RESULTS MANIFEST   (make manifest-expect)

Run as a script by make: it imports nothing of the pipeline package.
"""

from __future__ import annotations

import hashlib
import os
import re
import subprocess
import sys
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

# Artefacts by the end of their name; the report's PDF is covered by its text instead.
ARTEFACT_SUFFIXES = (".csv", ".json", ".tex", ".html", ".pdf")
REPORT_PDF = "report/report.pdf"
REPORT_TEXT = f"{REPORT_PDF}:text"
# Directories under results/ that hold no result: logs, timings, LaTeX's working files and
# format, the copies of the last good build (a link and the two directories it alternates
# between), the bench's and the mutation runs' records.
EXCLUDED_DIRS = (
    "logs",
    "benchmarks",
    "bench",
    "mutation",
    "report/build",
    "report/format",
    "last-good",
)
EXCLUDED_DIR_PREFIXES = (".last-good",)
SHORT_HASH = 12  # digits of a hash shown in the gate's messages

_MONTH = "January|February|March|April|May|June|July|August|September|October|November|December"


class ManifestError(RuntimeError):
    """An artefact that the manifest cannot hash as it expects (a normalisation that does not
    find its value exactly once, a report whose text cannot be extracted)."""


@dataclass(frozen=True)
class Normalisation:
    """A value that changes with every commit, in one artefact: the named group ``value`` of
    ``pattern`` (a multi-line regular expression) is replaced by ``<name>``; the pattern must
    match exactly once (on the first page only, for ``first_page_only``: pages end at form
    feeds in pdftotext's output)."""

    path: str
    name: str
    pattern: re.Pattern[str]
    first_page_only: bool = False


NORMALISATIONS = (
    Normalisation(
        "report/provenance.json", "commit", re.compile(r'^  "commit": "(?P<value>[^"\n]*)",$', re.M)
    ),
    Normalisation(
        "report/provenance.tex",
        "commit",
        re.compile(r"^git commit & \\texttt\{\\detokenize\{(?P<value>[^}\n]*)\}\} \\\\$", re.M),
    ),
    # \today of the title page, set from SOURCE_DATE_EPOCH (the commit's date)
    Normalisation(
        REPORT_TEXT,
        "date",
        re.compile(rf"^(?P<value>(?:{_MONTH}) [0-9]{{1,2}}, [0-9]{{4}})$", re.M),
        first_page_only=True,
    ),
    # the provenance appendix's first row: its label, then its value on the next line
    Normalisation(REPORT_TEXT, "commit", re.compile(r"^git commit\n(?P<value>[^\n]+)$", re.M)),
)


def normalise(path: str, text: str, rules: Iterable[Normalisation] = NORMALISATIONS) -> str:
    """``text`` of the artefact ``path`` with each value that a rule for ``path`` names replaced
    by its placeholder; every other character kept. Raises ManifestError when a rule does not
    match exactly once."""
    for rule in rules:
        if rule.path != path:
            continue
        scope = text.split("\f", 1)[0] if rule.first_page_only else text
        matches = list(rule.pattern.finditer(scope))
        if len(matches) != 1:
            where = " on the first page" if rule.first_page_only else ""
            raise ManifestError(
                f"{path}: the {rule.name} line{where} matched {len(matches)} times, not once "
                f"(pattern {rule.pattern.pattern!r}); update pipeline.manifest.NORMALISATIONS"
            )
        start, end = matches[0].span("value")
        text = f"{text[:start]}<{rule.name}>{text[end:]}"
    return text


def is_temporary(name: str) -> bool:
    """A writer's temporary file: ``.name.XXXX.tmp`` (text writers), ``.name.tmp.pdf``
    (figures), ``report.pdf.tmp`` (the report rule)."""
    return name.endswith(".tmp") or (name.startswith(".") and ".tmp" in name)


def is_excluded_dir(relative: str) -> bool:
    """Whether the directory ``relative`` (to results/, POSIX separators) holds no artefact."""
    top = relative.split("/", 1)[0]
    return relative in EXCLUDED_DIRS or top.startswith(EXCLUDED_DIR_PREFIXES)


def is_artefact(relative: str) -> bool:
    """Whether the file ``relative`` (to results/, in a directory not excluded) is hashed."""
    name = relative.rsplit("/", 1)[-1]
    return name.endswith(ARTEFACT_SUFFIXES) and not is_temporary(name)


def artefact_paths(results: Path) -> list[str]:
    """The artefacts under ``results``, relative POSIX paths, sorted; links are not followed."""
    found = []
    for directory, subdirectories, files in os.walk(results):
        here = Path(directory).relative_to(results).as_posix()
        prefix = "" if here == "." else f"{here}/"
        subdirectories[:] = [d for d in subdirectories if not is_excluded_dir(prefix + d)]
        found += [prefix + f for f in files if is_artefact(prefix + f)]
    return sorted(found)


def sha256_text(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def pdf_text(path: Path) -> str:
    """The text of a PDF as poppler's pdftotext extracts it (UTF-8, pages ending in form
    feeds)."""
    try:
        proc = subprocess.run(
            ["pdftotext", "-enc", "UTF-8", str(path), "-"],
            capture_output=True,
            check=False,
        )
    except FileNotFoundError as error:
        raise ManifestError(
            "pdftotext not found (poppler-utils): run `make poppler` as root, or "
            "`apt-get install --no-install-recommends poppler-utils`"
        ) from error
    if proc.returncode != 0:
        raise ManifestError(f"pdftotext {path} failed: {proc.stderr.decode(errors='replace')}")
    return proc.stdout.decode("utf-8")


def artefact_hashes(
    results: str | Path, extract_text: Callable[[Path], str] = pdf_text
) -> dict[str, str]:
    """sha256 of every artefact under ``results`` by its path, normalised where a rule says;
    the report's PDF by its text (``extract_text``), under ``REPORT_TEXT``."""
    results = Path(results)
    normalised = {rule.path for rule in NORMALISATIONS}
    hashes = {}
    for relative in artefact_paths(results):
        path = results / relative
        if relative == REPORT_PDF:
            hashes[REPORT_TEXT] = sha256_text(normalise(REPORT_TEXT, extract_text(path)))
        elif relative in normalised:
            text = path.read_text(encoding="utf-8")
            hashes[relative] = sha256_text(normalise(relative, text))
        else:
            hashes[relative] = hashlib.sha256(path.read_bytes()).hexdigest()
    return hashes


def manifest_text(hashes: Mapping[str, str]) -> str:
    """The manifest's lines, ``sha256  path``, sorted by path."""
    return "".join(f"{hashes[path]}  {path}\n" for path in sorted(hashes))


_LINE = re.compile(r"^(?P<hash>[0-9a-f]{64})  (?P<path>\S.*)$")


def parse_manifest(text: str) -> dict[str, str]:
    """Path -> sha256 of a manifest's text; refuses a malformed line and a repeated path."""
    hashes: dict[str, str] = {}
    for number, line in enumerate(text.splitlines(), start=1):
        match = _LINE.match(line)
        if match is None:
            raise ManifestError(f"manifest line {number} is not `sha256  path`: {line!r}")
        if match["path"] in hashes:
            raise ManifestError(f"manifest line {number} repeats {match['path']}")
        hashes[match["path"]] = match["hash"]
    return hashes


@dataclass(frozen=True)
class Differences:
    """How a build's artefacts differ from the manifest: (path, expected hash, found hash) for
    each changed one, (path, hash) for those added and missing, each sorted by path."""

    changed: list[tuple[str, str, str]] = field(default_factory=list)
    added: list[tuple[str, str]] = field(default_factory=list)
    missing: list[tuple[str, str]] = field(default_factory=list)

    def __bool__(self) -> bool:
        return bool(self.changed or self.added or self.missing)


def compare(expected: Mapping[str, str], found: Mapping[str, str]) -> Differences:
    """The artefacts whose hash changed, those not in ``expected`` and those not ``found``."""
    common = sorted(expected.keys() & found.keys())
    return Differences(
        changed=[(p, expected[p], found[p]) for p in common if expected[p] != found[p]],
        added=[(p, found[p]) for p in sorted(found.keys() - expected.keys())],
        missing=[(p, expected[p]) for p in sorted(expected.keys() - found.keys())],
    )


def report_lines(differences: Differences) -> list[str]:
    """One line per differing artefact, under a heading per kind, hashes shortened."""

    def short(digest: str) -> str:
        return digest[:SHORT_HASH]

    lines = []
    if differences.changed:
        lines.append(f"{len(differences.changed)} changed:")
        lines += [f"  {p}  {short(a)} -> {short(b)}" for p, a, b in differences.changed]
    if differences.added:
        lines.append(f"{len(differences.added)} added (not in the manifest):")
        lines += [f"  {p}  {short(h)}" for p, h in differences.added]
    if differences.missing:
        lines.append(f"{len(differences.missing)} missing (in the manifest, not built):")
        lines += [f"  {p}  {short(h)}" for p, h in differences.missing]
    return lines


def main(argv: Sequence[str], extract_text: Callable[[Path], str] = pdf_text) -> int:
    """The command line; ``extract_text`` gives the report PDF's text."""
    if len(argv) != 3 or argv[0] not in ("check", "write"):
        print(__doc__, file=sys.stderr)
        return 2
    command, results, manifest = argv
    if not (Path(results) / REPORT_PDF).is_file():
        print(f"artefact manifest: no {REPORT_PDF} under {results}: build first", file=sys.stderr)
        return 2
    try:
        found = artefact_hashes(results, extract_text)
    except ManifestError as error:
        print(f"artefact manifest: {error}", file=sys.stderr)
        return 1
    if command == "write":
        Path(manifest).parent.mkdir(parents=True, exist_ok=True)
        Path(manifest).write_text(manifest_text(found), encoding="utf-8")
        print(f"artefact manifest: wrote {len(found)} artefacts to {manifest}")
        return 0
    differences = compare(parse_manifest(Path(manifest).read_text(encoding="utf-8")), found)
    if differences:
        print(f"artefact manifest: {results} differs from {manifest}:", file=sys.stderr)
        for line in report_lines(differences):
            print(f"  {line}", file=sys.stderr)
        print(
            "  (changed on purpose? run `make manifest-expect` and commit the manifest with the "
            "change)",
            file=sys.stderr,
        )
        return 1
    print(f"artefact manifest: {len(found)} artefacts as in {manifest}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
