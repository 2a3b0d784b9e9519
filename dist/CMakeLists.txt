# Installing heed like any Debian tool (issue 24, docs/design.md "Install"): the binary, the
# shipped assemblies and transcripts, the docs, man pages and bash completion made at build
# time from heed's own --help, and a systemd unit for heed serve. The .deb (CPack) is in
# cmake/package.cmake; scripts/package builds it.

# help2man is in the test set of scripts/install-deps, not the run set: scripts/run builds the
# heed program alone (docs/design.md, "Install sets"), so a tree without tests may lack it and
# then has no man pages; the tests (which check them) and scripts/package need it.
find_program(HEED_HELP2MAN help2man)  # Debian: help2man
if(NOT HEED_HELP2MAN AND HEED_BUILD_TESTS)
  message(FATAL_ERROR "help2man is missing: the man pages and their tests need it (scripts/install-deps test installs it)")
elseif(NOT HEED_HELP2MAN)
  message(STATUS "help2man not found: this tree makes no man pages (scripts/install-deps test installs it)")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The man pages: heed(1) and heed-SUBCOMMAND(1) by help2man from --help, with the
# hand-written sections of man/*.h2m; heed-assembly(5) written by hand. All gzipped, as
# Debian ships them.
set(HEED_MAN_DIR ${CMAKE_CURRENT_BINARY_DIR}/man)
set(HEED_MAN_OUTPUTS)
if(HEED_HELP2MAN)
  file(GLOB HEED_MAN_INCLUDES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/man/*.h2m)
  configure_file(heed-assembly.5.in ${CMAKE_CURRENT_BINARY_DIR}/heed-assembly.5 @ONLY)
  add_custom_command(
    OUTPUT ${HEED_MAN_DIR}/man1.stamp ${HEED_MAN_DIR}/man5/heed-assembly.5.gz
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${HEED_MAN_DIR}/man1
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/from_help.py man $<TARGET_FILE:heed> ${HEED_MAN_DIR}/man1
            ${CMAKE_CURRENT_SOURCE_DIR}/man ${PROJECT_VERSION}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/from_help.py gzip ${CMAKE_CURRENT_BINARY_DIR}/heed-assembly.5
            ${HEED_MAN_DIR}/man5/heed-assembly.5.gz
    COMMAND ${CMAKE_COMMAND} -E touch ${HEED_MAN_DIR}/man1.stamp
    DEPENDS heed ${CMAKE_CURRENT_SOURCE_DIR}/from_help.py ${HEED_MAN_INCLUDES} ${CMAKE_CURRENT_BINARY_DIR}/heed-assembly.5
    COMMENT "Writing the man pages from heed --help"
    VERBATIM)
  set(HEED_MAN_OUTPUTS ${HEED_MAN_DIR}/man1.stamp ${HEED_MAN_DIR}/man5/heed-assembly.5.gz)
endif()

# The bash completion, from the same --help.
set(HEED_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/heed.bash)
add_custom_command(
  OUTPUT ${HEED_COMPLETION}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/from_help.py completion $<TARGET_FILE:heed> ${HEED_COMPLETION}
  DEPENDS heed ${CMAKE_CURRENT_SOURCE_DIR}/from_help.py ${CMAKE_CURRENT_SOURCE_DIR}/heed.bash.in
  COMMENT "Writing the bash completion from heed --help"
  VERBATIM)
add_custom_target(heed_dist ALL DEPENDS ${HEED_MAN_OUTPUTS} ${HEED_COMPLETION})

install(TARGETS heed RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assemblies/ DESTINATION ${CMAKE_INSTALL_DATADIR}/heed/assemblies
        FILES_MATCHING PATTERN "*.toml" PATTERN "transcripts" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assemblies/transcripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/heed/transcripts)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
if(HEED_HELP2MAN)
    install(DIRECTORY ${HEED_MAN_DIR}/man1 ${HEED_MAN_DIR}/man5 DESTINATION ${CMAKE_INSTALL_MANDIR})
endif()
install(FILES ${HEED_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME heed)
# The unit names the installed binary by its absolute path, so it is written at install time
# for the prefix then given (cmake --install --prefix, or /usr for the .deb); systemd reads
# PREFIX/lib/systemd/system for /usr and /usr/local alike.
install(CODE "
  set(HEED_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(HEED_DOCDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}\")
  string(RANDOM LENGTH 12 heed_unit_tmp)
  set(heed_unit_tmp \"${CMAKE_CURRENT_BINARY_DIR}/unit-\${heed_unit_tmp}\")
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/heed.service.in\" \"\${heed_unit_tmp}/heed.service\" @ONLY)
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/lib/systemd/system\" TYPE FILE FILES \"\${heed_unit_tmp}/heed.service\")
  file(REMOVE_RECURSE \"\${heed_unit_tmp}\")
")
