"""The report on a results directory, in three steps: load (files → records), compute (records → figures),
render (figures → markdown and PNG plots). make_report.py composes them, one section at a time."""
