# cmake -D BUILD_DIR=... -D VERSION=... -P check_install.cmake
# Installs the build into a fresh prefix under the system's temporary folder, checks the
# files land where GNUInstallDirs puts them, and runs the installed program there:
# --version, and a short run of an installed scene whose run file goes into the prefix
# (run from the prefix, so nothing lands elsewhere). The prefix goes, pass or fail.
set(tmp "$ENV{TMPDIR}")
if(NOT tmp)
  set(tmp /tmp)
endif()
string(RANDOM LENGTH 10 suffix)
set(PREFIX "${tmp}/granclock-install-${suffix}")
function(fail message)
  file(REMOVE_RECURSE "${PREFIX}")
  message(FATAL_ERROR "${message}")
endfunction()

execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  fail("cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed: ${status}")
endif()

set(program "${PREFIX}/bin/granclock")
set(scene "${PREFIX}/share/granclock/scenes/ci-small.toml")
foreach(file "${program}" "${scene}" "${PREFIX}/share/doc/granclock/README.md"
             "${PREFIX}/share/doc/granclock/CITATION.cff" "${PREFIX}/share/doc/granclock/movies.md")
  if(NOT EXISTS "${file}")
    fail("not installed: ${file}")
  endif()
endforeach()

execute_process(COMMAND "${program}" --version OUTPUT_VARIABLE version RESULT_VARIABLE status
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT status EQUAL 0 OR NOT version STREQUAL "${VERSION}")
  fail("${program} --version: exit ${status}, '${version}' (want ${VERSION})")
endif()

set(run "${PREFIX}/run/ci-small.h5")
execute_process(COMMAND "${program}" run "${scene}" --set output.duration=20 --quiet --out "${run}"
                WORKING_DIRECTORY "${PREFIX}" RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT EXISTS "${run}")
  fail("the installed program's run failed (exit ${status}): ${out}${err}")
endif()
if(NOT out MATCHES "ran ci-small\\+output.duration=20 to t = 20.0")
  fail("unexpected report of the installed program's run: ${out}")
endif()
file(REMOVE_RECURSE "${PREFIX}")
