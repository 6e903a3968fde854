"""view.py: the viser server serves a page that a real headless browser draws the scene on."""

import io
import os
import shutil
import socket
import threading

import numpy as np
import pytest

from humanoid_gym.utils.cli import get_args

CHROMIUM = os.environ.get("HUMANOID_GYM_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
BROWSER_FLAGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run",
                 # WebGL on the CPU: without a GPU, Chromium only draws three.js through SwiftShader
                 "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
TIMEOUT_MS = 30_000  # every browser wait; the test as a whole ends within a few of these


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def screenshot_of_viewer(task: str, path: str | None = None, steps: int = 30, size=(960, 640)) -> np.ndarray:
    """Serve the viewer of the newest run of `task` on 127.0.0.1, open it in headless Chromium, let
    the policy run `steps` steps, and return (and optionally save) a screenshot as an RGB array."""
    import tempfile

    from PIL import Image
    from playwright.sync_api import sync_playwright

    from humanoid_gym.scripts import view

    args = get_args(argv=[f"--task={task}", "--device=cpu", "--load_run=-1", "--host=127.0.0.1",
                          f"--port={_free_port()}"], extra=view.EXTRA)
    viewer = view.open_viewer(args)
    loop = threading.Thread(target=viewer.run, daemon=True)
    loop.start()
    try:
        with sync_playwright() as p, tempfile.TemporaryDirectory() as profile:
            # a fresh profile each time: nothing from an earlier run, no first-run work
            browser = p.chromium.launch_persistent_context(
                profile, executable_path=CHROMIUM, headless=True, args=BROWSER_FLAGS, timeout=TIMEOUT_MS,
                viewport={"width": size[0], "height": size[1]})
            try:
                page = browser.new_page()
                page.goto(f"http://127.0.0.1:{viewer.port}", timeout=TIMEOUT_MS)
                page.wait_for_selector("canvas", state="visible", timeout=TIMEOUT_MS)
                # the scene arrives over the websocket after the page loads: let the robot move a while
                start = viewer.steps
                for _ in range(int(TIMEOUT_MS / 100)):
                    if viewer.steps >= start + steps:
                        break
                    page.wait_for_timeout(100)
                png = page.screenshot(timeout=TIMEOUT_MS)
            finally:
                browser.close()
    finally:
        viewer.stop()
        loop.join(timeout=10)  # the loop's last frame goes out before the server closes
        viewer.close()
    image = Image.open(io.BytesIO(png)).convert("RGB")
    if path is not None:
        image.save(path, optimize=True)
    return np.asarray(image)


@pytest.mark.skipif(CHROMIUM is None, reason="no Chromium on this machine (apt-get install chromium; or set HUMANOID_GYM_CHROMIUM)")
def test_viewer_page_draws_the_scene_in_a_headless_browser(logs_root):
    pytest.importorskip("playwright", reason="the browser test needs playwright (pip install -e '.[viewer]')")
    pytest.importorskip("viser", reason="the viewer needs viser (pip install -e '.[viewer]')")
    from humanoid_gym.scripts.train import train

    train(get_args(argv=["--task=h1_walking", "--num_envs=2", "--device=cpu", "--max_iterations=1"]))
    image = screenshot_of_viewer("h1_walking").astype(np.float64)
    h, w = image.shape[:2]
    canvas = image[h // 4 : 3 * h // 4, w // 4 : 3 * w // 5]  # the middle of the 3-D view: no panel, no notices
    assert canvas.std() > 5.0, "the screenshot is blank"
    colours = {tuple(c) for c in canvas.reshape(-1, 3)[::7].astype(int)}
    assert len(colours) > 50, f"only {len(colours)} colours: the scene was not drawn"


def test_the_blend_weight_panel_follows_a_blended_policy(logs_root, tmp_path, monkeypatch):
    """No browser: the panel's data is what the page plots; after a step it holds env 0's weights,
    and the goal's red spheres stand on env 0's wrist targets."""
    pytest.importorskip("viser", reason="the viewer needs viser (pip install -e '.[viewer]')")
    from test_task_train_play import stand_in_skill

    from humanoid_gym.scripts import view
    from humanoid_gym.scripts.train import train

    stand_in_skill("walking", 3, tmp_path / "skills" / "h1" / "walking.pt")
    stand_in_skill("reaching", 6, tmp_path / "skills" / "h1" / "reaching.pt")
    monkeypatch.setenv("HUMANOID_GYM_SKILLS", str(tmp_path / "skills"))
    train(get_args(argv=["--task=h1_farreach", "--num_envs=2", "--device=cpu", "--max_iterations=1"]))
    args = get_args(argv=["--task=h1_farreach", "--device=cpu", "--load_run=-1", "--host=127.0.0.1",
                          f"--port={_free_port()}"], extra=view.EXTRA)
    viewer = view.open_viewer(args)
    try:
        assert viewer.weights_plot is not None
        viewer.run(max_steps=3, realtime=False)
        joints, *weights = viewer.weights_plot.data
        assert len(joints) == viewer.env.num_actions and len(weights) == 2  # walking, reaching
        expected = viewer.policy.blend_weights[0].numpy()
        np.testing.assert_allclose(np.stack(weights), expected, rtol=1e-6)
        np.testing.assert_allclose(np.stack(weights).sum(axis=0), 1.0, rtol=1e-5)  # a softmax per joint
        targets = viewer.env.goal_markers()[0].numpy()
        np.testing.assert_allclose(np.stack([m.position for m in viewer.markers]), targets, rtol=1e-6)
    finally:
        viewer.stop()
        viewer.close()


def test_the_viewer_serves_this_machine_only_unless_told():
    """A policy viewer is not published to the network by default: --host=0.0.0.0 opens it."""
    from humanoid_gym.scripts import view

    assert get_args(argv=["--task=h1_walking"], extra=view.EXTRA).host == "127.0.0.1"
    assert get_args(argv=["--task=h1_walking", "--host=0.0.0.0"], extra=view.EXTRA).host == "0.0.0.0"


@pytest.mark.slow
def test_ctrl_c_ends_the_viewer_with_status_130(logs_root):
    pytest.importorskip("viser", reason="the viewer needs viser (pip install -e '.[viewer]')")
    import sys

    from humanoid_gym.scripts.train import train
    from tests.helpers import interrupt_after

    train(get_args(argv=["--task=h1_walking", "--num_envs=2", "--device=cpu", "--max_iterations=1"]))
    script = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "humanoid_gym", "scripts",
                          "view.py")
    code, out = interrupt_after([sys.executable, script, "--task=h1_walking", "--device=cpu", f"--port={_free_port()}"],
                                "viewing env 0", 60, env=dict(os.environ, PYTHONUNBUFFERED="1"))
    assert code == 130, out[-2000:]
    assert "interrupted after" in out and "Traceback" not in out
