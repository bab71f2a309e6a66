# Every tests/<kind>/<name>_test.cpp is one GoogleTest executable; ctest labels by kind.
# Label "validate" (tests/validation/) runs only under `make validate`.
include(GoogleTest)
set(unit_targets "")
foreach(kind unit verification validation)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*_test.cpp)
  foreach(src ${TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE bastion_lib GTest::gtest GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
      BASTION_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BASTION_BINARY="$<TARGET_FILE:bastion>")
    add_dependencies(${name} bastion)
    if(kind STREQUAL "unit")
      list(APPEND unit_targets ${name})
    endif()
    # One label per test: "default-unit", "default-verification" (ctest -L takes a regular
    # expression, so -L default and -L unit both select it) or "validate". A list of two
    # labels is split again by gtest_discover_tests into more property/value pairs (LABELS
    # default, then "unit" read as a property name), which lost the kind and the environment.
    if(kind STREQUAL "validation")
      set(labels validate)
    else()
      set(labels default-${kind})
    endif()
    # Passive OpenMP waits: ctest -j runs several tests on few cores, and spinning threads
    # then steal the cores their own team needs (a 1 s test took over 100 s so).
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      PROPERTIES LABELS "${labels}" ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE" DISCOVERY_TIMEOUT 60)
  endforeach()
endforeach()

# Inputs that once crashed a fuzz target, replayed through it (tests/fuzz/replay_main.cpp); cwd
# examples/ as in scripts/fuzz.sh, so the target finds its scenario.
file(GLOB FUZZ_CHECKPOINT_FINDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/malformed/fuzz_checkpoint/*)
add_test(NAME fuzz_checkpoint_replay COMMAND fuzz_checkpoint_replay ${FUZZ_CHECKPOINT_FINDS}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(fuzz_checkpoint_replay PROPERTIES LABELS "default;unit" ENVIRONMENT "OMP_NUM_THREADS=1")
list(APPEND unit_targets fuzz_checkpoint_replay)

# `make test-sanitize` builds only these (with the binary) and runs labels unit and cli.
add_custom_target(unit_tests DEPENDS ${unit_targets} bastion)

# Command-line behaviour (malformed scenarios, examples) is tested through the real binary.
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:bastion> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_${name} PROPERTIES LABELS "default;cli")
endforeach()
# Under ASan the examples' check probes (up to 3e6 point-cycles each, 250 000-particle 3D
# examples among them) took 20 min: two cycles each reach every example's step.
if(BASTION_SANITIZE)
  set_tests_properties(cli_examples_check PROPERTIES ENVIRONMENT "BASTION_CHECK_PROBE_CYCLES=2")
endif()

# Distributed runs (issue 15; -DBASTION_MPI=ON): each tests/mpi/*_test.cpp under mpirun at 1,
# 2 and 3 ranks, label "mpi". Oversubscribed (more ranks than cores on a laptop or CI) and
# allowed as root (CI runs as root), with passive OpenMP waits and one thread a rank.
if(BASTION_MPI)
  add_custom_target(mpi_tests)
  file(GLOB MPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*_test.cpp)
  foreach(src ${MPI_TESTS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE bastion_lib GTest::gtest)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    add_dependencies(mpi_tests ${name})
    foreach(np 1 2 3)
      # No single-copy (CMA) transfers between ranks: containers often forbid the ptrace they need.
      add_test(NAME ${name}_np${np} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
        --allow-run-as-root --mca btl_vader_single_copy_mechanism none
        -x OMP_NUM_THREADS=1 -x OMP_WAIT_POLICY=PASSIVE $<TARGET_FILE:${name}>)
      set_tests_properties(${name}_np${np} PROPERTIES LABELS "mpi" TIMEOUT 600)
    endforeach()
  endforeach()
  # The command line on several ranks against one (tests/mpi/*.sh: binary, source, mpirun).
  file(GLOB MPI_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.sh)
  foreach(script ${MPI_CLI_TESTS})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME mpi_${name} COMMAND bash ${script} $<TARGET_FILE:bastion> ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE})
    set_tests_properties(mpi_${name} PROPERTIES LABELS "mpi" TIMEOUT 900)
  endforeach()
  add_dependencies(mpi_tests bastion)
endif()
