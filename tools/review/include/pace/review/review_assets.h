#pragma once
// The review page's own files, tools/review/page/{index.html, review.css, review.js}, built into
// pace (cmake/EmbedFiles.cmake) so that `pace review` and `pace serve` need nothing installed.

#include <string_view>

namespace pace::review {

// The text of the page file `name` ("index.html", "review.css", "review.js"); empty for any other.
std::string_view review_asset(std::string_view name) noexcept;

}  // namespace pace::review
