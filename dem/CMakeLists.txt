# drft_dem: 2D soft-disc DEM (contact law, neighbour lists, beds, intruders).
# Depends on drft_common and the campaign engine (DEM maps), never on the solver.
file(GLOB DRFT_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(DRFT_DEM_SOURCES)
  add_library(drft_dem STATIC ${DRFT_DEM_SOURCES})
  target_link_libraries(drft_dem PUBLIC drft_common drft_campaign)
else()
  add_library(drft_dem INTERFACE)
  target_link_libraries(drft_dem INTERFACE drft_common)
endif()
# The contact kernels take sqrt of non-negative numbers only: no errno branch
# after each sqrtsd (results are unchanged, only errno handling is dropped).
set_source_files_properties(pair_forces.cpp contact_lanes.cpp wall_contacts.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
