# Grades the example submission of the slides' "reading the report" frames and keeps what a student
# would see: the console output (CONSOLE) and the report folder (OUT, with its images).
#   cmake -DGRADE=.../grade -DSUBMISSION=folder -DOUT=report -DCONSOLE=report_console.txt -P grade_example.cmake
# The example has mistakes on purpose, so exit code 1 (some check did not pass) is what we expect;
# 0 or anything above 1 means the example no longer shows what the slides say.
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${GRADE}" "${SUBMISSION}" --no-hidden --out "${OUT}" --no-colour
  OUTPUT_FILE "${CONSOLE}" ERROR_VARIABLE errors RESULT_VARIABLE status)
if(NOT status EQUAL 1)
  file(READ "${CONSOLE}" console)
  message(FATAL_ERROR "grade_example.cmake: the grader exited with ${status}, expected 1 (some check "
    "fails on purpose)\n${console}${errors}")
endif()
