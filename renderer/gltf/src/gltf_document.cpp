#include "gltf_document.h"

#include <fstream>

#include <fmt/core.h>

namespace pace::gltf {
namespace {

struct Callbacks {
  const ExternalFiles* files;
  std::map<int, std::vector<std::uint8_t>>* images;
};

const ExternalFile* find_file(const std::string& name, void* user) {
  const ExternalFiles& files = *static_cast<Callbacks*>(user)->files;
  // tinygltf asks for JoinPath(base directory, name): pace gives it no base directory, and it also
  // tries "./name".
  const std::string key = name.rfind("./", 0) == 0 ? name.substr(2) : name;
  const auto found = files.find(key);
  return found == files.end() ? nullptr : &found->second;
}

bool file_exists(const std::string& name, void* user) { return find_file(name, user) != nullptr; }

std::string expand_file_path(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* error, const std::string& name, void* user) {
  const ExternalFile* file = find_file(name, user);
  if (file == nullptr) {
    *error = "not a file the asset names";
    return false;
  }
  std::ifstream in(file->path, std::ios::binary);
  if (!in) {
    *error = "cannot be opened";
    return false;
  }
  if (file->bytes > 0) {
    // A buffer: its byteLength from the start (check_document saw that the file is at least as long).
    out->resize(file->bytes);
    in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(file->bytes));
  } else {
    out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (in.bad() || (file->bytes > 0 && in.gcount() != static_cast<std::streamsize>(file->bytes))) {
    *error = "cannot be read";
    return false;
  }
  return true;
}

bool write_whole_file(std::string* error, const std::string&, const std::vector<unsigned char>&, void*) {
  *error = "pace does not write here";
  return false;
}

bool keep_encoded_image(tinygltf::Image*, const int index, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void* user) {
  (*static_cast<Callbacks*>(user)->images)[index].assign(bytes, bytes + size);
  return true;
}

std::string first_line(const std::string& text) {
  const std::size_t start = text.find_first_not_of(" \n");
  if (start == std::string::npos) return {};
  return text.substr(start, text.find('\n', start) - start);
}

}  // namespace

Document read_document(std::span<const std::uint8_t> json_text, std::optional<std::span<const std::uint8_t>> whole_glb,
                       const ExternalFiles& files, const LoadContext& context) {
  Document document;
  Callbacks callbacks{&files, &document.encoded_images};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&file_exists, &expand_file_path, &read_whole_file, &write_whole_file, &callbacks});
  loader.SetImageLoader(&keep_encoded_image, &callbacks);
  std::string error, warning;
  const bool read = whole_glb ? loader.LoadBinaryFromMemory(&document.model, &error, &warning, whole_glb->data(),
                                                            static_cast<unsigned int>(whole_glb->size()), "")
                              : loader.LoadASCIIFromString(&document.model, &error, &warning,
                                                           reinterpret_cast<const char*>(json_text.data()),
                                                           static_cast<unsigned int>(json_text.size()), "");
  if (!read) {
    const std::string reason = first_line(error);
    context.fail("", fmt::format("not a readable glTF file: {}", reason.empty() ? "tinygltf failed" : reason));
  }
  return document;
}

}  // namespace pace::gltf
