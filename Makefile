# Entry points for a fresh Debian 12 machine (run as root, or with sudo).
#   make run    install missing packages, build, run the main job: the paper's
#               figures, shortened (cases/paper/README.md), and their report
#   make test   install missing packages, build, run every test through ctest
#   make bench  build and run the benchmarks, then the whole-run table
#               (bench/whole_run.sh: ns per element-step, phases, scaling, memory)
#   make test-asan  build the tests with AddressSanitizer + UBSan (build-asan/), run them
#   make fuzz       build the libFuzzer targets with clang (build-fuzz/), run each
#                   FUZZ_SECONDS on its corpus (docs/testing.md)
BUILD ?= build
JOBS ?= $(shell nproc)
OUT ?= out/paper
# The shortened variant of every paper case: A1..A3 within 2% of a 1 ms run
# (cases/paper/README.md); the case files themselves keep the paper's 52 ms.
PAPER_SHORT = --set 'time.dt="auto"' --set time.duration=0.6e-3 \
  --set 'analysis.window=[0.4e-3, 0.6e-3]' --set 'analysis.taper="hann"' \
  --set 'output.fields_window=[0.59e-3, 0.6e-3]'
PAPER_SWEEPS = fig04_matrix fig05_snapshots fig10_12_horizontal fig11_13_inclined
DEB_PACKAGES = build-essential cmake pkg-config libgmsh-dev libtomlplusplus-dev libcli11-dev \
  nlohmann-json3-dev libfftw3-dev libgtest-dev libbenchmark-dev python3-numpy python3-matplotlib \
  python3-vtk9 pybind11-dev python3-dev python3-pytest \
  libopenmpi-dev openmpi-bin libmetis-dev \
  strace
# libFuzzer and the sanitizer runtimes come with clang; -fopenmp needs libomp.
FUZZ_PACKAGES = clang libclang-rt-14-dev libomp-14-dev

# OpenMPI's mpirun refuses to start as root without these two (the MPI tests
# of make test and docs/cluster.md's recipes run mpirun; docs/cluster.md).
export OMPI_ALLOW_RUN_AS_ROOT = 1
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM = 1

ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
# Each target, with its dictionary tests/fuzz/<dict>.dict: target:dict.
FUZZ_TARGETS = case_reader:case_file set_override:case_file msh_import:msh
# Leaks are errors; the suppressions name third-party code only (Gmsh).
SANITIZER_ENV = ASAN_OPTIONS=detect_leaks=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/asan/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 OMP_NUM_THREADS=1

.PHONY: deps deps-fuzz build run test test-asan fuzz-build fuzz fuzz-merge bench clean

# Installs those of the Debian packages $(1) that are missing.
define install_missing
	@missing=$$(for p in $(1); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi
endef

deps:
	$(call install_missing,$(DEB_PACKAGES))

deps-fuzz: deps
	$(call install_missing,$(FUZZ_PACKAGES))

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

run: build
	@for s in $(PAPER_SWEEPS); do \
	  $(BUILD)/fdem sweep cases/paper/$$s.toml -o $(OUT)/$$s $(PAPER_SHORT) || exit $$?; \
	done
	$(BUILD)/fdem report $(OUT)
	@echo "results: $(OUT)/index.html (one sweep per figure; sweep.csv and every run's folder inside)"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFDEM_SANITIZE=ON \
	  -DFDEM_BUILD_BENCH=OFF
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && $(SANITIZER_ENV) ctest --output-on-failure -j $(JOBS)

fuzz-build: deps-fuzz
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DFDEM_FUZZ=ON -DFDEM_BUILD_TESTS=OFF -DFDEM_BUILD_BENCH=OFF
	cmake --build $(FUZZ_BUILD) -j $(JOBS)

# New inputs go to $(FUZZ_BUILD)/corpus/<target>; findings (crash-*, leak-*,
# timeout-*, oom-*) to $(FUZZ_BUILD)/findings/<target>. One worker per target
# (-fork=1), which goes on past a finding so that a crash inside Gmsh does not
# end the run; the target fails at the end if anything was found.
fuzz: fuzz-build
	@set -e; for pair in $(FUZZ_TARGETS); do \
	  t=$${pair%%:*}; \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t $(FUZZ_BUILD)/findings/$$t; \
	  echo "fuzzing $$t for $(FUZZ_SECONDS) s"; \
	  $(SANITIZER_ENV) $(FUZZ_BUILD)/tests/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) \
	    -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
	    -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_BUILD)/findings/$$t/ -dict=tests/fuzz/$${pair#*:}.dict \
	    $(FUZZ_BUILD)/corpus/$$t tests/fuzz/corpus/$$t; \
	done; \
	found=$$(find $(FUZZ_BUILD)/findings -type f); \
	if [ -n "$$found" ]; then echo "fuzz findings (replay each with its target):"; echo "$$found"; exit 1; fi; \
	echo "fuzz: no findings"

# Folds what `make fuzz` found into tests/fuzz/corpus, keeping the smallest
# set of inputs that covers the same code (libFuzzer -merge=1).
fuzz-merge: fuzz-build
	@set -e; for pair in $(FUZZ_TARGETS); do \
	  t=$${pair%%:*}; \
	  rm -rf $(FUZZ_BUILD)/merged/$$t && mkdir -p $(FUZZ_BUILD)/merged/$$t $(FUZZ_BUILD)/corpus/$$t; \
	  $(SANITIZER_ENV) $(FUZZ_BUILD)/tests/fuzz/fuzz_$$t -merge=1 -max_len=8192 \
	    $(FUZZ_BUILD)/merged/$$t tests/fuzz/corpus/$$t $(FUZZ_BUILD)/corpus/$$t; \
	  rm -rf tests/fuzz/corpus/$$t && mv $(FUZZ_BUILD)/merged/$$t tests/fuzz/corpus/$$t; \
	done

bench: build
	@for b in $(BUILD)/bench/bench_*; do $$b; done
	bench/whole_run.sh $(BUILD)/fdem

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD)
