find_package(GTest REQUIRED)
file(GLOB SPHEROFIBER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(spherofiber-tests ${SPHEROFIBER_TEST_SOURCES} gtest_petsc_main.cpp)
target_link_libraries(spherofiber-tests PRIVATE spherofiber GTest::gtest)
target_compile_definitions(spherofiber-tests PRIVATE SPHEROFIBER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(spherofiber-tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS unit)

# The element, polygon and FIRE kernels and every term again on the portable (non-AVX2) path.
add_test(NAME unit.portable_kernels COMMAND spherofiber-tests --gtest_filter=FiberKernels.*:FiberTerms.*:FanKernels.*:FirePasses.*:TissueTermsPeriodic.*:Terms/EveryTerm.*)
set_tests_properties(unit.portable_kernels PROPERTIES ENVIRONMENT SPHEROFIBER_KERNELS=portable LABELS unit)
# And on the AVX2 path where the CPU has more (AVX-512 has its own fan-area kernel).
add_test(NAME unit.avx2_kernels COMMAND spherofiber-tests --gtest_filter=FiberKernels.RunsOnTheRequestedInstructionSet:FiberKernels.FusedEnergyIsTheEightLaneSumOnEveryInstructionSet:FanKernels.*:FirePasses.*:TissueTermsPeriodic.*:Terms/EveryTerm.*)
set_tests_properties(unit.avx2_kernels PROPERTIES ENVIRONMENT SPHEROFIBER_KERNELS=avx2 LABELS unit)

# The realisation queue on two ranks (the other tests run on one).
add_test(NAME unit.realization_queue_2ranks COMMAND mpiexec -n 2 --oversubscribe $<TARGET_FILE:spherofiber-tests> --gtest_filter=RealizationQueue.*)
set_tests_properties(unit.realization_queue_2ranks PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" LABELS unit)

# The fault-injection suite's write-failing shim (LD_PRELOAD).
add_library(sf-fault-shim SHARED fault_shim.c)
target_link_libraries(sf-fault-shim PRIVATE ${CMAKE_DL_LIBS})

# Command-line behaviour of the main executable: bad input, resume after a kill, ranks, faults.
foreach(script bad_input resume composite_resume ranks options_files fault_injection spheroid_setups)
  add_test(NAME cli.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script}.sh)
  set_tests_properties(cli.${script} PROPERTIES TIMEOUT 900
                       ENVIRONMENT "SPHEROFIBER_RUN=$<TARGET_FILE:spherofiber-run>;SF_FAULT_SHIM=$<TARGET_FILE:sf-fault-shim>" LABELS cli)
endforeach()

foreach(script spheroid jobs_quick jobs_figures)
  add_test(NAME cli.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script}.sh)
  set_tests_properties(cli.${script} PROPERTIES TIMEOUT 300
                       ENVIRONMENT "SPHEROFIBER_RUN=$<TARGET_FILE:spherofiber-run>;SPHEROFIBER_SPHEROID=$<TARGET_FILE:spherofiber-spheroid>" LABELS cli)
endforeach()
# Minutes each: ctest -LE long leaves them out.
set_tests_properties(cli.jobs_figures cli.options_files cli.composite_resume cli.jobs_quick PROPERTIES LABELS "cli;long")
set_tests_properties(cli.jobs_figures PROPERTIES TIMEOUT 2400) # every figure job in quick mode
# Under ctest -j the longest tests start first (COST orders them), so the rest fill the other core.
set_tests_properties(cli.jobs_figures PROPERTIES COST 1000)
set_tests_properties(cli.options_files PROPERTIES COST 500)

# No header of lib/ is included from a layer below it.
add_test(NAME layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py)
set_tests_properties(layers PROPERTIES LABELS unit)

# The analysis functions of the figure jobs, on synthetic data with known answers.
add_test(NAME analysis.fits COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_fits.py)
add_test(NAME analysis.fiber_fields COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_fiber_fields.py)
add_test(NAME analysis.spanning_fibers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_spanning_fibers.py)
add_test(NAME analysis.network_readings COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_network_readings.py)
add_test(NAME analysis.run_diff COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_run_diff.py)
add_test(NAME analysis.ensemble_status COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_ensemble_status.py)
add_test(NAME analysis.realisation_plan COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_realisation_plan.py)
add_test(NAME analysis.reproduction_pipeline COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_reproduction_pipeline.py)
add_test(NAME analysis.kernel_recheck COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_kernel_recheck.py)
add_test(NAME analysis.large_strain_readings COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_large_strain_readings.py)
add_test(NAME analysis.run_file_options COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_run_file_options.py)
add_test(NAME analysis.figure_panels COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_figure_panels.py)
set_tests_properties(analysis.fits analysis.fiber_fields analysis.spanning_fibers analysis.network_readings analysis.run_diff
                     analysis.ensemble_status analysis.realisation_plan analysis.reproduction_pipeline analysis.kernel_recheck
                     analysis.large_strain_readings analysis.run_file_options analysis.figure_panels PROPERTIES LABELS unit)
