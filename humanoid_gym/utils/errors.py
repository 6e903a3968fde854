"""The one exception type scripts turn into a single clear error line."""


class UserError(Exception):
    """Bad input from the user (unknown task, missing run, mismatched checkpoint)."""
