# The exports read back by other tools' readers (ASE, an XML parser, h5py) and the HDF5
# C API; needs the system's python3 with python3-ase and python3-h5py.
find_package(HDF5 REQUIRED COMPONENTS C)
granclock_add_test(export_tests
  SOURCES test_export.cpp
  LIBS granclock_export granclock_run granclock_scene hdf5::hdf5
  LABELS unit)

# The XDMF export in ParaView's own readers (Debian's python3-paraview, under Xvfb).
find_program(PVPYTHON pvpython)
find_program(XVFB Xvfb)
if(PVPYTHON AND XVFB)
  add_test(NAME paraview_opens_the_exports
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_paraview.sh $<TARGET_FILE:granclock>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(paraview_opens_the_exports PROPERTIES LABELS paraview)
endif()
