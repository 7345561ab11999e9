"""Sweeps: methods x seeds training runs and their evaluations as Ray tasks (``sesn sweep``),
with a resumable index that ``sesn report`` turns into the paper's tables and figures."""
