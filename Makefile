# The README's commands. Each target creates .venv on first use.
PY := .venv/bin/python
STAMP := .venv/.installed-$(shell cat requirements/*.txt pyproject.toml | cksum | cut -d' ' -f1)

.PHONY: install chat feeding test lint bench eval clean

$(STAMP):
	python3 -m venv .venv
	$(PY) -m pip install -q --upgrade pip
	# torch first: the CPU wheel on this machine's disk (otherwise pip pulls a CUDA build)
	$(PY) -m pip install -q torch==2.13.0
	$(PY) -m pip install -q -c requirements/constraints.txt -r requirements/runtime.txt -r requirements/dev.txt
	$(PY) -m pip install -q --no-deps -e .
	# bytecode for our own modules (an editable install has none; with PYTHONDONTWRITEBYTECODE
	# set, every start would compile them again: ~0.1 s of each start)
	$(PY) -m compileall -q extract_chat
	rm -f .venv/.installed-*
	touch $(STAMP)

install: $(STAMP)

chat: install          ## open the assistant on the bundled demo scene
	.venv/bin/extract-chat

feeding: install       ## the assistive-feeding task
	.venv/bin/extract-chat --task feeding

test: install          ## ruff, the import contracts, then the whole test suite (what CI runs)
	.venv/bin/ruff check extract_chat tests
	.venv/bin/lint-imports
	$(PY) -m pytest -q

lint: install
	.venv/bin/ruff check extract_chat tests
	.venv/bin/lint-imports

bench: install
	.venv/bin/extract-chat bench

eval: install          ## the README's LaTTe accuracy table (10,000 samples, seed 0, both policies)
	mkdir -p .cache
	.venv/bin/extract-chat dataset generate --n 10000 --seed 0 -o .cache/latte-10k.jsonl --force
	.venv/bin/extract-chat eval .cache/latte-10k.jsonl --markdown

clean:
	rm -rf .venv .pytest_cache
