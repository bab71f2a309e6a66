cmake_minimum_required(VERSION 3.20)
project(bastion VERSION 0.1.0 LANGUAGES CXX)

# Bastion: SPH + explicit FE solver for buried charges, internal explosions and penetration.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# No -ffast-math: bit-identical results across thread counts and IEEE NaN checks need strict FP.
# By default the code is built for the machine it runs on (-march=native: AVX2/AVX-512 and FMA
# where present); BASTION_PORTABLE=ON builds for any x86-64-v2 processor instead.
# -ffp-contract=off: no fused multiply-add contraction, so a native build gives the same bits as
# the portable one (only the vector width changes, never the rounding of an expression) and the
# reference numbers in docs/validation.md hold on every machine. See docs/validation.md, Speed.
# -fno-math-errno: sqrt without its errno branch, so that the pair loops vectorise it (errno is
# never read here; the results are the same bits).
option(BASTION_PORTABLE "Build for any x86-64-v2 processor instead of -march=native" OFF)
if(BASTION_PORTABLE)
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=x86-64-v2 -fno-math-errno -DNDEBUG")  # x86-64-v2 has no FMA to contract
else()
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native -ffp-contract=off -fno-math-errno -DNDEBUG")
endif()
# EIGEN_DONT_VECTORIZE: Eigen's small fixed-size products and reductions in scalar code. Vectorised,
# Eigen rounds differently by target: with AVX-512 it multiplies-and-adds in one rounding (its
# packets use FMA whatever -ffp-contract says) and its reductions' order follows the packet width,
# so a native build differed from the portable one at round-off (docs/validation.md, Speed).
add_compile_definitions(EIGEN_DONT_VECTORIZE)
# -Wno-psabi: the 4-lane vectors of core/lanes.hpp pass between inline functions of one build;
# without AVX (portable, sanitizer builds) the compilers warn that their calling convention differs
# from an AVX build's, which no interface here depends on.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-psabi)

# `make test-sanitize` and `make fuzz` (one build, clang): every target with AddressSanitizer +
# UndefinedBehaviorSanitizer; a UB report aborts (no recovery), so it cannot scroll by unnoticed.
# With clang the code is also instrumented for libFuzzer (coverage only: the tests run as
# usual) and the fuzz targets of tests/fuzz/ are built, so CI compiles one sanitizer build, not two.
option(BASTION_SANITIZE "Build with -fsanitize=address,undefined (and the fuzz targets with clang)" OFF)
if(BASTION_SANITIZE)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  else()
    add_compile_options(-fsanitize=address,undefined)
  endif()
  add_compile_options(-fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

configure_file(src/core/version.hpp.in ${CMAKE_BINARY_DIR}/generated/bastion_version.hpp)

# One library for the solver; each src/<concern>/ folder contributes its sources.
file(GLOB_RECURSE BASTION_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER BASTION_SOURCES EXCLUDE REGEX "src/app/.*")
# Distributed runs (issue 15): -DBASTION_MPI=ON links OpenMPI and compiles parallel/comm_mpi.cpp;
# the default build compiles the one-rank parallel/comm_serial.cpp and needs no MPI.
option(BASTION_MPI "Build with MPI (mpirun -np N bastion run ...)" OFF)
if(BASTION_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  list(FILTER BASTION_SOURCES EXCLUDE REGEX "src/parallel/comm_serial.cpp")
else()
  list(FILTER BASTION_SOURCES EXCLUDE REGEX "src/parallel/comm_mpi.cpp")
endif()
add_library(bastion_lib STATIC ${BASTION_SOURCES})
target_include_directories(bastion_lib PUBLIC src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bastion_lib PUBLIC OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus fmt::fmt
  nlohmann_json::nlohmann_json Eigen3::Eigen)
if(BASTION_MPI)
  target_link_libraries(bastion_lib PUBLIC MPI::MPI_CXX)
  target_compile_definitions(bastion_lib PUBLIC BASTION_MPI=1)
endif()
if(BASTION_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # The numerical kernels keep edge coverage but not libFuzzer's comparison tracing: their loop
  # bounds guide no mutation, and tracing every pair-loop compare took half of each fuzz
  # execution (perf: __sanitizer_cov_trace_cmp8 and const_cmp8, 45 %).
  set(BASTION_KERNEL_SOURCES ${BASTION_SOURCES})
  list(FILTER BASTION_KERNEL_SOURCES INCLUDE REGEX "src/(sph|neighbors|fem|materials|coupling)/")
  set_source_files_properties(${BASTION_KERNEL_SOURCES} PROPERTIES COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)
endif()

if(BASTION_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  foreach(target fuzz_scenario fuzz_gmsh fuzz_checkpoint)
    add_executable(${target} tests/fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE bastion_lib)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
# The same targets without libFuzzer (any compiler): the default suite replays the inputs that
# once crashed them (tests/data/malformed/fuzz_<target>/, tests/CMakeLists.txt).
foreach(target fuzz_checkpoint)
  add_executable(${target}_replay tests/fuzz/${target}.cpp tests/fuzz/replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE bastion_lib)
endforeach()

file(GLOB APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(bastion ${APP_SOURCES})
target_link_libraries(bastion PRIVATE bastion_lib CLI11::CLI11)
# The python helpers (plots) travel beside the binary, so `bastion plot` and `material --plot`
# work from any folder; `make install` puts them in share/bastion/tools.
file(GLOB BASTION_TOOLS CONFIGURE_DEPENDS tools/*.py)
foreach(tool ${BASTION_TOOLS})
  get_filename_component(tool_name ${tool} NAME)
  configure_file(${tool} ${CMAKE_BINARY_DIR}/tools/${tool_name} COPYONLY)
endforeach()
install(TARGETS bastion RUNTIME DESTINATION bin)
install(FILES ${BASTION_TOOLS} DESTINATION share/bastion/tools)

enable_testing()
add_subdirectory(tests)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
