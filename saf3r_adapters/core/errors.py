"""saf3r's error type: one clear message naming what is wrong (the CLI prints it as one line)."""


class Saf3rError(ValueError):
    """Bad input: a profile for another model, an unknown kernel, a head out of range, an input shape the model
    cannot take, a missing upstream package or unreachable weights."""
