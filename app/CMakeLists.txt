add_executable(spherofiber-run spherofiber_run.cpp)
target_link_libraries(spherofiber-run PRIVATE spherofiber)

add_executable(spherofiber-spheroid spheroid_relax.cpp)
target_link_libraries(spherofiber-spheroid PRIVATE spherofiber)

add_executable(spherofiber-bench-network bench_network.cpp)
target_link_libraries(spherofiber-bench-network PRIVATE spherofiber)

add_executable(spherofiber-bench-tissue bench_tissue.cpp)
target_link_libraries(spherofiber-bench-tissue PRIVATE spherofiber)

# `make bench` builds and runs the benchmarks; they print their figures and are never tests.
add_custom_target(bench
  COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1 $<TARGET_FILE:spherofiber-bench-network>
  COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1 $<TARGET_FILE:spherofiber-bench-tissue>
  DEPENDS spherofiber-bench-network spherofiber-bench-tissue
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  USES_TERMINAL)
