"""Shared by the results/ scripts: write a Markdown text to --out atomically and print it."""
import os


def emit(text, out=None):
    """Writes text to out by a temporary file and rename (no half-written table), then prints it."""
    if out:
        with open(out + ".tmp", "w") as f:
            f.write(text)
        os.replace(out + ".tmp", out)
    print(text, end="")
