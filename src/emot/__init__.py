"""emot: evolve the motion of physically simulated characters with Gene Expression Programming."""

__version__ = "0.1.0"
