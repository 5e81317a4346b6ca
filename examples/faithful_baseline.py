"""Claim f's faithful baseline: run the gain rule and the noise scan of the three controllers (the report's scan
settings, tethered_sim.paper.faithful and .scans), print the tables.

    .venv/bin/python examples/faithful_baseline.py

`tethered-sim cases` runs the same settings and measures claim f's faithful rows on them.
"""
from tethered_sim.config import load_config
from tethered_sim.paper import faithful, report

settle = load_config()["metrics"]["settle_time"]
names = {name for name, *_ in faithful.rule_settings()} | {s.name for s in report.scan_settings() if s.scan == "noise"}
rows = report.run_scans(settle, only=names)
pick = faithful.choose(faithful.rule_rows(report.scan_figures(rows)))
print("\n".join(faithful.rule_markdown(faithful.rule_rows(report.scan_figures(rows)), pick)))
print("\n".join(faithful.noise_levels_markdown(faithful.noise_levels([r for r in rows if r["scan"] == "noise"]), pick)))
print(faithful.consistency(pick) or f"the f runs' w_p = {faithful.FAITHFUL_W_P:g} is the rule's outcome")
