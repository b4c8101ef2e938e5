chiro_add_module(util
  SOURCES allocator.cpp check.cpp error.cpp natural_sort.cpp statistics.cpp text.cpp
  DEPS)
