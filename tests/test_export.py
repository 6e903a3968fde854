"""rl/export.py promises a runner's policy as two files, <tag>_policy.pt (TorchScript) and
<tag>_policy.onnx, in a folder it makes: the ONNX one self-contained (weights inside, no `.data` file
beside it), named as the model names its inputs and outputs, written without console output; both
hold the normaliser's statistics as they are at export, and exporting leaves the training policy
as it was. (That the exports give the torch policy's actions is tests/test_train_play.py's.)"""

import copy
import os
import shutil

import numpy as np
import onnx
import onnxruntime
import pytest
import torch

from humanoid_gym.rl.export import export_onnx, export_policy


@pytest.fixture(scope="module")
def runner(h1_walking_env):
    from humanoid_gym.utils import task_registry

    runner, _ = task_registry.make_alg_runner(h1_walking_env, "h1_walking", log_root=None)
    return runner


def obs_batch(runner, n, seed=0):
    size = runner.exportable_policy().get_dummy_inputs()[0].shape[1]
    return torch.randn(n, size, generator=torch.Generator().manual_seed(seed))


def onnx_actions(path, obs):
    session = onnxruntime.InferenceSession(path)
    name = session.get_inputs()[0].name
    # the graph is exported at batch size 1
    return np.concatenate([session.run(None, {name: obs[i:i + 1].numpy()})[0] for i in range(len(obs))])


def test_export_policy_writes_the_tagged_pair_into_a_new_folder_quietly(runner, tmp_path, capsys):
    out = tmp_path / "run" / "exported"  # neither folder exists yet
    capsys.readouterr()
    written = export_policy(runner, str(out), "model_7")
    assert written == {"jit": str(out / "model_7_policy.pt"), "onnx": str(out / "model_7_policy.onnx")}
    assert sorted(os.listdir(out)) == ["model_7_policy.onnx", "model_7_policy.pt"]  # no .data beside it
    assert capsys.readouterr().out == ""  # rsl_rl's dynamo exporter prints its progress


def test_the_onnx_file_carries_its_weights_and_the_model_s_names(runner, tmp_path):
    model = runner.exportable_policy()
    path = export_onnx(model, str(tmp_path / "a" / "p.onnx"))
    graph = onnx.load(path, load_external_data=False).graph
    assert graph.initializer and all(t.data_location != onnx.TensorProto.EXTERNAL for t in graph.initializer)
    assert [i.name for i in graph.input] == model.input_names
    assert [o.name for o in graph.output] == model.output_names
    # the file alone, moved elsewhere, still runs and gives the TorchScript export's actions
    alone = tmp_path / "elsewhere" / "p.onnx"
    alone.parent.mkdir()
    shutil.move(path, alone)
    jit_path = export_policy(runner, str(tmp_path / "b"), "t")["jit"]
    obs = obs_batch(runner, 4)
    with torch.no_grad():
        expected = torch.jit.load(jit_path)(obs).numpy()
    np.testing.assert_allclose(onnx_actions(str(alone), obs), expected, rtol=1e-4, atol=1e-5)


def test_the_exports_take_the_normaliser_as_it_is_and_leave_the_training_policy_alone(runner, tmp_path):
    actor = runner.alg.get_policy()
    normalizer = actor.obs_normalizer
    kept = copy.deepcopy(normalizer.state_dict())
    obs = obs_batch(runner, 3, seed=1)
    try:
        outputs = []
        for step in range(2):
            if step:  # statistics the training has moved since the first export
                normalizer._mean.normal_(0, 1, generator=torch.Generator().manual_seed(2))
                normalizer._std.uniform_(0.5, 2.0, generator=torch.Generator().manual_seed(3))
            actor.train()
            state = copy.deepcopy(actor.state_dict())
            written = export_policy(runner, str(tmp_path / str(step)), "m")
            # still training, unchanged, in place: an export is a copy of the policy
            assert actor.training and all(m.training for m in actor.modules())
            assert all(torch.equal(v, state[k]) for k, v in actor.state_dict().items())
            actor.eval()
            with torch.no_grad():
                expected = actor({"policy": obs}).numpy()
                jit = torch.jit.load(written["jit"])(obs).numpy()
            np.testing.assert_allclose(jit, expected, rtol=1e-5, atol=1e-5)
            np.testing.assert_allclose(onnx_actions(written["onnx"], obs), expected, rtol=1e-4, atol=1e-4)
            outputs.append(expected)
        assert not np.allclose(outputs[0], outputs[1], atol=1e-3)  # the statistics reached the export
    finally:
        normalizer.load_state_dict(kept)
        actor.train()
