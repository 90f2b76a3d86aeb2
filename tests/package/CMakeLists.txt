# The Debian package (cmake/ShepherdPackage.cmake): built with CPack from this build tree,
# installed with dpkg into a throw-away root and run from there. Label "package" (and "slow":
# CPack strips and compresses the three programs); ctest -L package.
add_test(NAME package_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package_test PROPERTIES
  LABELS "package;slow" TIMEOUT 600 SKIP_RETURN_CODE 77)
