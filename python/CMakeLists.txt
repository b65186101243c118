# The Python module `whirl` (pybind11 on the API of include/whirl/), built into build/python
# (PYTHONPATH=build/python) and installed into the prefix's site-packages.
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(whirl_python module.cc results.cc overrides.cc)
set_target_properties(whirl_python PROPERTIES OUTPUT_NAME whirl
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(whirl_python PRIVATE whirl::api)
# site-packages below the install prefix, e.g. lib/python3.11/site-packages.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
  "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '.', 'base': '.'}))"
  OUTPUT_VARIABLE WHIRL_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(NORMAL_PATH WHIRL_PYTHON_SITE)
install(TARGETS whirl_python LIBRARY DESTINATION ${WHIRL_PYTHON_SITE})
