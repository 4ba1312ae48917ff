"""What the animator takes away: one module per format, each reading a run folder."""
