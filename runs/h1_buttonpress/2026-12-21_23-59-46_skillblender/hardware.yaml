# written from the run's notes (README Results) before checkpoints recorded their hardware;
# seconds: the chunks' spans of TensorBoard events, added up
trained_on:
- card: NVIDIA H200
  env_steps: 196000000
- card: CPU, 1 of 2 threads
  env_steps: 1784576
seconds: 2272.7
