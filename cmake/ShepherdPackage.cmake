# Installation and the Debian package (scripts/package.sh; docs/deploy.md).
#
# `cmake --install` puts the three programs in bin/ and the shipped configurations (job files,
# experiment specs, manual designs, irace files, scenes) in share/shepherd/; the systemd units go
# to share/shepherd/systemd (copied to /etc by the administrator, never enabled by the package).
# The programs need no file at run time: their defaults are compiled in.
#
# `cpack -G DEB` makes shepherd_<version>_<arch>.deb. Its Depends line comes from
# dpkg-shlibdeps (the Debian 12 packages of the shared libraries the programs link), so it
# names exactly what the binaries need; tests/package checks that claim on the built package.
include(GNUInstallDirs)
install(TARGETS shepherd shepherd-master shepherd-worker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shepherd/configs
        PATTERN "target-runner" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
        GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/systemd/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shepherd/systemd)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME shepherd)
set(CPACK_PACKAGE_VENDOR "Shepherd")
set(CPACK_PACKAGE_CONTACT "Shepherd maintainers <shepherd@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "automatic design of robot-swarm control software for shepherding (master, worker, client)")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "shepherd (the command-line client), shepherd-master (the design service) and\n shepherd-worker (the simulator) of Shepherd, with its job files and\n scenarios in /usr/share/shepherd/configs.")
set(CPACK_GENERATOR DEB)
include(CPack)
