# pace_image: rendered images in memory and as files: written through OpenEXR and libpng, read
# through OpenImageIO. They stay behind this library's sources; its headers expose only glm and the
# standard library.
# libdeflate: EXR zip chunks deflated several times faster than zlib (src/exr_zip.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(libdeflate REQUIRED IMPORTED_TARGET libdeflate)
pace_add_library(pace_image
  SOURCES src/aov.cpp src/frame_list.cpp src/frame_pattern.cpp src/frame_rate.cpp src/image.cpp src/image_overlay.cpp src/cryptomatte.cpp src/exr_encoding.cpp src/exr_scanline_chunks.cpp src/exr_zip.cpp src/half_floats.cpp src/image_output.cpp src/murmur_hash3.cpp
          src/png_encoding.cpp src/sequence_frames.cpp src/sequence_pattern.cpp src/speed_color_map.cpp src/srgb.cpp
  PUBLIC pace_base glm::glm
  PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR PNG::PNG fmt::fmt PkgConfig::libdeflate)
