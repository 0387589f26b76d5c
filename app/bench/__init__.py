"""Benchmarks measured side by side in one process: the harness, the table of suites (`suites`) and one
module per suite."""
