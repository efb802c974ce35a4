# Tests of granclock_runfile (and of granclock_files, its way of writing outputs). They
# open files with the HDF5 C API too, to check the layout independently of the reader.
find_package(HDF5 REQUIRED COMPONENTS C)
granclock_add_test(runfile_tests
  SOURCES test_header.cpp test_series.cpp test_checkpoint.cpp test_errors.cpp test_versions.cpp test_damage.cpp
          test_atomic_file.cpp test_support.cpp
  LIBS granclock_runfile granclock_files hdf5::hdf5
  LABELS unit)
