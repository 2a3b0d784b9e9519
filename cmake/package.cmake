# The Debian package (CPack's DEB generator), built by scripts/package: heed_VERSION_ARCH.deb
# from the install rules in dist/CMakeLists.txt, installed under /usr. Its Depends are
# dpkg-shlibdeps' reading of the binary, not typed here (docs/design.md, "Install").
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME heed)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "Heed maintainers <maintainers@users.noreply.heed.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "teach a cobot an assembly sequence with plain-English advice")
# The long description; CPack puts the summary above it and indents it as Debian wants.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"Heed turns sentences such as 'Start with one yellow block' into precedence
constraints over the parts of an assembly, rejects contradictions with an
explanation, and keeps a hierarchical Q-learner rehearsing the assembly in a
simulator, shaped by the advice, so that after every sentence it shows the plan
the cobot would now execute. It comes as a REPL, a teaching page in a browser
(heed serve, also as a systemd service) and tools that reproduce the
experiments of De Winter et al. (Robotics 8(4):104, 2019).")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)       # heed_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)        # Depends: from dpkg-shlibdeps (dpkg-dev)
# Only pictures need them: heed --plot (gnuplot) and :graph / the page's graph (dot).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "graphviz, gnuplot-nox | gnuplot")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/dist/debian/postinst ${PROJECT_SOURCE_DIR}/dist/debian/prerm
    ${PROJECT_SOURCE_DIR}/dist/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
# Written beside CPackConfig.cmake; scripts/package and the test choose the output directory.
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
include(CPack)
