"""``python -m grouser``: the same command line as ``grouser`` (cli.py), for environments where
the console script is not on PATH."""
from .cli import main

main()
