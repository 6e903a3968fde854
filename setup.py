from setuptools import find_packages, setup

setup(
    name="humanoid_gym",
    version="0.1.0",
    description="SkillBlender and SkillBench for humanoid whole-body loco-manipulation on MuJoCo Warp",
    # The robot models and shipped skills live in resources/ of the checkout; a wheel carries them as
    # humanoid_gym/resources/ (humanoid_gym.RESOURCES_DIR finds either).
    packages=find_packages(include=["humanoid_gym", "humanoid_gym.*"]) + ["humanoid_gym.resources"],
    package_dir={"humanoid_gym.resources": "resources"},
    package_data={"humanoid_gym.resources": ["robots/*/*.xml", "checkpoints/*/*.pt"]},
    include_package_data=False,
    python_requires=">=3.11",
    # Bounded to the releases the tests ran on (CPU: warp-lang 1.20.1, rsl-rl-lib 5.5.2; GPU: warp-lang
    # 1.19.0 / 1.20.1); a new minor release is admitted only after the suite has passed on it.
    install_requires=[
        "torch>=2.6,<2.15",
        "mujoco-warp>=4.0.0,<4.1",
        "warp-lang>=1.19.0,<1.21",
        "mujoco>=4.0.1,<4.1",
        "rsl-rl-lib>=5.5.1,<5.6",
        "tensordict>=0.10,<0.16",
        "numpy>=1.26,<3",
        "pyyaml>=6,<7",
        "tensorboard>=2.14,<3",
    ],
    entry_points={"console_scripts": [
        f"humanoid-{name.replace('_', '-')}=humanoid_gym.scripts.{name}:main"
        for name in ("train", "play", "evaluate", "skillbench", "export_skill", "sim2sim", "benchmark", "view", "plot")
    ]},
    extras_require={
        "dev": ["pytest>=8,<10", "onnxruntime>=1.18,<1.33", "onnx>=1.16,<1.24", "imageio>=2.30,<3",
                "imageio-ffmpeg>=0.5,<0.9", "matplotlib>=3.8,<3.12", "packaging>=23",
                # lint-imports: the layers in .importlinter; ruff: ruff.toml; mypy: mypy.ini, the
                # public API's types (tests/test_architecture.py)
                "import-linter>=2.17,<2.18", "ruff==0.17.8", "mypy==2.5.0"],
        "video": ["imageio>=2.30,<3", "imageio-ffmpeg>=0.5,<0.9"],
        "plots": ["matplotlib>=3.8,<3.12"],
        "onnx": ["onnxruntime>=1.18,<1.33", "onnx>=1.16,<1.24"],
        # view.py (viser; it pins websockets < 17) and its browser test (playwright drives the system Chromium)
        "viewer": ["viser==1.1.1", "playwright==1.65.2", "pillow>=10"],
        # --method=dreamerv3 (rl/dreamer.py): sheeprl's DreamerV3 (it brings Lightning Fabric, Hydra,
        # torchmetrics and gymnasium); 0.8.4 supports Python 3.10-3.13 and torch >= 2.6
        "dreamer": ["sheeprl==0.8.4"],
    },
)
