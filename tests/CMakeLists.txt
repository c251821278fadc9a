include(GoogleTest)

# One test executable per area; test files are discovered by name (*_test.cpp).
function(drft_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    DRFT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    DRFT_BINARY="$<TARGET_FILE:drft>"
    DRFT_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(${name} drft)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir})
endfunction()

drft_test_suite(drft_common_tests common drft_common)
drft_test_suite(drft_campaign_tests campaign drft_campaign)
drft_test_suite(drft_solver_tests solver drft_solver)
drft_test_suite(drft_dem_tests dem drft_dem)
drft_test_suite(drft_tools_tests tools drft_tools)

# Extra registrations (scripts, MPI runs) live beside the suites they belong to.
file(GLOB extra_cmake CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(f ${extra_cmake})
  include(${f})
endforeach()

if(DRFT_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
    foreach(src ${bench_sources})
      get_filename_component(bname ${src} NAME_WE)
      add_executable(${bname} ${src})
      target_link_libraries(${bname} PRIVATE drft_tools benchmark::benchmark)
      target_compile_definitions(${bname} PRIVATE DRFT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
      set_target_properties(${bname} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
    endforeach()
  endif()
endif()
