# Regenerates generated/theo/version.hpp from `git describe` at every build (not only at configure
# time), rewriting it only when the text changes, so provenance never names a stale commit.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE THEO_GIT_DESCRIBE
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT THEO_GIT_DESCRIBE)
  set(THEO_GIT_DESCRIBE "unknown")
endif()
configure_file(${SRC}/tools/cli/version.hpp.in ${OUT} @ONLY)
