"""Snapshot tests for any GL program: render it headless, compare with a reference PNG, report.

`plugin.py` is the pytest plugin (the `gl_snapshot` fixture, registered by the package's `pytest11`
entry point), `app/cli/snapshot.py` the command; both use the same pieces: `program.py` renders,
`tolerance.py` compares, `book.py` keeps the references, `report.py` writes the HTML report.
Nothing here imports GL until a check renders: the plugin loads in every pytest run.
"""
