# drft_calibration: DEM plate intrusions -> alpha(beta, gamma) and lambda -> a medium file (the
# orchestration of `drft calibrate` and drft.calibrate: spec, plate runs, analysis, job). It needs
# both the DEM and the solver's medium files, so it is a library of its own: drft_dem stays
# independent of the solver.
file(GLOB DRFT_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(drft_calibration STATIC ${DRFT_CALIBRATION_SOURCES})
target_link_libraries(drft_calibration PUBLIC drft_dem drft_solver)
