# The single user-facing executable: build/drft with subcommands.
file(GLOB DRFT_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM DRFT_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/drft.cpp ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_plots.cpp)
# The calibration pictures (cairo), an output layer shared by drft calibrate and the Python module.
add_library(drft_calibration_plots STATIC ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_plots.cpp)
target_include_directories(drft_calibration_plots PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(drft_calibration_plots PUBLIC drft_calibration PkgConfig::CAIRO)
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
target_link_libraries(drft_tools PUBLIC drft_solver drft_dem drft_calibration drft_calibration_plots drft_campaign CLI11::CLI11 PkgConfig::CAIRO)
if(DRFT_WITH_MPI)
  target_link_libraries(drft_tools PUBLIC MPI::MPI_CXX)
  target_compile_definitions(drft_tools PUBLIC DRFT_WITH_MPI=1)
endif()

add_executable(drft ${CMAKE_CURRENT_SOURCE_DIR}/drft.cpp)
target_link_libraries(drft PRIVATE drft_tools)
set_target_properties(drft PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS drft RUNTIME DESTINATION bin)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/ DESTINATION share/drft)
