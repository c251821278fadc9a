# DRFT_WITH_PYTHON: AUTO builds the Python module when Python 3 (Interpreter + Development) and
# pybind11 (Debian pybind11-dev) are found and says why not otherwise; ON requires them; OFF skips.
# A sanitizer build skips Python (the module would need the sanitizer runtime preloaded).
set(DRFT_PYTHON_ENABLED OFF)
if(DRFT_SANITIZE AND NOT DRFT_WITH_PYTHON STREQUAL "ON")
  message(STATUS "drft: Python module off (sanitizer build)")
elseif(NOT DRFT_WITH_PYTHON STREQUAL "OFF")
  if(DRFT_WITH_PYTHON STREQUAL "ON")
    set(_drft_py_required REQUIRED)
  endif()
  # Debian's interpreter, the one python3-numpy, python3-pytest and python3-matplotlib are for, even
  # when another python3 (pyenv, a venv) comes first on PATH; -DPython3_EXECUTABLE=... picks another.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the drft module")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module ${_drft_py_required})
  if(Python3_FOUND)
    find_package(pybind11 CONFIG ${_drft_py_required})
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(DRFT_PYTHON_ENABLED ON)
    message(STATUS "drft: Python module on (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")
  else()
    message(STATUS "drft: Python module off (needs python3-dev and pybind11-dev: tools/install-deps.sh)")
  endif()
endif()
if(DRFT_PYTHON_ENABLED)
  # The static libraries are linked into the module (a shared object): position-independent code.
  # -fno-semantic-interposition keeps the inlining of a non-PIC build, so the CLI does not slow down.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()
