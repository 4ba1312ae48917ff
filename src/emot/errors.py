"""The one exception type for bad input: the CLI prints its message as one line, exit 2."""


class EmotError(ValueError):
    """Input that cannot be used, with a message saying what is wrong and how to fix it."""
