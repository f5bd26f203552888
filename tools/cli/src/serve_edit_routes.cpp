#include "serve_edit_routes.h"

#include <optional>
#include <string>

namespace pace::cli {
namespace {

void answer(httplib::Response& response, const review::EditAnswer& result) {
  response.status = result.status;
  response.set_header("Cache-Control", "no-store");
  if (!result.etag.empty()) response.set_header("ETag", result.etag);
  response.set_content(result.body.dump(), "application/json");
}

std::string header_of(const httplib::Request& request, const char* name) {
  return request.has_header(name) ? request.get_header_value(name) : std::string();
}

std::optional<review::EditAnswer> refusal(const httplib::Request& request, const review::EditAccess& access) {
  return review::refuse_edit(access, header_of(request, "Content-Type"), header_of(request, "Host"),
                             header_of(request, "Origin"));
}

void add_target_routes(httplib::Server& server, const std::string& prefix, review::TimingTarget target,
                       review::TimingEditor& editor, review::LiveSession& session, const review::EditAccess& access) {
  const std::string pattern = prefix + "(.+)";  // the path arrives percent-decoded: names may hold '/' and '#'
  server.Get(pattern, [&editor, target](const httplib::Request& request, httplib::Response& response) {
    answer(response, editor.get(target, request.matches[1]));
  });
  server.Put(pattern,
             [&editor, &session, &access, target](const httplib::Request& request, httplib::Response& response) {
               if (const auto refused = refusal(request, access)) {
                 answer(response, *refused);
                 return;
               }
               std::optional<std::string> if_match;
               if (request.has_header("If-Match")) if_match = request.get_header_value("If-Match");
               const review::EditAnswer result = editor.put(target, request.matches[1], request.body, if_match);
               if (result.status == 200) session.reload();  // no settle delay: the file is whole already
               answer(response, result);
             });
}

}  // namespace

void add_edit_routes(httplib::Server& server, review::TimingEditor& editor, review::LiveSession& session,
                     const review::EditAccess& access) {
  add_target_routes(server, "/api/timing/", review::TimingTarget::object, editor, session, access);
  add_target_routes(server, "/api/named-timing/", review::TimingTarget::named, editor, session, access);
  server.Get("/api/named-timings", [&editor](const httplib::Request&, httplib::Response& response) {
    answer(response, editor.timing_names());
  });
}

void add_retime_route(httplib::Server& server, const std::filesystem::path& asset, const scene::AssetOptions& options,
                      const review::EditAccess& access) {
  server.Get("/api/timing/(.+)", [&asset, &options](const httplib::Request& request, httplib::Response& response) {
    answer(response, review::asset_node_timing(asset, options, request.matches[1]));
  });
  server.Post("/api/retime", [&asset, &options, &access](const httplib::Request& request, httplib::Response& response) {
    if (const auto refused = refusal(request, access)) {
      answer(response, *refused);
      return;
    }
    answer(response, review::retime_asset(asset, options, request.body));
  });
}

}  // namespace pace::cli
