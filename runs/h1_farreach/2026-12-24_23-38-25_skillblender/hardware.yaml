# written from the run's notes (README Results, docs/gpu.md) before checkpoints recorded their hardware;
# seconds: the chunks' spans of TensorBoard events, added up
trained_on:
- card: NVIDIA H200
  env_steps: 21430272
seconds: 849.7
