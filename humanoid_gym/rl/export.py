"""Export a trained actor (normaliser + network + deterministic head) to TorchScript and ONNX."""

from __future__ import annotations

import os

import torch


def export_jit(actor, path: str) -> str:
    model = actor.as_jit().to("cpu").eval()
    scripted = torch.jit.script(model)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    scripted.save(path)
    return path


def export_onnx(actor, path: str) -> str:
    """One self-contained .onnx file (the legacy exporter; the dynamo one splits out the weights)."""
    model = actor.as_onnx(verbose=False).to("cpu").eval()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    torch.onnx.export(
        model,
        model.get_dummy_inputs(),
        path,
        export_params=True,
        opset_version=18,
        input_names=model.input_names,
        output_names=model.output_names,
        dynamo=False,
    )
    return path
