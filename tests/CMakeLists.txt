# tests/ mirrors the source tree; tests/e2e holds multi-process tests (label "e2e", "slow").

# External tools that some tests drive (CI installs them: scripts/install-deps.sh --with-extras).
# Found once here, so that a missing one is said at configure time; their tests carry the tool's
# name as a label and fail, never skip, without it (`ctest -LE "irace|chromium"` leaves them out).
# The Slurm test (tests/deploy) is the exception: it needs root and daemons, so it skips (exit 77)
# outside CI and fails under CI=true.
find_program(SHEPHERD_CHROMIUM NAMES chromium chromium-browser)
find_program(SHEPHERD_IRACE irace PATHS /usr/lib/R/site-library/irace/bin)
foreach(tool CHROMIUM IRACE)
  if(NOT SHEPHERD_${tool})
    string(TOLOWER ${tool} label)
    message(WARNING "${label} not found: the tests labelled '${label}' will fail "
                    "(scripts/install-deps.sh --with-extras, then re-run cmake; or leave them out "
                    "with ctest -LE ${label})")
  endif()
endforeach()
# shepherd_test_needs(TEST TOOL): TEST runs TOOL (CHROMIUM or IRACE) found above, given to it
# as the environment variable SHEPHERD_<TOOL>; labelled with the tool's name.
function(shepherd_test_needs test tool)
  string(TOLOWER ${tool} label)
  set_property(TEST ${test} APPEND PROPERTY LABELS ${label})
  if(SHEPHERD_${tool})
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT "SHEPHERD_${tool}=${SHEPHERD_${tool}}")
  endif()
endfunction()

# shepherd_test_support: header-only helpers shared by the test directories (testing/temp_dir.h).
add_library(shepherd_test_support INTERFACE)
target_include_directories(shepherd_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

foreach(dir common irace proto sim sense control eval engine local service client dashboard e2e experiment
    deploy pinned package)
  add_subdirectory(${dir})
endforeach()
