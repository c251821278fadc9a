# The single user-facing executable: build/drft with subcommands.
file(GLOB DRFT_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The pictures (cairo), an output layer shared by the CLI and the Python module: the calibration's,
# behaviour maps (map.png / map.svg), trajectories, and a DEM map's pictures.
set(DRFT_PLOT_SOURCES calibrate_plots.cpp map_render.cpp trajectory_plot.cpp dem_map_pictures.cpp)
list(TRANSFORM DRFT_PLOT_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM DRFT_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/drft.cpp ${DRFT_PLOT_SOURCES})
add_library(drft_plots STATIC ${DRFT_PLOT_SOURCES})
target_include_directories(drft_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(drft_plots PUBLIC drft_calibration drft_dem drft_campaign PkgConfig::CAIRO)
# The map explorer page (tools/page/) embedded as string constants at build time.
set(DRFT_PAGE_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/generated/map_page_assets.hpp)
file(GLOB DRFT_PAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/map_page.*)
add_custom_command(
  OUTPUT ${DRFT_PAGE_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/page -DOUT=${DRFT_PAGE_ASSETS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/page/embed.cmake
  DEPENDS ${DRFT_PAGE_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/page/embed.cmake
  COMMENT "Embedding the map explorer page")
add_library(drft_tools STATIC ${DRFT_TOOL_SOURCES} ${DRFT_PAGE_ASSETS})
target_include_directories(drft_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(drft_tools PUBLIC drft_solver drft_dem drft_calibration drft_plots drft_campaign CLI11::CLI11 PkgConfig::CAIRO)
if(DRFT_WITH_MPI)
  target_link_libraries(drft_tools PUBLIC MPI::MPI_CXX)
  target_compile_definitions(drft_tools PUBLIC DRFT_WITH_MPI=1)
endif()

add_executable(drft ${CMAKE_CURRENT_SOURCE_DIR}/drft.cpp)
target_link_libraries(drft PRIVATE drft_tools)
set_target_properties(drft PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS drft RUNTIME DESTINATION bin)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/ DESTINATION share/drft)
