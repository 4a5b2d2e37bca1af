# The Python module (pybind11, Debian's pybind11-dev): build/python/yieldscale/ is an importable
# package (PYTHONPATH=build/python). Built when pybind11 and Python's development files are found;
# it needs the libraries compiled position-independent (src/yieldscale/CMakeLists.txt).
pybind11_add_module(_yieldscale module.cpp)
target_link_libraries(_yieldscale PRIVATE ys_engine ys_campaign ys_analysis)
set(YS_PY_DIR ${PROJECT_BINARY_DIR}/python/yieldscale)
set_target_properties(_yieldscale PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${YS_PY_DIR})
add_custom_command(OUTPUT ${YS_PY_DIR}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/yieldscale/__init__.py
          ${YS_PY_DIR}/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/yieldscale/__init__.py VERBATIM)
add_custom_target(ys_python_package ALL DEPENDS ${YS_PY_DIR}/__init__.py _yieldscale)

if(YS_BUILD_TESTS)
  # The worked example under examples/ runs as a test (needs Debian's python3-pandas).
  add_test(NAME python.example COMMAND ${Python_EXECUTABLE}
    ${PROJECT_SOURCE_DIR}/examples/python_notebook.py ${CMAKE_CURRENT_BINARY_DIR}/example_work)
  set_tests_properties(python.example PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  # analyze(): stores, dumps and CSV files as `yieldscale analyze` takes them; atomic outputs.
  add_test(NAME python.analyze COMMAND ${Python_EXECUTABLE}
    ${PROJECT_SOURCE_DIR}/tests/python/test_analyze.py $<TARGET_FILE:yieldscale>)
  set_tests_properties(python.analyze PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
