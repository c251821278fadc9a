# Every JSON block and every drft command in README.md and docs/*.md parses or runs (--dry-run).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs_examples
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py $<TARGET_FILE:drft>
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(docs_examples PROPERTIES LABELS docs TIMEOUT 300)
endif()
if(Python3_Interpreter_FOUND)
  add_test(NAME docs_examples_self_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py $<TARGET_FILE:drft> --self-test)
  set_tests_properties(docs_examples_self_test PROPERTIES LABELS docs TIMEOUT 120)
endif()
