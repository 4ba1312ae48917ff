"""Every error type emot raises for a reason outside its own code.

The CLI prints these as one line and exits 2; anything else is a bug in emot and ends in a
traceback (exit 1), so that it gets reported instead of passing for bad input.
"""


class EmotError(ValueError):
    """Input that cannot be used, with a message saying what is wrong and how to fix it."""


class EmotNote(UserWarning):
    """Something the user should know that is not an error (issued with `warnings.warn`;
    the CLI prints it as one line `emot: note: ...`)."""


class UserTaskError(EmotError):
    """The user's task code failed; the message names the task and the generation."""
