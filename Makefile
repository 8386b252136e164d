# reeb-scad: `make demo` and `make test` work on a fresh machine.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
MODEL ?= models/torus.scad
AXIS ?= y

.PHONY: demo test lint tools figures bench bench-surface bench-booleans bench-hostile bench-frontend bench-curved clean

$(BIN)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $@

# Build the environment, then show the Reeb graph of a model of the paper.
demo: $(BIN)/.installed
	$(BIN)/reeb-scad $(MODEL) --axis $(AXIS)

# The system tools the tests use: Debian's OpenSCAD (cross-checks), Graphviz, and
# fontconfig with OpenSCAD's default font (text()).
tools:
	@if ! command -v openscad >/dev/null || ! command -v dot >/dev/null \
	    || ! command -v fc-match >/dev/null || ! fc-list | grep -q "Liberation Sans"; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	        openscad graphviz fontconfig fonts-liberation2; \
	fi

lint: $(BIN)/.installed
	$(BIN)/ruff check reeb_scad tests bench scripts

test: $(BIN)/.installed tools lint
	$(BIN)/python -m pytest -q -n auto

# The seed paper's Figures 1, 8 and 9, from the models in models/ (PNG and SVG),
# and a curved model beside its graph (figures/mug.png).
figures: $(BIN)/.installed
	$(BIN)/python scripts/paper_figures.py --models models --out figures
	MPLBACKEND=Agg $(BIN)/reeb-scad models/curved/mug.scad --png figures/mug.png

# Every method on growing models: bench/results.md and bench/scaling.png.
# Installs the bench extra (VTK, about 600 MB) on first use.
$(BIN)/.bench: $(BIN)/.installed
	$(BIN)/python -m pip install --quiet -e '.[test,bench]'
	touch $@

bench: $(BIN)/.bench bench-surface bench-booleans bench-hostile bench-frontend bench-curved
	MPLBACKEND=Agg $(BIN)/python bench/run.py

# The surface sweep beside the solid sweep and the mesh route: bench/surface_vs_solid.md.
bench-surface: $(BIN)/.installed
	$(BIN)/python bench/surface_vs_solid.py

# Exact booleans of boxes against manifold3d's: bench/booleans.md and bench/booleans.png.
bench-booleans: $(BIN)/.installed
	MPLBACKEND=Agg $(BIN)/python bench/booleans.py

# Hostile inputs that must stay fast and small: bench/hostile.md.
bench-hostile: $(BIN)/.installed
	$(BIN)/python bench/hostile.py

# Curved models through the mesh route, stage by stage, against `openscad -o out.off`:
# bench/curved.md (OpenSCAD's CGAL is stopped after 15 minutes a model).
bench-curved: $(BIN)/.installed tools
	$(BIN)/python bench/curved.py

# Parse, evaluate and the whole CLI against `openscad -o out.csg`: bench/frontend.md.
bench-frontend: $(BIN)/.installed tools
	$(BIN)/python bench/frontend.py

clean:
	rm -rf $(VENV) build dist *.egg-info .pytest_cache .hypothesis
