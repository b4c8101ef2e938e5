chiro_add_module(util
  SOURCES check.cpp error.cpp natural_sort.cpp text.cpp
  DEPS)
