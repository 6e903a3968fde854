# written from the run's notes (README Results, docs/gpu.md) before checkpoints recorded their hardware;
# seconds: the chunks' spans of TensorBoard events, added up
trained_on:
- card: NVIDIA H100 80GB HBM3
  env_steps: 15300000
- card: CPU, 1 of 2 threads
  env_steps: 31173216
seconds: 13261.4
