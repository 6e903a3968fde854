# written from the run's notes (README Results) before checkpoints recorded their hardware;
# seconds: the chunks' spans of TensorBoard events, added up
trained_on:
- card: NVIDIA H100 80GB HBM3
  env_steps: 63400000
- card: CPU, 1 of 2 threads
  env_steps: 14306240
seconds: 5790.6
