# The report (plots/make_report.py) built from a synthetic analysis.json; Python standard library
# plus Debian's python3-matplotlib and python3-numpy, hence /usr/bin/python3.
add_test(NAME report.figures COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py)
set_tests_properties(report.figures PROPERTIES LABELS report
  ENVIRONMENT "YS_PLOTS_DIR=${PROJECT_SOURCE_DIR}/plots")
# results/tables.py (the tables of docs/reproduction.md) on the same synthetic analysis.json.
add_test(NAME report.tables COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_tables.py)
set_tests_properties(report.tables PROPERTIES LABELS report)
