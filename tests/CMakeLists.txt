# tests/ mirrors the source tree; tests/e2e holds multi-process tests (label "e2e", "slow").
foreach(dir common sim control eval engine local service cli e2e experiment deploy)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
