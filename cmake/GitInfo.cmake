# Run at build time (cmake -P) so the commit and dirty flag are those of the build, not of
# the last configure. Writes OUT only when its content changes, so nothing rebuilds
# needlessly. Inputs: SRC (source dir), OUT (generated file), IN (template).
find_package(Git QUIET)
set(DPCHECK_GIT_COMMIT "unknown")
set(DPCHECK_GIT_DIRTY "false")
if(GIT_FOUND AND EXISTS "${SRC}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SRC}" rev-parse HEAD
                  OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc ERROR_QUIET)
  if(_rc EQUAL 0)
    set(DPCHECK_GIT_COMMIT "${_commit}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SRC}" status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE _status RESULT_VARIABLE _rc2 ERROR_QUIET)
    if(_rc2 EQUAL 0 AND NOT "${_status}" STREQUAL "")
      set(DPCHECK_GIT_DIRTY "true")
    endif()
  endif()
endif()
configure_file("${IN}" "${OUT}" @ONLY)
