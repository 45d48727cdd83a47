# The package as a plugin for LAMMPS 2025 (its PLUGIN package), built against the LAMMPS tree
# that tools/build-lammps-2025.sh makes: src/ (the source) and build/ (liblammps.so, lmp and
# the generated headers). Configure with -DPIPEDOMAIN_LAMMPS_2025=<that tree>. Makes
# pipedomainplugin.so (`plugin load` it in that lmp) and, with PIPEDOMAIN_TESTS, the test
# suite linked against that LAMMPS.
set(LMP_SRC "${PIPEDOMAIN_LAMMPS_2025}/src/src")
set(LMP_BUILD "${PIPEDOMAIN_LAMMPS_2025}/build")
if(NOT EXISTS "${LMP_SRC}/lammpsplugin.h" OR NOT EXISTS "${LMP_BUILD}/liblammps.so")
  message(FATAL_ERROR "PIPEDOMAIN_LAMMPS_2025=${PIPEDOMAIN_LAMMPS_2025} holds no LAMMPS with the "
                      "PLUGIN package (src/src/lammpsplugin.h, build/liblammps.so); run "
                      "tools/build-lammps-2025.sh")
endif()
add_library(LAMMPS::lammps SHARED IMPORTED)
set_target_properties(LAMMPS::lammps PROPERTIES IMPORTED_LOCATION "${LMP_BUILD}/liblammps.so"
                      INTERFACE_INCLUDE_DIRECTORIES "${LMP_SRC};${LMP_BUILD}"
                      INTERFACE_COMPILE_DEFINITIONS "PIPEDOMAIN_LAMMPS_2025;LAMMPS_SMALLBIG")

file(GLOB PIPEDOMAIN_STYLE_SOURCES CONFIGURE_DEPENDS src/FIX_PIPEDOMAIN/*.cpp)
list(FILTER PIPEDOMAIN_STYLE_SOURCES EXCLUDE REGEX "/main_[^/]*\\.cpp$")
add_library(pipedomain_styles STATIC ${PIPEDOMAIN_STYLE_SOURCES})
target_include_directories(pipedomain_styles PUBLIC src/FIX_PIPEDOMAIN)
target_link_libraries(pipedomain_styles PUBLIC pipedomain_core LAMMPS::lammps MPI::MPI_CXX)
set(PIPEDOMAIN_POTENTIALS "${PROJECT_SOURCE_DIR}/potentials" CACHE PATH "folder of the package's material files")
target_compile_definitions(pipedomain_styles PRIVATE PIPEDOMAIN_POTENTIALS="${PIPEDOMAIN_POTENTIALS}")
set_target_properties(pipedomain_styles PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(pipedomainplugin MODULE src/FIX_PIPEDOMAIN/plugin/pipedomain_plugin.cpp)
target_link_libraries(pipedomainplugin PRIVATE pipedomain_styles)
set_target_properties(pipedomainplugin PROPERTIES PREFIX "" SUFFIX ".so")
