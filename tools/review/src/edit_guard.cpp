#include "pace/review/edit_guard.h"

#include <algorithm>
#include <cctype>

#include <fmt/core.h>

namespace pace::review {
namespace {

std::string lowercase(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return result;
}

// The media type of a Content-Type value, without parameters or spaces, in lower case.
std::string media_type(std::string_view content_type) {
  std::string type = lowercase(content_type.substr(0, content_type.find(';')));
  type.erase(std::remove_if(type.begin(), type.end(), [](unsigned char c) { return std::isspace(c) != 0; }),
             type.end());
  return type;
}

// "host:port" as a browser writes it in Host (an IPv6 address in brackets).
std::string authority(std::string_view host, int port) {
  return host.find(':') != std::string_view::npos ? fmt::format("[{}]:{}", host, port)
                                                  : fmt::format("{}:{}", host, port);
}

bool names_served_address(const EditAccess& access, std::string_view host_header) {
  const std::string host = lowercase(host_header);
  if (host == authority(lowercase(access.host), access.port)) return true;
  // The loopback answers to its other names too; a rebinding attacker's name is never one.
  return is_loopback_host(access.host) &&
         (host == authority("localhost", access.port) || host == authority("127.0.0.1", access.port) ||
          host == authority("::1", access.port));
}

EditAnswer refused(int status, std::string message) { return {status, {{"error", std::move(message)}}, {}}; }

}  // namespace

bool is_loopback_host(std::string_view host) noexcept {
  return host == "localhost" || host == "::1" || host.substr(0, 4) == "127.";
}

bool edits_enabled(const EditAccess& access) noexcept { return access.allow_edits || is_loopback_host(access.host); }

std::optional<EditAnswer> refuse_edit(const EditAccess& access, std::string_view content_type,
                                      std::string_view host_header, std::string_view origin) {
  if (!edits_enabled(access)) {
    return refused(403,
                   fmt::format("editing is off: pace serve listens on {}, not the loopback (--allow-edits turns it on)",
                               access.host));
  }
  if (media_type(content_type) != "application/json")
    return refused(415, fmt::format("expected Content-Type: application/json, got \"{}\"", content_type));
  if (!names_served_address(access, host_header))
    return refused(
        403, fmt::format("Host \"{}\" is not the served address {}", host_header, authority(access.host, access.port)));
  if (!origin.empty()) {
    const std::string_view scheme = "http://";
    if (origin.substr(0, scheme.size()) != scheme || !names_served_address(access, origin.substr(scheme.size())))
      return refused(
          403,
          fmt::format("Origin \"{}\" is not this page's: edits come only from the page pace serve serves", origin));
  }
  return std::nullopt;
}

}  // namespace pace::review
