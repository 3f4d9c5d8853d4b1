# Entry points for a fresh Debian 12 machine (run as root, or with sudo).
#   make run    install missing packages, build, run the default case
#   make test   install missing packages, build, run every test through ctest
#   make bench  build and run the benchmarks, then the whole-run table
#               (bench/whole_run.sh: ns per element-step, phases, scaling, memory)
BUILD ?= build
JOBS ?= $(shell nproc)
CASE ?= cases/examples/intact_plate.toml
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
	$(BUILD)/fdem run $(CASE) -o out/default
	$(BUILD)/fdem report out/default
	@echo "results: out/default (sensors.csv, spectrum.csv, summary.json; figures in out/default/index.html)"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	@for b in $(BUILD)/bench/bench_*; do $$b; done
	bench/whole_run.sh $(BUILD)/fdem

clean:
	rm -rf $(BUILD)
