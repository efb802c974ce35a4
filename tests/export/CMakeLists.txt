# The exports read back by other tools' readers (ASE, an XML parser, h5py) and the HDF5
# C API; needs the system's python3 with python3-ase and python3-h5py.
find_package(HDF5 REQUIRED COMPONENTS C)
granclock_add_test(export_tests
  SOURCES test_export.cpp
  LIBS granclock_export granclock_run granclock_scene hdf5::hdf5
  LABELS unit)
