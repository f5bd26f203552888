# pace_compare: two frames or two sequences compared as idiff compares them (thresholds, percent of
# failing pixels, perceptual test), with each frame's verdict and the sequence's report.
pace_add_library(pace_compare
  SOURCES src/compare.cpp src/compare_report.cpp src/compare_sequence.cpp
  PUBLIC pace_image
  PRIVATE OpenImageIO::OpenImageIO fmt::fmt)
