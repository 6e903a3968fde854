"""Evaluation in one place, imported by the scripts, the registry and the runner:

    protocol.py    the paper and strict protocols as config edits, the terrain and walking-command flags (no torch)
    rollouts.py    the rollout loop and the paper's metrics (Error, success, Tilt, h, τ, P) per rollout and summed up
    tables.py      markdown, csv and LaTeX tables of evaluations, and the files evaluate.py and sim2sim.py write
    comparison.py  the paper's Table 1 of several runs (success, Error, feasibility per task and method)
    evaluator.py   training's periodic evaluation and the stop rule that reads it

It sits between rl/ (the runner evaluates and stops by it) and envs/ (it edits env configs and runs
env objects it is handed): .importlinter says so.
"""
