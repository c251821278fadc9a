# Writes OUT (a C++ header with drft::build_info::kGitHash) from the git commit of SRC, at build time,
# so that the hash in every output's metadata is that of the sources actually built. "-dirty" marks
# uncommitted changes to tracked files; "unknown" outside a git checkout. The file is rewritten only
# when the hash changes, so an unchanged tree recompiles nothing.
#   cmake -DSRC=<source dir> -DOUT=<header> -P tools/git_hash.cmake
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY "${SRC}" OUTPUT_VARIABLE hash
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT hash)
  set(hash "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no
                  WORKING_DIRECTORY "${SRC}" OUTPUT_VARIABLE changes ERROR_QUIET)
  if(changes)
    string(APPEND hash "-dirty")
  endif()
endif()
set(text "// Generated at build time by tools/git_hash.cmake.\n#pragma once\n\nnamespace drft::build_info {\ninline constexpr const char* kGitHash = \"${hash}\";\n}  // namespace drft::build_info\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE "${OUT}" "${text}")
endif()
