# pace_image: rendered images in memory and as files: EXR written through OpenEXR, PNG by pace's own
# chunks, every zlib stream (EXR zip and zips chunks, PNG's IDAT) deflated by ISA-L's igzip, many
# times faster than zlib or libdeflate (src/zlib_stream.h), checked
# whole on disk through OpenEXR's core library and the PNG chunk layout (frame_file_check.h). They
# stay behind this library's sources; its headers expose only glm and the standard library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(libisal REQUIRED IMPORTED_TARGET libisal)
pace_add_library(pace_image
  SOURCES src/aov.cpp src/cryptomatte.cpp src/exr_encoding.cpp src/exr_scanline_chunks.cpp src/exr_zip.cpp
          src/frame_file_check.cpp src/frame_list.cpp src/frame_pattern.cpp src/frame_rate.cpp src/half_floats.cpp
          src/image.cpp src/image_output.cpp src/image_overlay.cpp src/murmur_hash3.cpp src/pixel_memory.cpp
          src/png_chunks.cpp src/png_encoding.cpp src/sequence_frames.cpp src/sequence_pattern.cpp
          src/speed_color_map.cpp src/srgb.cpp src/zlib_stream.cpp
  PUBLIC pace_base glm::glm
  PRIVATE OpenEXR::OpenEXR OpenEXR::OpenEXRCore ZLIB::ZLIB fmt::fmt PkgConfig::libisal)

# pace_image_input: image files read back through OpenImageIO (image_input.h), for the commands
# that look at frames (compare, review, sheet, gif, movie, speed --from-frames). A library of its
# own so that pace_image, and with it `pace render`, never loads OpenImageIO (docs/executables.md).
pace_add_library(pace_image_input
  SOURCES src/image_input.cpp
  PUBLIC pace_image
  PRIVATE OpenImageIO::OpenImageIO fmt::fmt)
