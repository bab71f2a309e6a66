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
option(BASTION_PORTABLE "Build for any x86-64-v2 processor instead of -march=native" OFF)
if(BASTION_PORTABLE)
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=x86-64-v2 -DNDEBUG")  # x86-64-v2 has no FMA to contract
else()
  set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native -ffp-contract=off -DNDEBUG")
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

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
add_library(bastion_lib STATIC ${BASTION_SOURCES})
target_include_directories(bastion_lib PUBLIC src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bastion_lib PUBLIC OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus fmt::fmt
  nlohmann_json::nlohmann_json Eigen3::Eigen)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(bastion ${APP_SOURCES})
target_link_libraries(bastion PRIVATE bastion_lib CLI11::CLI11)

enable_testing()
add_subdirectory(tests)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
