# tests/ mirrors the source tree; tests/e2e holds multi-process tests (label "e2e", "slow").
foreach(dir common sim control eval engine local service client e2e experiment deploy)
  add_subdirectory(${dir})
endforeach()
