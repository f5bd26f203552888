# pace_image: rendered images in memory and as files: written through OpenEXR and libpng, read
# through OpenImageIO. They stay behind this library's sources; its headers expose only glm and the
# standard library.
pace_add_library(pace_image
  SOURCES src/aov.cpp src/frame_list.cpp src/frame_pattern.cpp src/frame_rate.cpp src/image.cpp src/image_overlay.cpp src/cryptomatte.cpp src/exr_encoding.cpp src/image_output.cpp src/murmur_hash3.cpp
          src/pixel_memory.cpp src/png_encoding.cpp src/sequence_frames.cpp src/sequence_pattern.cpp src/speed_color_map.cpp src/srgb.cpp
  PUBLIC pace_base glm::glm
  PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR PNG::PNG fmt::fmt)
