# Geodesic Patterns: the two commands are `make demo` and `make test`.
SHELL := /bin/bash
BUILD ?= build
BUILD_ASAN ?= build-asan
BUILD_FUZZ ?= build-fuzz
# seconds each libFuzzer harness runs in `make test` (after its seed corpus and regressions)
FUZZ_SECONDS ?= 10
JOBS ?= $(shell nproc)
PYTHON := /usr/bin/python3
# FreeCAD's user Mod folder, as FreeCAD itself names it (1.1 keeps one per version: .../FreeCAD/v1-1/Mod);
# asked only when the install runs, after install-deps.sh has installed FreeCAD
FREECAD_MOD ?= $(shell $(PYTHON) -c "import sys; sys.path.append('/usr/lib/freecad-python3/lib'); import FreeCAD; \
	print(FreeCAD.getUserAppDataDir().rstrip('/') + '/Mod')" 2>/dev/null | tail -n 1)
MODDIR := $(BUILD)/Mod/GeodesicPatterns
OUT ?= out
export GEOPAT_MOD := $(CURDIR)/$(MODDIR)
export GEOPAT_DEMO_OUT := $(CURDIR)/$(OUT)/demo
export GEOPAT_TEST_OUT := $(CURDIR)/$(OUT)/test
# ccache hits across clones in other folders (CI builds a fresh clone): paths relative to the
# clone, and the build folder not hashed into debug builds
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := 1

.PHONY: all deps configure build install demo stubs test test-cpp test-asan test-fuzz test-python test-gui test-release \
	test-platforms bench clean ts

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DGEOPAT_PYTHON=ON > $(BUILD).configure.log 2>&1 \
	  || (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# Copies the ready workbench folder into FreeCAD's user Mod directory.
install: build
	@test -n "$(FREECAD_MOD)" || { echo "install: FreeCAD's user folder not found (is FreeCAD installed?)"; exit 1; }
	@mkdir -p $(FREECAD_MOD)
	@rm -rf $(FREECAD_MOD)/GeodesicPatterns
	@cp -r $(MODDIR) $(FREECAD_MOD)/GeodesicPatterns
	@echo "installed the workbench into $(FREECAD_MOD)/GeodesicPatterns"

demo: install
	@rm -rf $(OUT)/demo && mkdir -p $(OUT)/demo
	@date +%s > $(OUT)/demo/.start
	@set -o pipefail; freecadcmd scripts/demo.py 2>&1 | sed -E 's/.*\(100 %\)[[:space:]]*//' \
		| { grep -v -E "^(FreeCAD|\(c\)|  #|$$)|QCoreApplication|^Recompute|%\)" || true; } \
		|| { echo "make demo: the headless stages failed (above)"; exit 1; }
	@test -f $(OUT)/demo/demo.FCStd
	@rm -f $(OUT)/demo/gui_stage.log
	@# (a FreeCAD that aborts before the stage logs anything is started once more: FreeCAD 1.1.3 under
	@# Xvfb was seen to abort at start-up; see tests/gui/gui_runner.py)
	@for attempt in 1 2; do \
		QTWEBENGINE_DISABLE_SANDBOX=1 QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox timeout 600 \
		xvfb-run -a freecad scripts/demo_gui.py > $(OUT)/demo/gui_stage.out 2>&1; rc=$$?; \
		if [ $$attempt -eq 1 ] && { [ $$rc -eq 134 ] || [ $$rc -eq 139 ]; } && [ ! -s $(OUT)/demo/gui_stage.log ]; then \
		  echo "make demo: FreeCAD aborted (exit $$rc) before the GUI stage began; starting it once more"; continue; fi; \
		break; done; \
		cat $(OUT)/demo/gui_stage.log 2>/dev/null; \
		if [ $$rc -ne 0 ] || ! grep -q "^GUI stage: done" $(OUT)/demo/gui_stage.log 2>/dev/null; then \
		  echo "make demo: the GUI stage failed (exit $$rc; FreeCAD's output: $(OUT)/demo/gui_stage.out)"; \
		  tail -20 $(OUT)/demo/gui_stage.out; exit 1; fi
	@test -f $(OUT)/demo/report.html && test -f $(OUT)/demo/sheets.pdf
	@echo "demo: $$(( $$(date +%s) - $$(cat $(OUT)/demo/.start) )) s in all; out/demo/report.html"

# The translation template: every string the GUI shows, marked with translate() or
# QT_TRANSLATE_NOOP, and every property's documentation (context App::Property, gathered by
# scripts/property_docs.py); pylupdate5, from Debian's pyqt5-dev-tools. A test checks it is current.
TS := Resources/translations/GeodesicPatterns.ts
ts: deps
	@mkdir -p $(dir $(TS)) $(BUILD)/ts
	@$(PYTHON) scripts/property_docs.py $(BUILD)/ts/property_docs.py
	@LC_ALL=C.UTF-8 pylupdate5 -noobsolete $(sort $(wildcard Workbench/freecad/geodesic_patterns/gui/*.py Workbench/freecad/geodesic_patterns/gui/task_panels/*.py) Workbench/freecad/geodesic_patterns/init_gui.py) $(BUILD)/ts/property_docs.py -ts $(TS)
	@echo "$(TS): $$(grep -c '<message>' $(TS)) strings"

stubs: build
	@$(PYTHON) scripts/make_stubs.py $(BUILD)/Mod/GeodesicPatterns bindings/geopat.pyi
	@cmake --build $(BUILD) --target workbench >/dev/null
	@echo "bindings/geopat.pyi: $$(grep -c '^def \|    def ' bindings/geopat.pyi) functions and methods"

test-cpp: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The C++ tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer. The convergence
# tests at fine sizes and the four slowest sanitized tests (a trimmed-face and a sphere-face remesh,
# a sphere holonomy loop, a two-family web: 17-26 s apiece there, their code paths run by smaller
# tests) are left out there; the plain run keeps them.
ASAN_SKIP := Darboux.LatitudeCircleOnTheExactSphere|LevelSet.TheDampingFollowsTheGainSoTheMinimiserDoesNotStopEarly|LevelSet.ExtrapolatingAlongTheCrawlStopsSoonerAndLower|LevelSet.GaussNewtonConvergesOnAFinerCylinderWhereLbfgsStalls|Jacobi.PredictsNeighbouringGeodesicsOnASaddleToFirstOrder|HeatDistance.RefinementReducesTheError|HeatDistance.SphereMeanErrorBelowOnePercent|Jacobi.SphereIsCosineAndSine|Tessellation.TrimmedFacesAreRemeshedIsotropically|Tessellation.SphereFaceWeldsSeamAndPoles|Transport.SphereLoopRotatesByEnclosedAreaOverRSquared|GeodesicWeb.TwoFamiliesCrossAtRightAnglesOnACylinder|GeodesicVectorField.ACoarseStartReachesTheSameMinimumInFewerIterations
# The Python module is built there too, and the bad-input corpus and the core's Python tests run
# through it in the system interpreter with the sanitizer runtimes preloaded: any report fails.
SAN_PRELOAD = $(shell gcc -print-file-name=libasan.so) $(shell gcc -print-file-name=libubsan.so)
test-asan: deps
	@cmake -S . -B $(BUILD_ASAN) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DGEOPAT_SANITIZE=ON -DGEOPAT_PYTHON=ON \
	  > $(BUILD_ASAN).configure.log 2>&1 || (cat $(BUILD_ASAN).configure.log; exit 1)
	@cmake --build $(BUILD_ASAN) -j $(JOBS) --target geopat_tests geopat
	@cd $(BUILD_ASAN) && ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0 \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -E '$(ASAN_SKIP)'
	@echo "== the Python module under AddressSanitizer and UndefinedBehaviorSanitizer =="
	@LD_PRELOAD="$(SAN_PRELOAD)" ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=0 \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 GEOPAT_MOD=$(CURDIR)/$(BUILD_ASAN)/Mod/GeodesicPatterns \
	  $(PYTHON) -m pytest -q -p no:cacheprovider tests/python/test_bad_inputs.py tests/python/test_core.py

# libFuzzer harnesses (tests/fuzz): the core built by clang with ASan, UBSan and coverage; each
# harness runs its committed seed corpus and regressions, then fuzzes for FUZZ_SECONDS. New inputs
# go to a scratch corpus; a finding is saved as $(BUILD_FUZZ)/finding-<harness>-* and fails the run
# (copy it into tests/fuzz/regressions/<harness>/ once fixed).
FUZZERS := mesh_files mesh_arrays brep trace patterns panels
test-fuzz: deps
	@CXX=clang++ cmake -S . -B $(BUILD_FUZZ) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DGEOPAT_FUZZ=ON -DGEOPAT_PYTHON=OFF \
	  -DGEOPAT_TESTS=OFF > $(BUILD_FUZZ).configure.log 2>&1 || (cat $(BUILD_FUZZ).configure.log; exit 1)
	@cmake --build $(BUILD_FUZZ) -j $(JOBS) --target fuzzers
	@for f in $(FUZZERS); do \
	  rm -rf $(BUILD_FUZZ)/scratch-$$f && mkdir -p $(BUILD_FUZZ)/scratch-$$f tests/fuzz/regressions/$$f; \
	  ASAN_OPTIONS=detect_leaks=0:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  $(BUILD_FUZZ)/tests/fuzz/fuzz_$$f -max_total_time=$(FUZZ_SECONDS) -timeout=20 -rss_limit_mb=3072 \
	    -max_len=65536 -seed=1 -print_final_stats=1 -artifact_prefix=$(BUILD_FUZZ)/finding-$$f- \
	    $(BUILD_FUZZ)/scratch-$$f tests/fuzz/corpus/$$f tests/fuzz/regressions/$$f > $(BUILD_FUZZ)/fuzz-$$f.log 2>&1 \
	    || { tail -60 $(BUILD_FUZZ)/fuzz-$$f.log; echo "fuzz_$$f: a finding, saved as $(BUILD_FUZZ)/finding-$$f-*"; exit 1; }; \
	  echo "fuzz_$$f: $$(grep -o 'stat::number_of_executed_units: [0-9]*' $(BUILD_FUZZ)/fuzz-$$f.log | grep -o '[0-9]*$$') inputs in $(FUZZ_SECONDS) s, no finding"; \
	done

test-python: install
	@mkdir -p $(OUT)/test
	@$(PYTHON) -m pytest -q tests/python

test-gui: install
	@mkdir -p $(OUT)/test
	@$(PYTHON) -m pytest -q tests/gui

test: install
	@$(MAKE) --no-print-directory test-cpp test-asan test-fuzz
	@mkdir -p $(OUT)/test
	@$(PYTHON) -m pytest -q tests/python tests/gui

# The release build's suite (ctest, pytest, the GUI tests under Xvfb), without the sanitizer and
# fuzzer builds of `make test`: what runs on the other Debian releases.
# Its failed tests run once more before it fails (the first failure stays in the log): a guard
# for the GUI tests in a root beside other work. (The Cancel test's "missing dialog" on 1.1 that
# it was added for was the test's own: it pressed in a dependent's recompute; fixed since.)
test-release: install
	@$(MAKE) --no-print-directory test-cpp
	@mkdir -p $(OUT)/test
	@$(PYTHON) -m pytest -q tests/python tests/gui || { \
	  echo "test-release: the failures above run once more"; $(PYTHON) -m pytest -q --lf tests/python tests/gui; }

# The FreeCAD versions users run besides this machine's: each in a Debian root made from Debian's
# packages by scripts/debian-root.sh (kept between runs, made again when absent), with its own
# build and output folders: the release build and its suite, then the demo with its outputs.
PLATFORMS ?= trixie testing
test-platforms:
	@for r in $(PLATFORMS); do \
	  echo "== Debian $$r root: build, ctest, pytest, GUI tests, demo =="; \
	  start=$$(date +%s); \
	  bash scripts/debian-root.sh $$r make --no-print-directory BUILD=build-$$r OUT=out-$$r test-release demo \
	    || { echo "test-platforms: failed in the Debian $$r root"; exit 1; }; \
	  echo "== Debian $$r root: passed in $$(( $$(date +%s) - start )) s =="; \
	done

bench: build
	@cmake --build $(BUILD) -j $(JOBS) --target geopat_bench geopat_bench_level_set geopat_bench_tessellate
	@mkdir -p $(OUT)/bench
	@set -eo pipefail; { \
	  echo "== core tracer (C++) =="; \
	  $(BUILD)/bench/geopat_bench; \
	  echo "== tessellation of OpenCASCADE faces against BRepMesh (C++) =="; \
	  $(BUILD)/bench/geopat_bench_tessellate; \
	  echo "== against geometry-central (potpourri3d) and exact distances (pygeodesic), same run =="; \
	  bash bench/compare.sh; \
	  echo "== level-set method: Gauss-Newton against L-BFGS and BOBYQA, and to convergence at 10k-100k vertices (C++) =="; \
	  $(BUILD)/bench/geopat_bench_level_set; \
	  echo "== scaling: every stage on the example roof at three sizes to about a million triangles =="; \
	  GEOPAT_MOD=$(abspath $(BUILD))/Mod/GeodesicPatterns $(PYTHON) bench/scaling.py; \
	} 2>&1 | tee $(OUT)/bench/bench.txt
	@$(PYTHON) scripts/bench_figures.py $(OUT)/bench/bench.txt docs/figures.md

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_FUZZ) $(BUILD).configure.log $(BUILD_ASAN).configure.log $(BUILD_FUZZ).configure.log $(OUT)
