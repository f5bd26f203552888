#include "pace/gltf/accessor_bytes.h"

#include "accessor_reader.h"
#include "load_context.h"

namespace pace::gltf {

struct AccessorBytes::Checked {
  Checked(const tinygltf::Model& model, const std::string& file)
      : context{file, {}, {}, nullptr}, reader(model, context) {}
  LoadContext context;  // before reader, which keeps a pointer to it
  AccessorReader reader;
};

AccessorBytes::AccessorBytes(const tinygltf::Model& model, const std::string& file)
    : checked_(std::make_unique<Checked>(model, file)) {}
AccessorBytes::~AccessorBytes() = default;
AccessorBytes::AccessorBytes(AccessorBytes&&) noexcept = default;
AccessorBytes& AccessorBytes::operator=(AccessorBytes&&) noexcept = default;

std::vector<std::uint8_t> AccessorBytes::elements(int accessor, const std::string& used_at) const {
  return checked_->reader.packed_elements(accessor, used_at);
}

std::span<const std::uint8_t> AccessorBytes::view(int view, const std::string& used_at) const {
  return checked_->reader.view(view, used_at);
}

}  // namespace pace::gltf
