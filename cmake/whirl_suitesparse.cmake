# SuiteSparse 5 on Debian has neither a CMake config nor pkg-config files: KLU and its
# orderings are found by hand, for the build and again by an installed whirlConfig.cmake.
# Sets SUITESPARSE_INCLUDE_DIR and SUITESPARSE_LIBRARIES.
find_path(SUITESPARSE_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
set(SUITESPARSE_LIBRARIES "")
foreach(lib klu amd colamd btf suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND SUITESPARSE_LIBRARIES ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
