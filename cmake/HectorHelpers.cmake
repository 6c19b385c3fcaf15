# Helpers shared by every module: one library per folder, explicit dependencies.

set(HECTOR_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor
    -Wno-unused-parameter)

function(hector_target_defaults target)
  target_compile_options(${target} PRIVATE ${HECTOR_WARNINGS})
  if(HECTOR_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(HECTOR_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
  target_compile_definitions(${target} PRIVATE HECTOR_SOURCE_DIR="${HECTOR_SOURCE_DIR}")
endfunction()

# hector_use_qp_data(TARGET): compiles HECTOR_QP_DATA_DIR (the unpacked QP test data, see
# hector_unpack_qp_data) into a test or benchmark that reads it.
function(hector_use_qp_data target)
  target_compile_definitions(${target} PRIVATE HECTOR_QP_DATA_DIR="${HECTOR_QP_DATA_DIR}")
endfunction()

# hector_unpack_qp_data(OUT_VAR): unpacks the QP test data sets of the repository,
# tests/data/qp/<set>.tar.xz for maros, mpc and hector, into <build>/data/qp/<set> (a fresh copy
# at every configure, about 1 s; an archive that changes re-runs the configure step) and sets
# OUT_VAR to <build>/data/qp. A missing archive is a configure error.
function(hector_unpack_qp_data out_var)
  set(archives ${HECTOR_SOURCE_DIR}/tests/data/qp)
  set(data ${CMAKE_BINARY_DIR}/data/qp)
  foreach(set maros mpc hector)
    set(archive ${archives}/${set}.tar.xz)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${archive})
    file(REMOVE_RECURSE ${data}/${set})
    file(ARCHIVE_EXTRACT INPUT ${archive} DESTINATION ${data})
  endforeach()
  set(${out_var} ${data} PARENT_SCOPE)
endfunction()

# hector_add_library(NAME SOURCES a.cc b.cc DEPS hector_common Eigen3::Eigen)
# Creates target hector_NAME with the include root src/.
function(hector_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(hector_${name} STATIC ${ARG_SOURCES})
    target_include_directories(hector_${name} PUBLIC ${HECTOR_SOURCE_DIR}/src)
    target_link_libraries(hector_${name} PUBLIC ${ARG_DEPS})
    hector_target_defaults(hector_${name})
  else()
    add_library(hector_${name} INTERFACE)
    target_include_directories(hector_${name} INTERFACE ${HECTOR_SOURCE_DIR}/src)
    target_link_libraries(hector_${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

# hector_add_test(NAME SOURCES x_test.cc DEPS hector_qp LABELS unit [NO_MAIN] [TIMEOUT s]
#                 [RUN_UNDER tools/with_xvfb.sh])
# One GoogleTest binary registered with ctest through gtest_discover_tests. RUN_UNDER names a
# wrapper that listing and every test case run through (the X display of the rendering tests);
# those tests share the resource lock "display", so no two wrappers start at the same time.
function(hector_add_test name)
  cmake_parse_arguments(ARG "NO_MAIN" "TIMEOUT;RUN_UNDER" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set(extra_properties "")
  if(ARG_RUN_UNDER)
    set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR ${ARG_RUN_UNDER})
    set(extra_properties RESOURCE_LOCK display)
  endif()
  if(ARG_NO_MAIN)
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock)
  else()
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  endif()
  target_include_directories(${name} PRIVATE ${HECTOR_SOURCE_DIR}/tests ${HECTOR_SOURCE_DIR}/src)
  hector_target_defaults(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  include(GoogleTest)
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                       ${extra_properties} DISCOVERY_TIMEOUT 60)
endfunction()

# hector_add_bench(NAME SOURCES x_bench.cc DEPS ...)
function(hector_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${HECTOR_SOURCE_DIR}/src ${HECTOR_SOURCE_DIR}/bench)
  hector_target_defaults(${name})
  # the flags the benchmarks report in their context (bench_context.h)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
  set(flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}")
  if(HECTOR_NATIVE)
    string(APPEND flags " -march=native")
  endif()
  string(STRIP "${flags}" flags)
  set(flags "${CMAKE_BUILD_TYPE}: ${flags}")
  target_compile_definitions(${name} PRIVATE HECTOR_BUILD_FLAGS="${flags}")
endfunction()
