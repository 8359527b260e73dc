# Formatting is part of the test command: every tracked C++ file is as .clang-format says
# (scripts/check-format.sh), and the check itself fails on a mis-formatted copy.
find_program(OMPL_DEFORM_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(NOT OMPL_DEFORM_CLANG_FORMAT)
  set(OMPL_DEFORM_CLANG_FORMAT clang-format)  # the check then fails, saying it is not found
endif()
add_test(NAME format_check
  COMMAND ${CMAKE_COMMAND} -E env CLANG_FORMAT=${OMPL_DEFORM_CLANG_FORMAT}
    bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
add_test(NAME format_check_detects_misformatting
  COMMAND ${CMAKE_COMMAND} -E env CLANG_FORMAT=${OMPL_DEFORM_CLANG_FORMAT}
    bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format_selftest.sh ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/selftest)
set_tests_properties(format_check format_check_detects_misformatting PROPERTIES LABELS format
  TIMEOUT 120)
