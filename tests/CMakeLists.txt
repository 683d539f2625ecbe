find_package(GTest REQUIRED)
include(GoogleTest)

# Independent references the tests compare against (e.g. the finite-volume Darcy fill oracle).
file(GLOB TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS support/*.cpp)
add_library(lcmsph_test_support STATIC ${TEST_SUPPORT_SOURCES})
target_include_directories(lcmsph_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(lcmsph_test_support PUBLIC lcmsph_core)
lcmsph_warnings(lcmsph_test_support)

# Fast unit tests: one gtest binary, one file per unit under test.
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
add_executable(lcmsph_unit_tests ${UNIT_TEST_SOURCES})
target_link_libraries(lcmsph_unit_tests PRIVATE lcmsph_core lcmsph_test_support GTest::gtest_main)
lcmsph_warnings(lcmsph_unit_tests)
target_compile_definitions(lcmsph_unit_tests PRIVATE LCMSPH_EXAMPLES="${CMAKE_SOURCE_DIR}/examples")
gtest_discover_tests(lcmsph_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Command-line tests: run the real `lcmsph` binary on case files (bad input, outputs).
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(lcmsph_cli_tests ${CLI_TEST_SOURCES})
target_link_libraries(lcmsph_cli_tests PRIVATE lcmsph_core GTest::gtest_main)
lcmsph_warnings(lcmsph_cli_tests)
target_compile_definitions(lcmsph_cli_tests PRIVATE
  LCMSPH_BINARY="$<TARGET_FILE:lcmsph>"
  LCMSPH_CAD_HELPER="$<TARGET_FILE:lcmsph-cad>"
  LCMSPH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LCMSPH_EXAMPLES="${CMAKE_SOURCE_DIR}/examples")
add_dependencies(lcmsph_cli_tests lcmsph)
gtest_discover_tests(lcmsph_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# Validation against analytic solutions (paper section 5.1): slower, whole simulations.
file(GLOB VALIDATION_TEST_SOURCES CONFIGURE_DEPENDS validation/*.cpp)
add_executable(lcmsph_validation_tests ${VALIDATION_TEST_SOURCES})
target_link_libraries(lcmsph_validation_tests PRIVATE lcmsph_core lcmsph_test_support GTest::gtest_main)
lcmsph_warnings(lcmsph_validation_tests)
target_compile_definitions(lcmsph_validation_tests PRIVATE
  LCMSPH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LCMSPH_EXAMPLES="${CMAKE_SOURCE_DIR}/examples")
gtest_discover_tests(lcmsph_validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation TIMEOUT 1800)

# The structure and the docs: no include runs against the layering of src/; every relative link in
# README.md and docs/ resolves, and no tracked file cites a document outside the repository.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME Structure.Layering
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/structure/check_layering.py ${CMAKE_SOURCE_DIR})
add_test(NAME Docs.LinksAndCitations
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${CMAKE_SOURCE_DIR})
set_tests_properties(Structure.Layering Docs.LinksAndCitations PROPERTIES LABELS structure)
