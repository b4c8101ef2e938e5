chiro_add_module(util
  SOURCES allocator.cpp check.cpp error.cpp field_check.cpp json_file.cpp natural_sort.cpp parallel_for.cpp statistics.cpp
    text.cpp
  DEPS nlohmann_json::nlohmann_json Threads::Threads)
