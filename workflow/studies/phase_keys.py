"""The keys of the `phase` block that only the surface-requirements study reads (rule
phase_requirements), declared once: the stage's main rule is passed the block without them, so
a requirement change re-runs the requirements alone. Plain data: the Snakefile imports it."""

# block key -> the study's name of the limit
REQUIREMENT_KEYS = {
    "requirement_gain_loss_db": "gain_loss_db",
    "requirement_sidelobe_db": "sidelobe_db",
}
