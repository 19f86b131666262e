# ibvalve -- immersed boundary method and the design-based aortic valve model.
#
#   make            build libibvalve and bin/ibvalve (installs missing Debian packages)
#   make run        design the paper's standard valve on the default scene (report + PNG)
#   make test       Check unit tests (seconds)
#   make verify     unit tests, then the verification programs at CI scale (SCALE=full for more)
#   make bench      performance table verify/results/bench.tsv
#   make asan       unit tests under AddressSanitizer + UBSan
#   make paper      figures, tables and the PDF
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
OPT     ?= -O2 -march=x86-64-v2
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
TDEPS_OK = $(BUILD)/.deps-test

.PHONY: all run test verify bench asan paper clean deps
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

$(BIN)/ibvalve: $(PROG_SRC) $(wildcard src/prog/*.h) $(PROG_GEN) $(LIB) | $(DEPS_OK)
	@mkdir -p $(BIN)
	$(CC) $(CFLAGS) $(PROG_SRC) $(PROG_GEN) $(LIB) -o $@ $(LDFLAGS) $(LDLIBS)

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
	@sh tools/layers.sh src
	@sh tests/run_tests.sh $(TESTS)
	@sh tests/cli.sh $(BIN)/ibvalve
	@sh tests/cli_analyze.sh $(BIN)/ibvalve
	@sh tests/cli_extreme.sh $(BIN)/ibvalve

verify: test $(VERIFY) $(BIN)/ibvalve
	@SCALE=$(SCALE) sh verify/run_verify.sh $(VERIFY)

bench: $(BENCH) $(BIN)/ibvalve
	@sh verify/run_bench.sh $(BENCH)

asan:
	$(MAKE) BUILD=build-asan BIN=build-asan/bin OPT=-O1 SAN="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" test

paper: $(BIN)/ibvalve
	@sh tools/deps.sh paper
	@sh paper/make_paper.sh

clean:
	rm -rf build build-asan bin verify/results

-include $(LIB_OBJ:.o=.d)
