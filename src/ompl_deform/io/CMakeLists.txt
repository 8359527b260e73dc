# Input and output path checks shared by every reader and writer (lowest module: no deps).
ompl_deform_add_module(io)
