find_package(GTest REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)

# Plain C++ numerics, no LAMMPS, no MPI
add_executable(test_core test_parallel_bond_law.cpp test_disk_packing.cpp test_contact_search.cpp
                         test_planar_faces.cpp test_planarity_cache.cpp test_cell_pairs.cpp
                         test_seepage.cpp)
# Eigen gives the tests an independent direct solve of steady states
target_link_libraries(test_core PRIVATE pipedomain_core GTest::gtest GTest::gtest_main Eigen3::Eigen)
add_test(NAME core COMMAND test_core)

# Implicit and steady solves (core, no LAMMPS): Eigen on one rank, hypre on 1, 2 and 4
add_executable(test_solvers test_main.cpp test_solvers.cpp test_domain_halo.cpp test_network_build.cpp)
target_link_libraries(test_solvers PRIVATE pipedomain_core GTest::gtest)
# one ctest entry per rank count: NAME_np1, NAME_np2, NAME_np4
function(add_mpi_tests name target)
  foreach(np 1 2 4)
    add_test(NAME ${name}_np${np} COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root
             -np ${np} $<TARGET_FILE:${target}>)
    set_tests_properties(${name}_np${np} PROPERTIES PROCESSORS ${np})
  endforeach()
endfunction()
add_mpi_tests(solvers test_solvers)

# In-process LAMMPS instances (serial): physics of the styles and error messages
add_executable(test_styles test_main.cpp test_bond_parallel.cpp test_supporting_styles.cpp
                           test_pipedomain_polygon.cpp test_fix_pipedomain.cpp
                           test_fix_pipedomain_solvers.cpp test_errors.cpp)
target_link_libraries(test_styles PRIVATE pipedomain_styles GTest::gtest)
add_test(NAME styles COMMAND test_styles)
target_compile_definitions(test_styles PRIVATE PIPEDOMAIN_POTENTIALS_DIR="${PROJECT_SOURCE_DIR}/potentials")

# The same checks on 1, 2 and 4 ranks, each compared with a 1-rank run of the same scene
add_executable(test_mpi test_main.cpp test_mpi_consistency.cpp test_mpi_polygon.cpp test_mpi_flow.cpp)
target_link_libraries(test_mpi PRIVATE pipedomain_styles GTest::gtest)
add_mpi_tests(mpi test_mpi)

if(NOT PIPEDOMAIN_LAMMPS_2025)
  # The launcher itself: -h lists the package's styles
  add_test(NAME launcher_help COMMAND lmp_pipedomain -h)
  set_tests_properties(launcher_help PROPERTIES PASS_REGULAR_EXPRESSION "bond +parallel.*damping/local")
  # the styles print the paper's citation reminder (citeme)
  add_test(NAME launcher_citation COMMAND lmp_pipedomain -in ${CMAKE_CURRENT_SOURCE_DIR}/in.citation -log none)
  set_tests_properties(launcher_citation PROPERTIES PASS_REGULAR_EXPRESSION
                       "Shi, Zhang, Chen, Wang, Frontiers in Physics \\(2022\\)")
else()
  # the plugin in LAMMPS 2025's own lmp: it loads every style and the citation reminder comes
  add_test(NAME plugin_citation COMMAND ${LMP_EXECUTABLE} -var plugin $<TARGET_FILE:pipedomainplugin>
           -var deck ${CMAKE_CURRENT_SOURCE_DIR}/in.citation -in ${CMAKE_CURRENT_SOURCE_DIR}/in.plugin -log none)
  set_tests_properties(plugin_citation PROPERTIES PASS_REGULAR_EXPRESSION
                       "Loading plugin: 2D linear parallel bond.*Shi, Zhang, Chen, Wang, Frontiers in Physics \\(2022\\)"
                       ENVIRONMENT "LD_LIBRARY_PATH=${LMP_LIBRARY_DIR}:$ENV{LD_LIBRARY_PATH}")
endif()
# pipedomain_pack refuses what would hang or give a porosity above 1 (output regex; exit 2)
add_test(NAME pack_refuses_tiny_radius COMMAND pipedomain_pack -o pack_refused.data --radius 1e-6 0.015)
set_tests_properties(pack_refuses_tiny_radius PROPERTIES PASS_REGULAR_EXPRESSION "raise rmin")
add_test(NAME pack_refuses_hole_outside COMMAND pipedomain_pack -o pack_refused.data --hole 5 5 0.2)
set_tests_properties(pack_refuses_hole_outside PROPERTIES PASS_REGULAR_EXPRESSION "hole 1 reaches outside the box")
add_test(NAME pack_refuses_bad_numbers COMMAND pipedomain_pack -o pack_refused.data --box 0 1e400 0 1 --density 0)
set_tests_properties(pack_refuses_bad_numbers PROPERTIES PASS_REGULAR_EXPRESSION "not a finite number: 1e400")
# the sources follow .clang-format (clang-format is installed by tools/setup-debian.sh)
find_program(CLANG_FORMAT clang-format REQUIRED)
file(GLOB_RECURSE PIPEDOMAIN_FORMATTED CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.h
     ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/bench/*.cpp)
add_test(NAME clang_format COMMAND ${CLANG_FORMAT} --dry-run --Werror ${PIPEDOMAIN_FORMATTED})
