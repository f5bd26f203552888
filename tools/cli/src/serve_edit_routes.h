#pragma once
// `pace serve`'s write routes: the timing editor's GET and PUT /api/timing/NAME and
// /api/named-timing/NAME (tools/review timing_editor.h), behind the edit guard (edit_guard.h).
// A PUT that rewrote the file starts a new render at once (cancelling a superseded one).

#include <httplib.h>

#include <filesystem>

#include "pace/review/asset_retime.h"
#include "pace/review/edit_guard.h"
#include "pace/review/live_session.h"
#include "pace/review/timing_editor.h"

namespace pace::cli {

void add_edit_routes(httplib::Server& server, review::TimingEditor& editor, review::LiveSession& session,
                     const review::EditAccess& access);

// GET /api/timing/NAME of a node and POST /api/retime for a served glTF asset (asset_retime.h),
// the POST behind the same guard. The references
// must outlive the server.
void add_retime_route(httplib::Server& server, const std::filesystem::path& asset, const scene::AssetOptions& options,
                      const review::EditAccess& access);

}  // namespace pace::cli
