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
