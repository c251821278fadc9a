# Extra registrations for the map builder (included by tests/CMakeLists.txt).
if(DRFT_WITH_MPI)
  add_test(NAME map_mpi_invariance
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/map_mpi_test.sh $<TARGET_FILE:drft> ${MPIEXEC_EXECUTABLE} 2
                   ${CMAKE_BINARY_DIR}/test-out/map/mpi)
  set_tests_properties(map_mpi_invariance PROPERTIES LABELS tools TIMEOUT 300)
endif()
if(DRFT_WITH_MPI)
  add_test(NAME dem_map_mpi_invariance
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/dem_map_mpi_test.sh $<TARGET_FILE:drft> ${MPIEXEC_EXECUTABLE} 2
                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-out/dem_map/mpi)
  set_tests_properties(dem_map_mpi_invariance PROPERTIES LABELS tools TIMEOUT 300)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME fit_dem_map_recovers_a_planted_medium
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/fit_dem_map_test.py $<TARGET_FILE:drft>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-out/fit_dem_map)
  set_tests_properties(fit_dem_map_recovers_a_planted_medium PROPERTIES LABELS tools TIMEOUT 300)
  add_test(NAME fit_dem_map_coefficients_recovers_a_planted_shape
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/fit_dem_map_coefficients_test.py
                   $<TARGET_FILE:drft> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-out/fit_dem_map_coefficients)
  set_tests_properties(fit_dem_map_coefficients_recovers_a_planted_shape PROPERTIES LABELS tools TIMEOUT 300)
endif()
