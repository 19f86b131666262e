# ibvalve -- immersed boundary method and the design-based aortic valve model.
#
#   make            build libibvalve and bin/ibvalve (installs missing Debian packages)
#   make run        design the paper's standard valve on the default scene (report + PNG)
#   make test       Check unit tests (seconds)
#   make verify     unit tests, then the verification programs at CI scale (SCALE=full for more)
#   make bench      performance table verify/results/bench.tsv
#   make asan       unit tests under AddressSanitizer + UBSan
#   make paper      figures, tables and the PDF
#   make movies     run the teaching scenes of scenes/ and render each as build/movies/NAME.mp4 (opt-in)
#   make check-paraview  (opt-in) a short run with frames opened by ParaView's pvbatch
#                   (a valve run and the ellipse, cylinder and sphere scenes)
#   make movie RUN=PREFIX  (opt-in) a movie of a run's frames (gnuplot + ffmpeg)
#   make fsi-case CASE=NAME  (opt-in, hours) run or resume one case of convergence/run_case.sh
#                   (--list for the cases) in $(RUNS)/NAME, then keep its data in convergence/data/NAME
#
# Layout: every src/LAYER/*.c (base, fluid, ib, valve, cardio) is part of the
# library; src/prog/*.c is the program; every tests/test_*.c is one Check
# program; every verify/*.c except harness.c is a verification program (bench_*.c
# are benchmarks, run by `make bench` only). New files need no Makefile edit.
# The program's gnuplot scripts, figures/program/*.gp, are compiled into it
# (tools/embed.sh -> $(BUILD)/gen/figure_scripts.c): they live only in
# figures/, and bin/ibvalve --png works from any directory or install path.
# tools/layers.sh checks the dependency rule between the layers (make test).

BUILD   ?= build
BIN     ?= bin
SCALE   ?= ci
CC      ?= cc
ifeq ($(origin CC),default)
CC = gcc
endif
OPT     ?= -O2 $(if $(filter x86_64,$(shell uname -m)),-march=x86-64-v2)
SAN     ?=
CFLAGS  = -std=c11 -D_POSIX_C_SOURCE=200809L $(OPT) -g -fopenmp -Wall -Wextra -Wpedantic $(SAN) \
          -Isrc -I/usr/include/suitesparse $(shell pkg-config --cflags hdf5 2>/dev/null)
LDLIBS  = -lumfpack -lamd -lsuitesparseconfig -lfftw3_omp -lfftw3 -lconfig \
          $(shell pkg-config --libs hdf5 2>/dev/null) -lm
LDFLAGS = -fopenmp $(SAN)
CHECK_LIBS = $(shell pkg-config --libs check 2>/dev/null)

LAYERS   = base fluid ib valve cardio
LIB_SRC  = $(foreach d,$(LAYERS),$(wildcard src/$(d)/*.c))
LIB_OBJ  = $(patsubst src/%.c,$(BUILD)/obj/%.o,$(LIB_SRC))
LIB      = $(BUILD)/libibvalve.a
PROG_SRC = $(wildcard src/prog/*.c)
PROG_GP  = $(wildcard figures/program/*.gp)
PROG_GEN = $(BUILD)/gen/figure_scripts.c
TEST_SRC = $(wildcard tests/test_*.c)
TESTS    = $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRC))
VER_SRC  = $(filter-out verify/harness.c verify/bench_%.c,$(wildcard verify/*.c))
VERIFY   = $(patsubst verify/%.c,$(BUILD)/verify/%,$(VER_SRC))
BENCH_SRC= $(wildcard verify/bench_*.c)
BENCH    = $(patsubst verify/%.c,$(BUILD)/verify/%,$(BENCH_SRC))
DEPS_OK  = $(BUILD)/.deps-build
# tests, verification and benchmarks keep FFTW wisdom in the build folder, not in ~/.cache
export IBV_FFTW_WISDOM ?= $(CURDIR)/$(BUILD)/tmp/fftw.wisdom
# The program's version, `git describe` at build time (PREFIX_run.txt of ibvalve fsi); the
# stamp file changes only when the version does, so the program is rebuilt only then.
IBV_VERSION := $(shell git describe --always --dirty 2>/dev/null || echo unknown)
VERSION_STAMP = $(BUILD)/gen/version.txt
.PHONY: FORCE
TDEPS_OK = $(BUILD)/.deps-test

.PHONY: all run test verify bench asan paper movies clean deps check-paraview movie fsi-case movie-args fsi-case-args
all: $(BIN)/ibvalve

deps: $(DEPS_OK)
$(DEPS_OK):
	@sh tools/deps.sh build plot
	@mkdir -p $(BUILD) && touch $@
$(TDEPS_OK):
	@sh tools/deps.sh build test plot
	@mkdir -p $(BUILD) && touch $@

$(BUILD)/obj/%.o: src/%.c | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -MMD -MP -c $< -o $@

$(LIB): $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(PROG_GEN): $(PROG_GP) tools/embed.sh
	@mkdir -p $(dir $@)
	sh tools/embed.sh $(PROG_GP) > $@

$(VERSION_STAMP): FORCE
	@mkdir -p $(dir $@)
	@echo '$(IBV_VERSION)' | cmp -s - $@ || echo '$(IBV_VERSION)' > $@

$(BIN)/ibvalve: $(PROG_SRC) $(wildcard src/prog/*.h) $(PROG_GEN) $(LIB) $(VERSION_STAMP) | $(DEPS_OK)
	@mkdir -p $(BIN)
	$(CC) $(CFLAGS) -DIBV_VERSION='"$(IBV_VERSION)"' $(PROG_SRC) $(PROG_GEN) $(LIB) -o $@ $(LDFLAGS) $(LDLIBS)

$(BUILD)/tests/%: tests/%.c $(wildcard tests/*.h) $(LIB) | $(TDEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests $< $(LIB) -o $@ $(LDFLAGS) $(CHECK_LIBS) $(LDLIBS)

$(BUILD)/verify/%: verify/%.c verify/harness.c $(wildcard verify/*.h) $(LIB) | $(DEPS_OK)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Iverify $< verify/harness.c $(LIB) -o $@ $(LDFLAGS) $(LDLIBS)

run: $(BIN)/ibvalve
	@mkdir -p $(BUILD)/run
	$(BIN)/ibvalve design --out $(BUILD)/run/valve.h5 --png $(BUILD)/run/valve.png
	@echo "wrote $(BUILD)/run/valve.h5 and $(BUILD)/run/valve.png"

test: $(TESTS) $(BIN)/ibvalve
	@mkdir -p $(BUILD)/tmp
	@sh tools/layers.sh src
	@sh tests/run_tests.sh $(TESTS)
	@sh tests/cli.sh $(BIN)/ibvalve
	@sh tests/cli_analyze.sh $(BIN)/ibvalve
	@sh tests/cli_restart.sh $(BIN)/ibvalve
	@sh tests/cli_extreme.sh $(BIN)/ibvalve
	@sh tests/cli_fsiruns.sh $(BIN)/ibvalve

verify: test $(VERIFY) $(BIN)/ibvalve
	@SCALE=$(SCALE) sh verify/run_verify.sh $(VERIFY)

bench: $(BENCH) $(BIN)/ibvalve
	@mkdir -p $(BUILD)/tmp
	@IBV_TMP=$${IBV_TMP:-$(BUILD)/tmp} sh verify/run_bench.sh $(BENCH)

asan:
	$(MAKE) BUILD=build-asan BIN=build-asan/bin OPT=-O1 SAN="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" test

paper: $(BIN)/ibvalve
	@sh tools/deps.sh paper
	@sh paper/make_paper.sh

movies: $(BIN)/ibvalve
	@sh tools/deps.sh movie
	@mkdir -p $(BUILD)/tmp
	@sh tools/movies.sh $(BIN)/ibvalve

# Opt-in, never part of verify: installs Debian's paraview (~440 MB, tools/deps.sh) and
# checks a 12-frame run (N = 48 valve, 16 x 16 x 32 cells) the way a user opens it.
PV_DIR = $(BUILD)/check-paraview
check-paraview: $(BIN)/ibvalve
	@sh tools/deps.sh paraview
	@rm -rf $(PV_DIR) && mkdir -p $(PV_DIR) $(BUILD)/tmp
	$(BIN)/ibvalve design --N 48 --no-png -q --out $(PV_DIR)/valve.h5
	$(BIN)/ibvalve fsi --structure $(PV_DIR)/valve.h5 --nx 16 --t-end 0.00264 --frame-interval 0.00024 \
	  --field-interval 0.00048 --threads 1 -q --out $(PV_DIR)/pv
	$(BIN)/ibvalve frames $(PV_DIR)/pv_frames.h5 --list > $(PV_DIR)/frames.tsv
	xvfb-run -a -s "-screen 0 1280x1024x24 +extension GLX" pvbatch tools/check_paraview.py $(PV_DIR)/pv.xdmf $(PV_DIR)/frames.tsv $(PV_DIR)/pv_bc.dat \
	  $(PV_DIR)/paraview.png
	for sc in ellipse cylinder sphere; do $(BIN)/ibvalve run scenes/$$sc.cfg --t-end 0.04 --frames 0.01 --out $(PV_DIR)/$$sc \
	  > $(PV_DIR)/$$sc.log && xvfb-run -a -s "-screen 0 1280x1024x24 +extension GLX" pvbatch tools/check_paraview_run.py \
	  $(PV_DIR)/$$sc.xdmf $(PV_DIR)/$${sc}_trace.tsv $(PV_DIR)/$$sc.log $(PV_DIR)/$$sc.png || exit 1; done
	@echo "check-paraview: passed; rendered $(PV_DIR)/paraview.png and the scenes' $(PV_DIR)/SCENE.png"

# Opt-in: every frame of RUN_frames.h5 drawn by figures/fsi-slices.gp (side over top), joined
# by ffmpeg into RUN_movie.mp4 (10 frames per second).
movie: movie-args $(BIN)/ibvalve
	@sh tools/deps.sh movie
	@rm -rf $(RUN)_movie && $(BIN)/ibvalve frames $(RUN)_frames.h5 --all --out $(RUN)_movie
	@n=$$(awk 'NR>1' $(RUN)_movie/frames.tsv | wc -l); p=0; while [ $$p -lt $$n ]; do \
	  gnuplot -e "data='$(RUN)_movie'; out='$(RUN)_movie'; term='png'; panel=$$p; name=sprintf('frame_%04d', $$p)" \
	    figures/fsi-slices.gp || exit 1; p=$$((p+1)); done
	ffmpeg -loglevel error -y -framerate 10 -i $(RUN)_movie/frame_%04d.png -vf "scale=trunc(iw/2)*2:trunc(ih/2)*2" \
	  -pix_fmt yuv420p $(RUN)_movie.mp4
	@echo "movie: wrote $(RUN)_movie.mp4"

# Opt-in, hours a case (never part of test, verify or paper): the paper's FSI runs (convergence/README.md).
# The run is resumable (run it again after an interruption); T_END=T stops early, THREADS=N.
# make paper only draws from convergence/data, which this target fills.
RUNS ?= $(HOME)/runs
fsi-case: fsi-case-args $(BIN)/ibvalve
	@sh tools/deps.sh h5dump
	@mkdir -p $(BUILD)/tmp
	sh convergence/run_case.sh --runs $(RUNS) $(if $(T_END),--t-end $(T_END)) $(if $(THREADS),--threads $(THREADS)) --bin $(BIN)/ibvalve $(CASE); \
	  rc=$$?; [ $$rc -eq 0 ] || exit $$rc; IBVALVE=$(BIN)/ibvalve sh tools/keep_run.sh $(CASE) $(RUNS)/$(CASE)

# the arguments first, before anything is installed or built
movie-args:
	@test -n "$(RUN)" || { echo "usage: make movie RUN=PREFIX (the prefix of PREFIX_frames.h5)"; exit 2; }
fsi-case-args:
	@test -n "$(CASE)" || { echo "usage: make fsi-case CASE=NAME [T_END=T] [THREADS=N] [RUNS=DIR]"; sh convergence/run_case.sh --list; exit 2; }

clean:
	rm -rf build build-asan bin verify/results paper/build figures/out paper/ibvalve.pdf

-include $(LIB_OBJ:.o=.d)
