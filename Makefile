# Front door: `make run` and `make test` do all the set-up on a fresh Debian 12 machine.
BUILD ?= build
JOBS ?= $(shell nproc)
EXAMPLE ?= examples/sedov-2d.toml
OUT ?= results/$(basename $(notdir $(EXAMPLE)))

SAN_BUILD ?= build-san
MPI_BUILD ?= build-mpi
FUZZ_RUNS ?= 1000000
# ASan: leaks are errors too; UBSan: a report stops the test (built -fno-sanitize-recover).
SAN_ENV = ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1 \
          UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

.PHONY: all deps configure build run test test-mpi reference-docs san-configure test-sanitize fuzz fuzz-short validate bench clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

run: build
	$(BUILD)/bastion run $(EXAMPLE) --out $(OUT)
	@echo "Results in $(OUT)/ (open $(OUT)/result.pvd in ParaView: File > Open, then Apply)."

# docs/scenario-reference.md is printed from the schema (src/model/scenario_schema_*.cpp);
# the test cli_scenario_reference fails while it is stale.
reference-docs: build
	$(BUILD)/bastion keys --markdown > docs/scenario-reference.md

test: build
	cd $(BUILD) && ctest --output-on-failure -L default -j$(JOBS) --timeout 900
	@$(MAKE) --no-print-directory test-mpi

# The MPI build (own folder, -DBASTION_MPI=ON, OpenMPI from Debian) and its tests (label mpi:
# the same model on 1, 2 and 3 ranks against one rank, bit for bit; issue 15).
test-mpi: deps
	@cmake -S . -B $(MPI_BUILD) -DCMAKE_BUILD_TYPE=Release -DBASTION_MPI=ON >/dev/null
	@cmake --build $(MPI_BUILD) -j$(JOBS) --target mpi_tests
	cd $(MPI_BUILD) && ctest --output-on-failure -L mpi --timeout 900

# One clang-14 build with AddressSanitizer + UBSan (own folder) serves both: the default suite
# (test-sanitize) and the libFuzzer targets (fuzz: the scenario reader through `bastion check`'s
# path, the Gmsh reader and the checkpoint reader, FUZZ_RUNS executions each, scripts/fuzz.sh); fuzz-short is CI's pass.
san-configure:
	@bash scripts/install-fuzz-deps.sh
	@cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DBASTION_SANITIZE=ON >/dev/null

# The default suite's unit and cli tests under the sanitizers: they reach the readers, writers,
# materials, elements and the run loop; the verification tests (long physics runs of the same
# code, label verification) stay in `make test`, so CI (2 cores, 45 min for all of .ci/run) fits.
test-sanitize: san-configure
	@cmake --build $(SAN_BUILD) -j$(JOBS) --target unit_tests
	cd $(SAN_BUILD) && $(SAN_ENV) OMP_WAIT_POLICY=PASSIVE ctest --output-on-failure -L 'unit|cli' -j$(JOBS) --timeout 1800

fuzz: san-configure
	@cmake --build $(SAN_BUILD) -j$(JOBS) --target bastion fuzz_scenario fuzz_gmsh fuzz_checkpoint
	bash scripts/fuzz.sh $(SAN_BUILD) $(FUZZ_RUNS)

fuzz-short:
	@$(MAKE) --no-print-directory fuzz FUZZ_RUNS=3000

validate: build
	cd $(BUILD) && ctest --output-on-failure -L validate --timeout 3600

bench: build
	@for b in $(BUILD)/bench/*_bench; do echo "== $$b"; $$b; done

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(MPI_BUILD)
