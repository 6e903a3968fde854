# written from the run's notes (README Results) before checkpoints recorded their hardware;
# seconds: the chunks' spans of TensorBoard events, added up
trained_on:
- card: NVIDIA H100 80GB HBM3
  env_steps: 39321600
seconds: 141.9
