# Common settings for every Shepherd target.
#
# -ffp-contract=off: no fused multiply-add, so the same genome, scenario and seed give the
# same score bit for bit whatever the compiler decides to contract (see docs/determinism.md).
function(shepherd_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -ffp-contract=off)
  if(SHEPHERD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
    # GCC 12 at -O3 reports impossible std::string overlaps ("accessing 9223372036854775810 or
    # more bytes", GCC bug 105329) for plain `"text" + std::string`: kept as a warning, not an
    # error, so Release builds with -Werror work. CI's RelWithDebInfo (-O2) never emits it.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${target} PRIVATE -Wno-error=restrict)
    endif()
  endif()
endfunction()

# shepherd_library(NAME SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# A component library whose public headers live in ./include/shepherd/<component>/.
function(shepherd_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  shepherd_defaults(${name})
endfunction()

# shepherd_test(NAME SOURCES ... LIBS ... [LABELS ...] [TIMEOUT seconds])
# One GoogleTest executable registered with CTest, labelled (e.g. "slow", "e2e").
function(shepherd_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  shepherd_defaults(${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    ENVIRONMENT "SHEPHERD_BINARY_DIR=${PROJECT_BINARY_DIR};SHEPHERD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  else()
    set_tests_properties(${name} PROPERTIES LABELS "unit")
  endif()
endfunction()
