"""The `extract-chat` entry point: `cli.main` behind a guard for Ctrl+C during start-up.

`cli.main` maps Ctrl+C inside a command to exit 130. Before that, importing the command
line and building the parser take a tenth of a second, and a Ctrl+C pressed then (a
person who typed the wrong command and stops it at once) printed an import traceback
and ended the process by the signal. This module imports nothing at top level, so the
guard is in place from the first line of our code."""


def run() -> int:
    import sys

    try:
        from extract_chat.cli import main

        return main()
    except KeyboardInterrupt:
        print("extract-chat: interrupted", file=sys.stderr)
        return 130
