# drft_common: units, config reading, errors, outcomes, atomic files, metadata, progress,
# interruption. Used by the solver, the DEM, the campaign engine and the CLI.
file(GLOB DRFT_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(drft_common STATIC ${DRFT_COMMON_SOURCES})
target_include_directories(drft_common PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
add_dependencies(drft_common drft_git_hash)  # git_hash.hpp before metadata.cpp
target_link_libraries(drft_common PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen GSL::gsl
                                         SUNDIALS::cvode Threads::Threads)
