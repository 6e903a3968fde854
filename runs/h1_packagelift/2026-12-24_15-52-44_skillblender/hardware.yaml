# written from the run's notes (README Results) before checkpoints recorded their hardware;
# seconds: the chunks' spans of TensorBoard events, added up
trained_on:
- card: NVIDIA H100 80GB HBM3
  env_steps: 176900000
- card: CPU, 1 of 2 threads
  env_steps: 8034400
seconds: 4253.3
