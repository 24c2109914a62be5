# slamsph: the two commands a user needs are `make verify` and `make validate`.
# Both install missing Debian packages (scripts/install-deps), configure and build first.
BUILD ?= build
JOBS  ?= 2
TIER  ?= default

# OpenMP threads waiting at a barrier spin for at most 10^4 iterations before they sleep (libgomp's default spins
# 3e5): on a machine shared with other work a spinning thread takes the core from the one it waits for. Measured
# (make bench, docs/dev/benchmark.md, 5e26855): beside one busy process per core a 2-thread run takes 2.2x its
# quiet time instead of 3.2x, and no longer alone. The results do not depend on it. GOMP_SPINCOUNT or
# OMP_WAIT_POLICY set in the environment take precedence.
ifeq ($(origin OMP_WAIT_POLICY),undefined)
GOMP_SPINCOUNT ?= 10000
export GOMP_SPINCOUNT
endif

.PHONY: all deps build verify verify-full validate reports bench clean

all: build

deps:
	@scripts/install-deps --quiet

build: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > $(BUILD).configure.log 2>&1 || { cat $(BUILD).configure.log; exit 1; }
	@cmake --build $(BUILD) -j$(JOBS)

# unit tests + verification studies, closing line "verify: N passed, N failed", build/reports/verification.pdf
verify: build
	@BUILD=$(BUILD) JOBS=$(JOBS) scripts/verify

# the same with the longer ladders and runs (SLAMSPH_TIER=full)
verify-full: build
	@BUILD=$(BUILD) JOBS=$(JOBS) SLAMSPH_TIER=full scripts/verify

# validation cases at TIER (default|paper), build/reports/validation.pdf; CASES="id ..." for a subset,
# THREADS per case (default 1), WALL_TIME=S to stop with checkpoints (the same command continues)
validate: build
	@BUILD=$(BUILD) TIER=$(TIER) JOBS=$(JOBS) CASES="$(CASES)" THREADS="$(THREADS)" WALL_TIME="$(WALL_TIME)" scripts/validate

# rebuild the PDFs from existing data only
reports: build
	@BUILD=$(BUILD) scripts/build-report verification
	@BUILD=$(BUILD) scripts/build-report validation

bench: build
	@BUILD=$(BUILD) scripts/bench

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
