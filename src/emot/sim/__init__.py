"""Physics: MuJoCo characters and population rollouts. Never imports the GEP engine."""

from emot._numba_cache import configure

configure()  # before any compiled function is defined
