file(GLOB estimation_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ompl_deform_add_test(test_estimation estimation ${estimation_tests})
