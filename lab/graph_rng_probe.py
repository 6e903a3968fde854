"""GPU probe: which part of the env step breaks torch's RNG inside a whole-step CUDA graph.

    python lab/graph_rng_probe.py      # on a CUDA machine; prints one line per case

Cases: torch.rand alone in torch.cuda.graph on a side stream; the same after a warp kernel recorded
with wp.ScopedCapture(external=True) on that stream; the env's CapturedStep with the traceback kept.
"""

import traceback
from types import SimpleNamespace

import torch
import warp as wp


@wp.kernel
def _add_one(a: wp.array(dtype=wp.float32)):
    i = wp.tid()
    a[i] = a[i] + 1.0


def case(name, body):
    side = torch.cuda.Stream()
    side.wait_stream(torch.cuda.current_stream())
    g = torch.cuda.CUDAGraph()
    try:
        with torch.cuda.graph(g, stream=side):
            out = body(side)
        g.replay()
        torch.cuda.synchronize()
        print(f"{name}: ok {float(out.sum()):.3f}")
    except Exception as e:
        print(f"{name}: FAILED {type(e).__name__}: {str(e).splitlines()[0]}")


def torch_only(side):
    return torch.rand(16, device="cuda")


buf = wp.zeros(16, dtype=wp.float32, device="cuda:0")
wp.launch(_add_one, dim=16, inputs=[buf], device="cuda:0")  # compile outside capture


def warp_then_torch(side):
    with wp.ScopedCapture(stream=wp.stream_from_torch(side), external=True):
        wp.launch(_add_one, dim=16, inputs=[buf], device="cuda:0")
    return torch.rand(16, device="cuda")


def warp_stream_then_torch(side):
    with wp.ScopedStream(wp.stream_from_torch(side)):
        wp.launch(_add_one, dim=16, inputs=[buf], device="cuda:0")
    return torch.rand(16, device="cuda")


from humanoid_gym.sim import simulator  # noqa: E402
from humanoid_gym.utils import task_registry  # noqa: E402

orig = simulator.CapturedStep._capture


def loud_capture(self, x):
    self._input = x.clone()
    graph = torch.cuda.CUDAGraph()
    try:
        with self.sim.torch_stream_capture(graph):
            self.fn(self._input)
        self.graph = graph
        print("env step: captured")
    except Exception:
        print("env step: FAILED\n" + "".join(traceback.format_exc().splitlines(True)[-40:]))
        self.enabled = False


simulator.CapturedStep._capture = loud_capture
cfg, _ = task_registry.get_cfgs("h1_walking")
cfg.sim.capture_env_step = True
env, _ = task_registry.make_env("h1_walking", SimpleNamespace(num_envs=64, device="cuda:0", seed=3), cfg)
try:
    for _ in range(6):
        env.step(torch.zeros(64, env.num_actions, device="cuda:0"))
    print("captured:", env.step_graph.captured)
except Exception as e:  # the step after a failed capture
    print(f"env step after the capture: {type(e).__name__}: {e}")

# last: a capture that fails leaves torch's generator in capture mode, and every later draw fails
case("torch.rand alone", torch_only)
case("warp external capture, then torch.rand", warp_then_torch)


with wp.ScopedCapture() as cap:  # recorded by warp alone, before the torch capture
    wp.launch(_add_one, dim=16, inputs=[buf], device="cuda:0")


def warp_graph_in_torch_graph(side):
    a = torch.rand(16, device="cuda")
    wp.capture_launch(cap.graph, stream=wp.stream_from_torch(side))
    return a + torch.rand(16, device="cuda")


case("a warp graph launched inside the torch graph", warp_graph_in_torch_graph)
case("warp on the torch stream (no warp capture), then torch.rand", warp_stream_then_torch)
