"""Skills, tasks and robots. The registered names are in envs/catalog.py; the registry
(`from humanoid_gym.utils import task_registry`) registers them on first use."""
