#pragma once
// Who may edit files through `pace serve`: only the person at the keyboard. A write route accepts
// only `Content-Type: application/json` (a cross-site page can send that only after a CORS
// preflight, which serve never grants), a `Host` that names the served address (DNS rebinding
// sends the attacker's name) and no `Origin` but the served one. With a --host other than the
// loopback, editing is off unless --allow-edits.

#include <optional>
#include <string>
#include <string_view>

#include "pace/review/timing_editor.h"

namespace pace::review {

struct EditAccess {
  std::string host;          // as served (--host)
  int port = 0;              // the port listened on
  bool allow_edits = false;  // --allow-edits
};

// 127.0.0.1, ::1, localhost and the rest of 127.0.0.0/8.
[[nodiscard]] bool is_loopback_host(std::string_view host) noexcept;

// Whether edits are on at all for `access`.
[[nodiscard]] bool edits_enabled(const EditAccess& access) noexcept;

// Why a write request with these headers is refused (403, or 415 for the content type), or
// nothing when it may go ahead. An absent header is passed as empty.
[[nodiscard]] std::optional<EditAnswer> refuse_edit(const EditAccess& access, std::string_view content_type,
                                                    std::string_view host_header, std::string_view origin);

}  // namespace pace::review
