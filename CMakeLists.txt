cmake_minimum_required(VERSION 3.16)
project(pipedomain LANGUAGES CXX)

# FIX_PIPEDOMAIN: pipe-domain seepage and parallel-bonded rock for Debian 12's LAMMPS.
# Layout: src/FIX_PIPEDOMAIN/core is plain C++ (no LAMMPS), the styles sit beside it.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PIPEDOMAIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PIPEDOMAIN_TESTS "Build the GoogleTest suite" ON)
set(PIPEDOMAIN_LAMMPS_HEADERS "/var/cache/pipedomain/lammps-headers" CACHE PATH
    "Headers from Debian's LAMMPS source package (fmt/, atom_vec.h, ...); tools/setup-debian.sh fills it")

set(PIPEDOMAIN_LAMMPS_2025 "" CACHE PATH
    "A LAMMPS 2025 tree (tools/build-lammps-2025.sh): build the package as its plugin instead")

find_package(MPI REQUIRED COMPONENTS CXX)
if(NOT PIPEDOMAIN_LAMMPS_2025)
  find_package(LAMMPS REQUIRED)
endif()
find_package(Eigen3 REQUIRED NO_MODULE)
# hypre (Debian libhypre-dev): distributed PCG + BoomerAMG for implicit and steady solves
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY NAMES HYPRE REQUIRED)

if(NOT PIPEDOMAIN_LAMMPS_2025 AND NOT EXISTS "${PIPEDOMAIN_LAMMPS_HEADERS}/fmt/format.h")
  message(FATAL_ERROR "LAMMPS source headers not found in ${PIPEDOMAIN_LAMMPS_HEADERS}; "
                      "run tools/setup-debian.sh or set -DPIPEDOMAIN_LAMMPS_HEADERS=...")
endif()

add_compile_options(-Wall -Wextra)
if(PIPEDOMAIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# LAMMPS-free numerics
file(GLOB PIPEDOMAIN_CORE_SOURCES CONFIGURE_DEPENDS src/FIX_PIPEDOMAIN/core/*.cpp)
add_library(pipedomain_core STATIC ${PIPEDOMAIN_CORE_SOURCES})
target_include_directories(pipedomain_core PUBLIC src/FIX_PIPEDOMAIN/core)
target_include_directories(pipedomain_core SYSTEM PRIVATE ${HYPRE_INCLUDE_DIR})
target_link_libraries(pipedomain_core PUBLIC MPI::MPI_CXX Eigen3::Eigen PRIVATE ${HYPRE_LIBRARY})
set_target_properties(pipedomain_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(PIPEDOMAIN_LAMMPS_2025)
  include(cmake/PipedomainPlugin.cmake)
else()
  # The LAMMPS styles of the package and the function that registers them
  file(GLOB PIPEDOMAIN_STYLE_SOURCES CONFIGURE_DEPENDS src/FIX_PIPEDOMAIN/*.cpp)
  list(FILTER PIPEDOMAIN_STYLE_SOURCES EXCLUDE REGEX "/main_[^/]*\\.cpp$")
  add_library(pipedomain_styles STATIC ${PIPEDOMAIN_STYLE_SOURCES})
  target_include_directories(pipedomain_styles PUBLIC src/FIX_PIPEDOMAIN)
  # The source-package headers come after Debian's installed ones; they only fill the gaps.
  target_include_directories(pipedomain_styles SYSTEM PUBLIC ${PIPEDOMAIN_LAMMPS_HEADERS})
  target_link_libraries(pipedomain_styles PUBLIC pipedomain_core LAMMPS::lammps MPI::MPI_CXX)
  # material files are also found in the package's potentials folder (PIPEDOMAIN_POTENTIALS
  # overrides it at configure time, e.g. for an installed copy)
  set(PIPEDOMAIN_POTENTIALS "${PROJECT_SOURCE_DIR}/potentials" CACHE PATH "folder of the package's material files")
  target_compile_definitions(pipedomain_styles PRIVATE PIPEDOMAIN_POTENTIALS="${PIPEDOMAIN_POTENTIALS}")
  set_target_properties(pipedomain_styles PROPERTIES POSITION_INDEPENDENT_CODE ON)

  add_executable(lmp_pipedomain src/FIX_PIPEDOMAIN/main_lmp_pipedomain.cpp)
  target_link_libraries(lmp_pipedomain PRIVATE pipedomain_styles)
endif()

add_executable(pipedomain_pack src/FIX_PIPEDOMAIN/main_pipedomain_pack.cpp)
target_link_libraries(pipedomain_pack PRIVATE pipedomain_core)

# cmake --install: the programs (or the plugin), the material files and the doc pages
include(GNUInstallDirs)
if(PIPEDOMAIN_LAMMPS_2025)
  install(TARGETS pipedomainplugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lammps/plugins)
else()
  # Debian's libraries are on the system path: the programs need no run path
  set_target_properties(lmp_pipedomain pipedomain_pack PROPERTIES BUILD_WITH_INSTALL_RPATH ON)
  install(TARGETS lmp_pipedomain RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(TARGETS pipedomain_pack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY potentials/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pipedomain/potentials)
install(DIRECTORY doc/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(PIPEDOMAIN_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(NOT PIPEDOMAIN_LAMMPS_2025)
  # Benchmarks: separate commands (tools/bench-*.sh), not tests
  add_executable(bench_polygon bench/bench_polygon.cpp)
  target_link_libraries(bench_polygon PRIVATE pipedomain_styles)
  add_executable(bench_memory bench/bench_memory.cpp)
  add_executable(bench_planarity bench/bench_planarity.cpp)
  target_link_libraries(bench_planarity PRIVATE pipedomain_core)
  add_executable(bench_solvers bench/bench_solvers.cpp)
  target_link_libraries(bench_solvers PRIVATE pipedomain_styles)
endif()
