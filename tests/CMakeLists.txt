# doctest suite: unit tests per engine unit (tests/unit) and whole-run validation (tests/validation).
file(GLOB RSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
add_executable(rsph_unit_tests unit/main.cpp ${RSPH_UNIT_TESTS})
target_link_libraries(rsph_unit_tests PRIVATE rsph_engine doctest::doctest rsph_warnings)
target_compile_definitions(rsph_unit_tests PRIVATE RSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME unit COMMAND rsph_unit_tests)
target_compile_definitions(rsph_unit_tests PRIVATE RSPH_BINARY="$<TARGET_FILE:rsph>")
add_dependencies(rsph_unit_tests rsph)

file(GLOB RSPH_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/test_*.cpp)
add_executable(rsph_validation_tests unit/main.cpp ${RSPH_VALIDATION_TESTS})
target_link_libraries(rsph_validation_tests PRIVATE rsph_engine doctest::doctest rsph_warnings)
target_compile_definitions(rsph_validation_tests PRIVATE RSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME validation COMMAND rsph_validation_tests)
