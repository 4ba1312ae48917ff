"""Physics: MuJoCo characters and population rollouts. Never imports the GEP engine."""
