# Tests of the data-set file (the synthetic rows come from tests/gp/Synthetic.h).
ompl_deform_add_test(test_dataset dataset test_data_set.cpp)
