"""`python -m extract_chat` is the `extract-chat` command."""

from extract_chat.entry import run

raise SystemExit(run())
