from setuptools import find_packages, setup

setup(
    name="humanoid_gym",
    version="0.1.0",
    description="SkillBlender and SkillBench for humanoid whole-body loco-manipulation on MuJoCo Warp",
    packages=find_packages(include=["humanoid_gym", "humanoid_gym.*"]),
    python_requires=">=3.11",
    install_requires=[
        "torch",
        "mujoco-warp==4.0.*",
        "warp-lang>=1.15",
        "mujoco==4.0.*",
        "rsl-rl-lib==5.5.*",
        "numpy",
        "pyyaml",
        "tensorboard",
    ],
    extras_require={
        "dev": ["pytest", "onnxruntime", "imageio", "imageio-ffmpeg", "matplotlib"],
        "video": ["imageio", "imageio-ffmpeg"],
        "plots": ["matplotlib"],
        "onnx": ["onnxruntime"],
    },
)
