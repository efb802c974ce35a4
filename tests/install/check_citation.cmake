# cmake -D CITATION=CITATION.cff -D VERSION=... -P check_citation.cmake
# CITATION.cff must say the version project(VERSION) builds, and cite the paper.
file(READ "${CITATION}" text)
foreach(wanted "cff-version: 1.2.0" "title: granclock" "version: ${VERSION}"
               "title: Oscillatory phenomena of compartmentalized bidisperse granular gases")
  string(FIND "${text}" "\n${wanted}" at)
  string(FIND "${text}" " ${wanted}" indented)
  if(at EQUAL -1 AND indented EQUAL -1)
    message(FATAL_ERROR "${CITATION}: no line '${wanted}'")
  endif()
endforeach()
