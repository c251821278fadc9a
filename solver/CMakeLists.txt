# drft_common: units, config reading, errors, atomic files, metadata, progress.
file(GLOB DRFT_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(drft_common STATIC ${DRFT_COMMON_SOURCES})
target_include_directories(drft_common PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
add_dependencies(drft_common drft_git_hash)  # git_hash.hpp before metadata.cpp
target_link_libraries(drft_common PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen GSL::gsl
                                         SUNDIALS::cvode Threads::Threads)

# drft_solver: DRFT force model, CVODE integration, impacts, outcomes, maps.
file(GLOB DRFT_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(drft_solver STATIC ${DRFT_SOLVER_SOURCES})
target_link_libraries(drft_solver PUBLIC drft_common SUNDIALS::cvode SUNDIALS::nvecserial
                                         SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense GSL::gsl)
target_compile_definitions(drft_solver PRIVATE DRFT_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
