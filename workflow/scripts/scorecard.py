"""Score every stage's reproduced values against the published ones; write the ledger."""

from pipeline import latex, scoring
from pipeline.io import atomic_write_text

sm = snakemake  # noqa: F821  (injected by Snakemake)

# Per stage, its rule's files, then those of its sub-studies with rules of their own.
stages = sm.params.stages
reproduced = [sm.params.reproduced[stage] for stage in stages]
ledgers = [sm.params.ledgers[stage] for stage in stages]
# rows, not frames: this job is on every rebuild's path, and pandas would cost it 0.4 s
seeds = scoring.read_seed_names(sm.input.seeds)
card, ledger = scoring.collect_rows(stages, sm.input.published, reproduced, ledgers, seeds)
scoring.write_outputs(card, ledger, sm.output.csv, sm.output.ledger, sm.output.counts)
summary = scoring.summary_line(card)
atomic_write_text(sm.output.summary, summary + "\n")

# Only the rows that do not match are coloured: a colour switch in each of some 1200 match rows
# cost 0.1 s of every pdflatex pass.
status_colour = {"explained": "blue!70!black", "mismatch": "red!75!black"}


def status_cell(status):
    if status not in status_colour:
        return status
    return rf"\textcolor{{{status_colour[status]}}}{{{status}}}"


def breakable(text):
    """Escaped text that may break after '_', '-' and '.' (ids and locations are long)."""
    out = latex.escape(text)
    for mark in (r"\_", "-", ".", "/"):
        out = out.replace(mark, mark + r"\allowbreak{}")
    return out


def number(value):
    return "--" if value != value else latex.number_tex(f"{value:.6g}")


def percent(value):
    return "--" if value != value else latex.number_tex(f"{100 * value:.3g}")


# The PDF lists the rows that are not matches; every row is in scorecard.csv and the HTML page.
not_matched = [row for row in card if row["status"] != "match"]
atomic_write_text(
    sm.output.tex,
    latex.records_table_tex(
        not_matched,
        columns=[
            "id",
            "location",
            "quantity",
            "unit",
            "published",
            "reproduced",
            "rel_error",
            "status",
            "prediction",
        ],
        headers={
            "id": "id",
            "location": "where",
            "quantity": "quantity",
            "unit": "unit",
            "published": "published",
            "reproduced": "reproduced",
            "rel_error": r"error (\%)",
            "status": "status",
            "prediction": "prediction",
        },
        formats={
            "id": breakable,
            "location": breakable,
            "quantity": breakable,
            "unit": latex.unit_tex,
            "published": lambda v: latex.escape(v),
            "reproduced": number,
            "rel_error": percent,
            "status": status_cell,
            "prediction": breakable,
        },
        # Fixed widths (ragged-right text, flush-right numbers): a longtable keeps natural column
        # widths in the .aux, and a value that widened one would cost every rebuild a second pass.
        align="".join(
            [
                latex.fixed_column(1.9),
                latex.fixed_column(1.9),
                latex.fixed_column(1.8),
                latex.fixed_column(1.1),
                latex.fixed_column(1.6, "r"),
                latex.fixed_column(1.8, "r"),
                latex.fixed_column(1.2, "r"),
                latex.fixed_column(1.3),
                latex.fixed_column(1.8),
            ]
        ),
        caption=r"\ScorecardRowsCaption",  # the words: paper/sections/appendices.tex
        label="tab:scorecard",
        longtable=True,
        size=r"\scriptsize\setlength{\tabcolsep}{3pt}",
    ),
)
atomic_write_text(
    sm.output.by_stage,
    latex.records_table_tex(
        scoring.stage_counts(card),
        columns=["stage", *scoring.STATUSES],
        align="l" + "r" * len(scoring.STATUSES),
        caption=r"\ScorecardByStageCaption",  # the words: paper/sections/appendices.tex
        label="tab:scorecard-by-stage",
        formats={s: "{:d}" for s in scoring.STATUSES},
    ),
)

entries = []
for row in ledger:
    entries.append(
        "\n".join(
            [
                rf"\item[{latex.escape(row['id'])}] \textbf{{{latex.escape(row['topic'])}}}"
                rf" (stage {latex.escape(row['stage'])})\\",
                rf"\emph{{Source:}} {latex.escape(row['source_says'])}\\",
                rf"\emph{{Finding:}} {latex.escape(row['finding'])}\\",
                rf"\emph{{Evidence (this run):}} {latex.escape(row['evidence'])}",
            ]
        )
    )
body = "\n".join(entries) if entries else r"\item[--] No entries."
atomic_write_text(sm.output.ledger_tex, "\\begin{description}\n" + body + "\n\\end{description}\n")

counts = scoring.status_counts(card)
latex.write_macros(
    sm.output.macros,
    "Score",
    {
        "Match": counts["match"],
        "Explained": counts["explained"],
        "Mismatch": counts["mismatch"],
        "Total": len(card),
        "Ledger": len(ledger),
    },
)
