cmake_minimum_required(VERSION 3.20)
project(spherofiber LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Portable x86-64 code and no FMA contraction: the same options and seed give the
# same numbers on every machine that builds this tree. -fno-math-errno only drops the errno
# branch around sqrt (values are unchanged).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -ffp-contract=off -fno-math-errno")

find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET petsc)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1) # locating the errors of YAML options files
find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
# CTest before CGAL: CGAL's config declares option(BUILD_TESTING ... OFF), which would win.
include(CTest)
find_package(CGAL REQUIRED) # header-only; its target brings GMP/MPFR (lib/tissue/voronoi_tissue.cpp)

file(GLOB_RECURSE SPHEROFIBER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/*.cpp)
# The one CGAL user compiles on its own, so that CGAL's -frounding-math (which its exact
# predicates need) stays off the numerical kernels.
set(CGAL_SOURCES ${CMAKE_SOURCE_DIR}/lib/tissue/voronoi_tissue.cpp)
list(REMOVE_ITEM SPHEROFIBER_SOURCES ${CGAL_SOURCES})
add_library(spherofiber_cgal OBJECT ${CGAL_SOURCES})
# The revision the run files record (lib/core/build_revision.hpp), looked up at every build.
set(BUILD_REVISION_SOURCE ${CMAKE_BINARY_DIR}/generated/build_revision.cpp)
add_custom_target(build_revision BYPRODUCTS ${BUILD_REVISION_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${BUILD_REVISION_SOURCE}
          -P ${CMAKE_SOURCE_DIR}/lib/core/build_revision.cmake)
add_library(spherofiber STATIC ${SPHEROFIBER_SOURCES} ${BUILD_REVISION_SOURCE})
add_dependencies(spherofiber build_revision)
# The vectorised element kernels: without trapping math the minimum-image selects if-convert
# (values are unchanged; see lib/energy/fiber_kernels.cpp and fiber_pass.cpp).
set_source_files_properties(${CMAKE_SOURCE_DIR}/lib/energy/fiber_kernels.cpp ${CMAKE_SOURCE_DIR}/lib/energy/fiber_pass.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fopenmp-simd")
foreach(target spherofiber spherofiber_cgal)
  target_include_directories(${target} PUBLIC ${CMAKE_SOURCE_DIR}/lib ${METIS_INCLUDE_DIR}
                                              ${MPI_CXX_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_link_libraries(${target} PUBLIC PkgConfig::PETSC PkgConfig::YAML MPI::MPI_CXX MPI::MPI_C
                                         ${HDF5_C_LIBRARIES} ${METIS_LIBRARY})
endforeach()
target_link_libraries(spherofiber_cgal PRIVATE CGAL::CGAL)
target_link_libraries(spherofiber PRIVATE spherofiber_cgal)
# The batched fan-area kernel vectorises only when floating-point operations may be executed
# speculatively; no trap is enabled anywhere, and the values are unchanged.
set_source_files_properties(${CMAKE_SOURCE_DIR}/lib/tissue/fan_area_batch.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fopenmp-simd")

add_subdirectory(app)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
