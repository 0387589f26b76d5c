# Datorgrafik — `make run` and `make test` do everything on a fresh Debian machine.
VENV      := .venv
PY        := $(VENV)/bin/python
STAMP     := $(VENV)/.installed
# Mesa (EGL, OSMesa, GLX for windows), freeglut for the native oracle's solids, libGLU,
# Xvfb + xdotool for the real-window tests, POV-Ray for the ray tracer's comparison.
SYSTEM_PACKAGES := libegl-mesa0 libegl1 libgl1-mesa-dri libglx-mesa0 libosmesa6 libglut3.12 libglu1-mesa \
                   xvfb xdotool povray

.PHONY: run test lint format snapshots bench charts stability docs system venv clean

run: system $(STAMP)
	$(PY) -m app render-all -o out
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then $(PY) -m app run; \
	 else echo "no display: skipped the window (pictures are in out/, the contact sheet is out/index.png)"; fi

test: system $(STAMP) lint
	$(PY) -m pytest -q

# lint-imports checks the layers and the forbidden imports declared in pyproject.toml.
lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .
	$(VENV)/bin/lint-imports --no-cache

format: $(STAMP)
	$(VENV)/bin/ruff check --fix .
	$(VENV)/bin/ruff format .

# Writes the scene snapshot references that are missing or no longer match (made on EGL, then checked
# on OSMesa against the same PNGs); lists the unused ones. Review the pictures before committing them.
snapshots: system $(STAMP)
	$(PY) -m pytest -q tests/scenes/test_snapshots.py --update-snapshots

# The native oracle's GLUT solids need an X display: without one, these run under xvfb-run.
X := $(if $(DISPLAY),,xvfb-run -a)

bench: system $(STAMP)
	$(X) $(PY) -m app bench all

charts: system $(STAMP)
	$(X) $(PY) -m app chart

stability: system $(STAMP)
	$(X) $(PY) -m app stability

# Pictures under docs/ and the README's generated tables (benchmarks from the last `make bench`).
docs: system $(STAMP)
	$(X) $(PY) -m app stability
	$(X) $(PY) -m app chart
	$(X) $(PY) -m app docs

venv: $(STAMP)

$(STAMP): pyproject.toml
	@python3 -c "import venv, ensurepip" 2>/dev/null || $(MAKE) --no-print-directory PYTHON_VENV=python3-venv system
	python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test]'
	touch $(STAMP)

# Installs the missing system packages as root; as anyone else, prints the command and stops.
system:
	@missing=""; for p in $(SYSTEM_PACKAGES) $(PYTHON_VENV); do \
	   dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	 done; \
	 if [ -n "$$missing" ]; then \
	   if [ "$$(id -u)" = 0 ]; then \
	     echo "installing system packages:$$missing"; \
	     apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null; \
	   else \
	     echo "missing system packages; run:  sudo apt-get install -y$$missing" >&2; exit 1; \
	   fi; \
	 fi

clean:
	rm -rf out .pytest_cache .ruff_cache .import_linter_cache .grimp_cache
