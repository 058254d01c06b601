# `cmake --install`: the binary, the example scenes, the documentation, a man page made from
# --help (man_page.cmake) and bash completion; and a Debian package of the same through CPack
# (`cpack -G DEB` in the build directory), with its Debian runtime dependencies declared.
include(GNUInstallDirs)
# `cpack` (and `make install`) install what the build made without rebuilding everything first,
# so that the package test never rebuilds the tree under the other tests' feet: build, then pack
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

install(TARGETS ambient RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ambient/scenes
        FILES_MATCHING PATTERN "*.toml")
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
install(FILES ${PROJECT_SOURCE_DIR}/scripts/ambient.bash-completion
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME ambient)

# the man page, regenerated whenever the binary changes
set(ambient_man ${PROJECT_BINARY_DIR}/ambient.1)
add_custom_command(OUTPUT ${ambient_man}
                   COMMAND ${CMAKE_COMMAND} -DAMBIENT=$<TARGET_FILE:ambient> -DVERSION=${PROJECT_VERSION}
                           -DOUT=${ambient_man} -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
                   DEPENDS ambient ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
                   COMMENT "man page ambient.1 from --help")
add_custom_target(ambient_man_page ALL DEPENDS ${ambient_man})
install(FILES ${ambient_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# the .deb: runtime dependencies are the Debian 12 packages of the libraries `ldd ambient`
# lists (dpkg -S), written out rather than computed so that the package builds without dpkg-dev
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ambient)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "ambient maintainers <ambient@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulate mechanical systems in an ambient medium and render them headless")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${AMBIENT_DEB_DEPENDS}")
set(CPACK_STRIP_FILES ON)
include(CPack)
