"""Argument types shared by the commands (argparse reports their errors as one usage line, exit 2)."""

from __future__ import annotations

import argparse


def number(text: str) -> float:
    """A float; whether it is finite and >= 0 is checked with the other settings (one-line ConfigError)."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {value}")
    return value
