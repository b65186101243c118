# One GoogleTest executable per test file; labels by folder (unit, validation, regression, cli).
find_package(GTest REQUIRED)
include(GoogleTest)
foreach(kind unit validation regression cli verify)
  file(GLOB tests CONFIGURE_DEPENDS ${kind}/*_test.cc)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE whirl::core whirl::stability whirl::transient
      GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
      WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WHIRL_EXE="$<TARGET_FILE:whirl>")
    gtest_discover_tests(${name} PROPERTIES LABELS ${kind} DISCOVERY_TIMEOUT 60)
  endforeach()
endforeach()

# The installed package found, built against and run by a consumer project (not under the
# sanitizers: the consumer would link the instrumented static libraries without them).
if(NOT WHIRL_SANITIZE)
  add_test(NAME InstallConsumer COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DWHIRL_EXE=$<TARGET_FILE:whirl> -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
  set_tests_properties(InstallConsumer PROPERTIES LABELS install)
endif()

# The Python module's tests (pytest), one ctest test per file: PythonResults, PythonExample, ...
if(WHIRL_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS python/test_*.py)
  foreach(src ${python_tests})
    get_filename_component(stem ${src} NAME_WE)
    string(REPLACE "test_" "" stem ${stem})
    string(SUBSTRING ${stem} 0 1 first)
    string(SUBSTRING ${stem} 1 -1 rest)
    string(TOUPPER ${first} first)
    add_test(NAME Python${first}${rest} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${src})
    set_tests_properties(Python${first}${rest} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WHIRL_EXE=$<TARGET_FILE:whirl>;WHIRL_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
  endforeach()
endif()
