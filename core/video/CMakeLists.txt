chiro_add_module(video
  SOURCES source_probe.cpp
  DEPS chiro::util opencv_core opencv_imgcodecs opencv_videoio)
