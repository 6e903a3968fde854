# written from the run's notes (README Results) before checkpoints recorded their hardware;
# seconds: the chunks' spans of TensorBoard events, added up
trained_on:
- card: NVIDIA H200
  env_steps: 109900000
- card: NVIDIA H100 80GB HBM3
  env_steps: 78600000
- card: CPU, 1 of 2 threads
  env_steps: 20266976
seconds: 15902.2
