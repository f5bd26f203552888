# pace_measure: how evenly objects travel — per frame u, s, world and screen position, steps and
# speed of scene paths and glTF nodes, their summary (cv, worst step), and the report as a table,
# JSON or CSV; the same from frames' Cryptomatte mattes (frame_matte_speed.h). `pace speed`, the
# review page and the retime report all measure through it (retime_figures.h: pace_export's retime
# with its figures, for the command line and the module).
pace_add_library(pace_measure
  SOURCES src/cryptomatte_coverage.cpp src/cryptomatte_layer.cpp src/frame_matte_speed.cpp src/node_speed.cpp src/position_speed.cpp
          src/retime_figures.cpp src/speed_report.cpp src/speed_samples.cpp src/still_objects.cpp src/trajectory_length.cpp
  # Public: speed_report.h returns nlohmann_json values; the samples name scene types; the retime
  # figures hold pace_export's result; frame_matte_speed.h lists frames as pace_image does.
  # OpenImageIO is private: cryptomatte_layer.h takes a plain CryptomatteHeader, so only
  # cryptomatte_header_oiio.h (the one conversion from OpenImageIO's header, for readers that link
  # OpenImageIO themselves) names an OpenImageIO type (cryptomatte_coverage.cpp reads the frames).
  PUBLIC pace_export pace_scene pace_world pace_image pace_anim nlohmann_json::nlohmann_json glm::glm
  PRIVATE pace_image_input OpenImageIO::OpenImageIO fmt::fmt)
