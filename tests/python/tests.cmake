# The Python module's tests (pytest, Debian python3-pytest), one ctest per test file, run against
# build/python with the drft binary as the reference. Registered only when the module is built
# (DRFT_PYTHON_ENABLED: not in the sanitizer build, not without python3-dev / pybind11-dev).
if(DRFT_PYTHON_ENABLED)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _drft_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(_drft_no_pytest)
    message(STATUS "drft: Python tests off (no pytest: python3-pytest, tools/install-deps.sh)")
  else()
    file(GLOB _drft_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/test_*.py)
    foreach(t ${_drft_py_tests})
      get_filename_component(name ${t} NAME_WE)
      string(REPLACE "test_" "python_" test_name ${name})
      add_test(NAME ${test_name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
               WORKING_DIRECTORY ${CMAKE_CURRENT_LIST_DIR})
      set_tests_properties(${test_name} PROPERTIES LABELS python
        ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DRFT_BINARY=$<TARGET_FILE:drft>;DRFT_SOURCE_DIR=${CMAKE_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
    endforeach()
  endif()
endif()
