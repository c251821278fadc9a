# The Python module: _drft (pybind11) built into build/python/drft beside a copy of the pure-Python
# package (tools/python/drft), so that PYTHONPATH=build/python makes `import drft` work
# (docs/python.md). It links the same libraries as the CLI.
file(GLOB DRFT_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_drft ${DRFT_PY_SOURCES})
# Not the CLI (drft_tools: CLI11, MPI); the pictures are their own output layer (drft_plots).
target_link_libraries(_drft PRIVATE drft_plots drft_calibration drft_solver drft_dem drft_campaign
                                    drft_common)
set(DRFT_PY_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/drft)
set_target_properties(_drft PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DRFT_PY_PACKAGE_DIR})

file(GLOB DRFT_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/drft/*.py)
set(DRFT_PY_COPIES "")
foreach(f ${DRFT_PY_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${DRFT_PY_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${DRFT_PY_PACKAGE_DIR}/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND DRFT_PY_COPIES ${DRFT_PY_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(drft_python ALL DEPENDS _drft ${DRFT_PY_COPIES})
