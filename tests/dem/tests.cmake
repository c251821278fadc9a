# DEM helpers that are not ctest tests: the LAMMPS term-by-term comparison
# (needs `lmp`; run by hand, see docs/dem.md).
add_executable(dem_lammps_compare ${CMAKE_CURRENT_SOURCE_DIR}/dem/lammps_compare.cpp)
target_link_libraries(dem_lammps_compare PRIVATE drft_dem)
