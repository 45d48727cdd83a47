# The package as a plugin for LAMMPS 2025 (its PLUGIN package). -DPIPEDOMAIN_LAMMPS_2025=<dir>
# takes either layout:
#   a tree   as tools/build-lammps-2025.sh makes it: src/ (the source) and build/ (liblammps.so,
#            lmp and the generated headers);
#   a prefix where a shared-library LAMMPS was installed (cmake --install, as cluster modules
#            provide): lib/cmake/LAMMPS and include/lammps. LAMMPS installs only the headers of
#            its library interface, so -DPIPEDOMAIN_LAMMPS_SOURCE=<the src/ folder of the same
#            LAMMPS version> supplies the rest (atom_vec.h, lammpsplugin.h, ...).
# Makes pipedomainplugin.so (`plugin load` it in that lmp) and, with PIPEDOMAIN_TESTS, the test
# suite linked against that LAMMPS.
set(PIPEDOMAIN_LAMMPS_SOURCE "" CACHE PATH
    "With an installed LAMMPS: its source's src/ folder (the headers LAMMPS does not install)")
set(PIPEDOMAIN_PLUGIN_HEADERS atom_vec.h lammpsplugin.h special.h tokenizer.h version.h)
if(EXISTS "${PIPEDOMAIN_LAMMPS_2025}/src/src/lammpsplugin.h"
   AND EXISTS "${PIPEDOMAIN_LAMMPS_2025}/build/liblammps.so")
  set(LMP_SRC "${PIPEDOMAIN_LAMMPS_2025}/src/src")
  set(LMP_BUILD "${PIPEDOMAIN_LAMMPS_2025}/build")
  add_library(LAMMPS::lammps SHARED IMPORTED)
  set_target_properties(LAMMPS::lammps PROPERTIES IMPORTED_LOCATION "${LMP_BUILD}/liblammps.so"
                        INTERFACE_INCLUDE_DIRECTORIES "${LMP_SRC};${LMP_BUILD}"
                        INTERFACE_COMPILE_DEFINITIONS "PIPEDOMAIN_LAMMPS_2025;LAMMPS_SMALLBIG")
  set(LMP_EXECUTABLE "${LMP_BUILD}/lmp")
  set(LMP_LIBRARY_DIR "${LMP_BUILD}")
else()
  find_package(LAMMPS CONFIG QUIET PATHS "${PIPEDOMAIN_LAMMPS_2025}" NO_DEFAULT_PATH)
  if(NOT LAMMPS_FOUND)
    message(FATAL_ERROR "PIPEDOMAIN_LAMMPS_2025=${PIPEDOMAIN_LAMMPS_2025} is neither a LAMMPS "
                        "tree (src/src/lammpsplugin.h and build/liblammps.so; run "
                        "tools/build-lammps-2025.sh) nor an install prefix with "
                        "lib/cmake/LAMMPS (a LAMMPS built with BUILD_SHARED_LIBS=on)")
  endif()
  if(NOT LAMMPS_VERSION VERSION_GREATER_EQUAL 20250204)
    message(FATAL_ERROR "the LAMMPS in ${PIPEDOMAIN_LAMMPS_2025} is version ${LAMMPS_VERSION}; "
                        "the plugin needs 4Feb2025 or later (Debian's 2022 library: configure "
                        "without PIPEDOMAIN_LAMMPS_2025)")
  endif()
  set(missing "")
  foreach(h ${PIPEDOMAIN_PLUGIN_HEADERS})
    if(NOT EXISTS "${PIPEDOMAIN_LAMMPS_SOURCE}/${h}")
      list(APPEND missing ${h})
    endif()
  endforeach()
  if(missing)
    list(JOIN missing ", " missing)
    message(FATAL_ERROR "an installed LAMMPS lacks headers the plugin needs (${missing}): set "
                        "-DPIPEDOMAIN_LAMMPS_SOURCE to the src/ folder of the source of LAMMPS "
                        "${LAMMPS_VERSION} (now: '${PIPEDOMAIN_LAMMPS_SOURCE}')")
  endif()
  # the source's headers must be of the installed version: plugins see LAMMPS's class layouts
  file(STRINGS "${PIPEDOMAIN_LAMMPS_SOURCE}/version.h" source_version REGEX "LAMMPS_VERSION ")
  string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _ "${source_version}")
  set(months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND months "${CMAKE_MATCH_2}" month)
  math(EXPR source_number "${CMAKE_MATCH_3} * 10000 + (${month} + 1) * 100 + ${CMAKE_MATCH_1}")
  if(NOT source_number EQUAL LAMMPS_VERSION)
    message(FATAL_ERROR "PIPEDOMAIN_LAMMPS_SOURCE is LAMMPS ${source_number} "
                        "(${PIPEDOMAIN_LAMMPS_SOURCE}/version.h), the installed library "
                        "${LAMMPS_VERSION}: use the source of the installed version")
  endif()
  # installed headers first; the source only fills the gaps
  set_property(TARGET LAMMPS::lammps APPEND PROPERTY INTERFACE_INCLUDE_DIRECTORIES
               "${PIPEDOMAIN_LAMMPS_SOURCE}")
  set_property(TARGET LAMMPS::lammps APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS
               PIPEDOMAIN_LAMMPS_2025)
  find_program(LMP_EXECUTABLE lmp PATHS "${PIPEDOMAIN_LAMMPS_2025}/bin" NO_DEFAULT_PATH)
  # an installed lmp has no run path: without LD_LIBRARY_PATH it may load another liblammps.so.0
  # (Debian's), as module files avoid by setting it
  get_filename_component(LMP_LIBRARY_DIR "${LAMMPS_DIR}/../.." ABSOLUTE)
  message(STATUS "pipedomain: plugin for the LAMMPS ${LAMMPS_VERSION} installed in "
                 "${PIPEDOMAIN_LAMMPS_2025}, headers from ${PIPEDOMAIN_LAMMPS_SOURCE}")
endif()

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
