#pragma once
// Whether a frame file on disk is whole, and which channels it has, read through OpenEXR's core
// library and the PNG chunk layout without decoding a pixel: what `--skip-existing` and the farm's
// status ask of every frame, cheaply enough for thousands of frames and without OpenImageIO.

#include <string>
#include <vector>

namespace pace::image {

struct FrameFileCheck {
  bool complete = false;              // the header parses and every block of pixels is in the file
  std::vector<std::string> channels;  // in file order ("R", "G", "B", "A", "Z", ...); empty when not complete
};

// A file is told by its first bytes, whatever its extension:
//   EXR: OpenEXR reads the header and the offset table; every scanline block's leader must be
//        readable and its packed bytes must end within the file (a truncated file fails here).
//        Tiled and deep files are not frames pace writes: they count as not complete.
//   PNG: the signature, then every chunk's length and CRC, IHDR first, IEND last and at the very
//        end of the file. Channels as OpenImageIO names them: Y (grey), Y A, R G B, R G B A.
// Anything else, a missing file or a directory: not complete. Never throws for a bad file.
FrameFileCheck check_frame_file(const std::string& path);

}  // namespace pace::image
