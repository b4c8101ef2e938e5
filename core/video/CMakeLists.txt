chiro_add_module(video
  SOURCES source_probe.cpp frame_source.cpp frame_allocator.cpp frame_cache.cpp frame_loader.cpp blob_centroid.cpp blob_search.cpp
  DEPS chiro::math chiro::util Threads::Threads Eigen3::Eigen opencv_core opencv_imgcodecs opencv_videoio)
