# Finds SuiteSparse's CHOLMOD (Debian 12 ships no CMake config for it) and defines the imported
# target CHOLMOD::CHOLMOD. CHOLMOD's supernodal factorization calls BLAS/LAPACK; on Debian the
# libblas.so.3 alternative decides which one (OpenBLAS once libopenblas0 is installed).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig)
foreach(component amd colamd camd ccolamd)
  string(TOUPPER ${component} upper)
  find_library(${upper}_LIBRARY ${component})
  list(APPEND CHOLMOD_DEPENDENCIES ${${upper}_LIBRARY})
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD REQUIRED_VARS CHOLMOD_LIBRARY CHOLMOD_INCLUDE_DIR SUITESPARSE_CONFIG_LIBRARY)
if(CHOLMOD_FOUND AND NOT TARGET CHOLMOD::CHOLMOD)
  add_library(CHOLMOD::CHOLMOD UNKNOWN IMPORTED)
  set_target_properties(CHOLMOD::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${CHOLMOD_DEPENDENCIES};${SUITESPARSE_CONFIG_LIBRARY}")
endif()
