ompl_deform_add_test(test_io io test_io.cpp)
