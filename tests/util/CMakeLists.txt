ompl_deform_add_test(test_util util test_util.cpp test_csv_line.cpp test_number_parser.cpp)
