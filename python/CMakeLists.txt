# The Python extension _keepaway3d (pybind11), into build/python: the package
# python/keepaway3d finds it there through PYTHONPATH (scripts/test.sh), and
# setup.py copies it into the package for `pip install .`.
pybind11_add_module(_keepaway3d keepaway3d_py.cc)
target_link_libraries(_keepaway3d PRIVATE ka_env ka_exp)
set_target_properties(_keepaway3d PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python")
