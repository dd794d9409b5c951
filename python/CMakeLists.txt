# The Python module `erlangen` (docs/python.md): a pybind11 binding of the library, built when
# pybind11, Python 3 (interpreter and headers) and NumPy are found, into the package folder
# ${CMAKE_BINARY_DIR}/python/erlangen/ (__init__.py, batch.py and the extension _erlangen*.so),
# importable with PYTHONPATH=build/python.
option(ERLANGEN_BUILD_PYTHON "Build the Python module when pybind11, Python 3 and NumPy are found" ON)
if(NOT ERLANGEN_BUILD_PYTHON)
  return()
endif()
if(ERLANGEN_SANITIZE)
  # An extension built with ASan cannot be loaded into an interpreter built without it.
  message(STATUS "erlangen Python module: not built with ERLANGEN_SANITIZE")
  return()
endif()

# The system interpreter, whose NumPy and pybind11 are Debian's: another python3 first on PATH
# (pyenv, a virtualenv) may have neither. -DPython3_EXECUTABLE=... picks another one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the erlangen module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  # pybind11's own search for Python must agree with the one above.
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "erlangen Python module: not built (needs pybind11-dev, python3-dev and python3-numpy)")
  return()
endif()
message(STATUS "erlangen Python module: for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, NumPy ${Python3_NumPy_VERSION})")

set(ERLANGEN_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/erlangen)
# NO_EXTRAS: no link-time optimization (the library is not built for it; it only slowed the link).
pybind11_add_module(_erlangen MODULE NO_EXTRAS src/module.cpp src/arrays.cpp src/results.cpp)
# The core library and, where the build splits them off (erlangen::generate, erlangen::render),
# the built-in surfaces and the outputs; all static and position-independent.
set(erlangen_python_libraries)
foreach(library erlangen_render erlangen_generate erlangen)
  if(TARGET ${library})
    list(APPEND erlangen_python_libraries ${library})
  endif()
endforeach()
target_link_libraries(_erlangen PRIVATE ${erlangen_python_libraries} nlohmann_json::nlohmann_json)
target_compile_options(_erlangen PRIVATE ${ERLANGEN_WARNINGS})
set_target_properties(_erlangen PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ERLANGEN_PYTHON_PACKAGE})

# The package's Python files, copied beside the extension whenever they change.
set(erlangen_python_sources erlangen/__init__.py erlangen/batch.py)
set(erlangen_python_copies)
foreach(source ${erlangen_python_sources})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/${source}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${CMAKE_BINARY_DIR}/python/${source}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source}
                     COMMENT "erlangen Python package: ${source}")
  list(APPEND erlangen_python_copies ${CMAKE_BINARY_DIR}/python/${source})
endforeach()
add_custom_target(erlangen_python ALL DEPENDS ${erlangen_python_copies} _erlangen)

