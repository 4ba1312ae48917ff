"""The packaged characters, each with its task of the same name (a constant, importable
without loading MuJoCo, for the command line's help)."""

PACKAGED = ("jumper", "madzia")
