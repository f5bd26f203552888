# pace_pictures: pictures of motion and of sequences — a drawing canvas, the speed plot, the strobe
# image, contact sheets, animated GIFs and H.264 movies (libav*, Debian's, through pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(libav REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pace_add_library(pace_pictures
  SOURCES src/animated_gif.cpp src/contact_sheet.cpp src/movie_encoder.cpp src/plot_canvas.cpp
          src/plot_sequence.cpp src/plot_speed.cpp src/speed_shading.cpp src/strobe_image.cpp
  # Public: plot_canvas.h exposes OpenImageIO's ImageBuf; the plots draw measure's samples; the speed
  # shading gives the sequence pipeline its colours.
  PUBLIC pace_measure pace_scene pace_sequence pace_world pace_image OpenImageIO::OpenImageIO
  PRIVATE pace_image_input pace_trace fmt::fmt PkgConfig::libav)
