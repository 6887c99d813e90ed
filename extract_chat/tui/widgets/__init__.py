"""One widget per file: conversation, prompt, trajectory plots, explanation, status."""
