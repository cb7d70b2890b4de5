# Property-based tests (rapidcheck + GoogleTest), label `properties`. RC_PARAMS controls the
# number of cases and the seed (see README, "Fuzzing pillow and extract").
set(FUNSHEET_EXTRA_TEST_LIBS rapidcheck rapidcheck_gtest)
funsheet_test_suite(properties_tests properties ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
