# drft_campaign: the behaviour-map engine shared by `drft map` (DRFT) and `drft dem map` (DEM):
# grid, case runner (threads), full and adaptive builders, checkpoint, rows, statistics.
# It knows nothing of either model: each supplies a case evaluator.
file(GLOB DRFT_CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(drft_campaign STATIC ${DRFT_CAMPAIGN_SOURCES})
target_link_libraries(drft_campaign PUBLIC drft_common)
