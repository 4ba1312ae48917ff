"""The evolution runner: configuration, the loop, checkpoints, run folders."""
