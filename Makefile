# Entry points for a fresh Debian 12 machine (run as root, or with sudo).
#   make run    install missing packages, build, run the main job: the paper's
#               figures, shortened (cases/paper/README.md), and their report
#   make test   install missing packages, build, run every test through ctest
#   make bench  build and run the benchmarks, then the whole-run table
#               (bench/whole_run.sh: ns per element-step, phases, scaling, memory)
BUILD ?= build
JOBS ?= $(shell nproc)
OUT ?= out/paper
# The shortened variant of every paper case: A1..A3 within 2% of a 1 ms run
# (cases/paper/README.md); the case files themselves keep the paper's 52 ms.
PAPER_SHORT = --set 'time.dt="auto"' --set time.duration=0.6e-3 \
  --set 'analysis.window=[0.4e-3, 0.6e-3]' --set 'analysis.taper="hann"' \
  --set 'output.fields_window=[0.59e-3, 0.6e-3]'
PAPER_SWEEPS = fig04_matrix fig05_snapshots fig10_12_horizontal fig11_13_inclined
DEB_PACKAGES = build-essential cmake libgmsh-dev libtomlplusplus-dev libcli11-dev \
  nlohmann-json3-dev libfftw3-dev libgtest-dev libbenchmark-dev python3-numpy python3-matplotlib

.PHONY: deps build run test bench clean

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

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

bench: build
	@for b in $(BUILD)/bench/bench_*; do $$b; done
	bench/whole_run.sh $(BUILD)/fdem

clean:
	rm -rf $(BUILD)
