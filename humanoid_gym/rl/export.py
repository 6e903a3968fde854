"""Export a trained policy (normaliser + network + deterministic head) to TorchScript and ONNX.

TorchScript goes through rsl_rl's own `OnPolicyRunner.export_policy_to_jit`. ONNX is written here
because rsl_rl's exporter uses torch's dynamo path, which puts the weights in a second `.data`
file and prints its progress; one self-contained file is what a deployment tool wants. Both take
the model's `as_jit()` / `as_onnx()`, so every actor (MLP, blended, baselines) exports the same way;
DreamerV3's runner (rl/dreamer.py) gives its recurrent policy step to both in the same way.
"""

from __future__ import annotations

import os
import warnings

import torch


def export_policy(runner, out_dir: str, tag: str) -> dict:
    """<out_dir>/<tag>_policy.pt (TorchScript) and <tag>_policy.onnx of the runner's policy."""
    jit_name = f"{tag}_policy.pt"
    runner.export_policy_to_jit(out_dir, jit_name)
    onnx = export_onnx(runner.exportable_policy(), os.path.join(out_dir, f"{tag}_policy.onnx"))
    return {"jit": os.path.join(out_dir, jit_name), "onnx": onnx}


def export_onnx(model, path: str) -> str:
    """`model`: a runner's `exportable_policy()` (an actor's `as_onnx()`); one .onnx file with the
    weights inside."""
    model = model.to("cpu").eval()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with warnings.catch_warnings():
        # the tracer's notes on shape branches, which are fixed at the export's batch of 1
        warnings.simplefilter("ignore", torch.jit.TracerWarning)
        torch.onnx.export(model, model.get_dummy_inputs(), path, export_params=True, opset_version=18,
                          input_names=model.input_names, output_names=model.output_names, dynamo=False)
    return path


def export_policy_as_jit(actor_critic, path: str) -> str:
    """legged_gym's helper: <path>/policy_1.pt, the TorchScript of the policy (observation normaliser
    and actor) of `actor_critic`, a runner's `alg.actor_critic` (or `alg`)."""
    model = actor_critic.get_policy().as_jit().to("cpu")
    os.makedirs(path, exist_ok=True)
    out = os.path.join(path, "policy_1.pt")
    torch.jit.script(model).save(out)
    return out
