"""`python -m extract_chat` is the `extract-chat` command."""

from extract_chat.cli import main

raise SystemExit(main())
