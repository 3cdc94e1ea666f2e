# The Python module `uavca`: the pybind11 extension uavca._uavca and the package around it,
# assembled in build/python/uavca so that `PYTHONPATH=build/python /usr/bin/python3` imports
# it. Built for Debian's /usr/bin/python3 (its pybind11-dev, python3-dev and python3-numpy),
# whatever other python3 is on PATH.
set(Python3_EXECUTABLE /usr/bin/python3)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG REQUIRED)

set(UAVCA_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
pybind11_add_module(_uavca bindings/module.cpp bindings/json_bridge.cpp
                    bindings/python_planner.cpp bindings/run_bindings.cpp bindings/environment.cpp)
target_link_libraries(_uavca PRIVATE uavca_cli)
set_target_properties(_uavca PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${UAVCA_PYTHON_DIR}/uavca)

# The package's Python files, copied beside the extension whenever one changes.
file(GLOB uavca_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uavca/*.py)
set(uavca_python_copies "")
foreach(source ${uavca_python_sources})
  get_filename_component(name ${source} NAME)
  set(copy ${UAVCA_PYTHON_DIR}/uavca/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${copy}
                     DEPENDS ${source} VERBATIM)
  list(APPEND uavca_python_copies ${copy})
endforeach()
add_custom_target(uavca_python ALL DEPENDS ${uavca_python_copies} _uavca)

# The module's pytest suites, one CTest test a file (Debian's python3-pytest, run by
# /usr/bin/python3), each given the module and the command line it is checked against.
if(UAVCA_BUILD_TESTS)
  file(GLOB uavca_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test ${uavca_python_tests})
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${name} PROPERTIES
      TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${UAVCA_PYTHON_DIR};UAVCA_BIN=$<TARGET_FILE:uavca>;UAVCA_CACHE_DIR=${CMAKE_BINARY_DIR}/cache;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# The benchmark script, run for a few steps: it is a benchmark, not a test, so nothing is timed
# here; this only keeps it working.
if(UAVCA_BUILD_TESTS)
  add_test(NAME python_env_bench_quick
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/env_bench.py --quick)
  set_tests_properties(python_env_bench_quick PROPERTIES TIMEOUT 300
                       ENVIRONMENT "PYTHONPATH=${UAVCA_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

# The learning example, in brief (a few generations, four scenarios a planner): it must run to
# its end; what it learns in full is in the README.
if(UAVCA_BUILD_TESTS)
  set(uavca_learn_out ${CMAKE_CURRENT_BINARY_DIR}/learn-quick)
  add_test(NAME python_learn_heading_policy_quick
           COMMAND /bin/sh -c "rm -rf '${uavca_learn_out}' && '${Python3_EXECUTABLE}' '${PROJECT_SOURCE_DIR}/examples/learn_heading_policy.py' --quick --jobs 1 --out '${uavca_learn_out}'")
  set_tests_properties(python_learn_heading_policy_quick PROPERTIES TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${UAVCA_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
