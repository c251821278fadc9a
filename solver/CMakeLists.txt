# drft_solver: DRFT force model, CVODE integration, impacts, outcomes, the DRFT map spec and
# case evaluator (the map engine itself is drft_campaign, tools/campaign).
file(GLOB DRFT_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(drft_solver STATIC ${DRFT_SOLVER_SOURCES})
target_link_libraries(drft_solver PUBLIC drft_common drft_campaign SUNDIALS::cvode SUNDIALS::nvecserial
                                         SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense GSL::gsl)
target_compile_definitions(drft_solver PRIVATE DRFT_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
