# libFuzzer targets (tests/fuzz/*.cpp), built only with -DDRFT_BUILD_FUZZ=ON and clang;
# tools/fuzz.sh configures build-fuzz/ (clang, ASan + UBSan, coverage instrumentation),
# builds them and runs them on a seed corpus from data/configs, data/media and data/beds.
if(DRFT_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DRFT_BUILD_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif()
  file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.cpp)
  foreach(src ${fuzz_sources})
    get_filename_component(fname ${src} NAME_WE)
    add_executable(${fname} ${src})
    target_link_libraries(${fname} PRIVATE drft_solver drft_dem drft_campaign)
    target_compile_options(${fname} PRIVATE -fsanitize=fuzzer)
    target_link_options(${fname} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${fname} PRIVATE DRFT_FUZZ_CONFIG_DIR="${CMAKE_SOURCE_DIR}/data/configs")
    set_target_properties(${fname} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endforeach()
endif()
