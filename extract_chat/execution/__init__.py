"""Running a planned motion: a small backend interface and one module per backend.

`backend.py` holds the interface (progress, report, stop signal, confirmation request);
`sim.py` runs the plan in a MuJoCo physics simulation; `xarm.py` streams it to a real
UFACTORY xArm. Nothing here imports the dialogue, the UI, recording or the CLI: they
call in, pass a confirmation callable and a stop signal, and read the report.
"""

BACKENDS = ("sim", "xarm")
"""Backend names, in the order `--backend` lists them; `sim` is the default. (Here, free
of imports, so the CLI can list them without loading any backend.)"""
