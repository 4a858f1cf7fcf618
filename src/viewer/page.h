// The replay page of `keepaway3d view`: one self-contained HTML file (its
// script and style inline, nothing loaded from the network) with the decoded
// log and beliefs embedded as JSON. The page's own code is page.html in
// this folder, compiled into the binary.
#pragma once

#include <string>

#include "viewer/replay.h"

namespace ka::viewer {

// `beliefs` may be null (a real server's log). `title` is shown on the page.
std::string MakeReplayPage(const Replay& replay, const Beliefs* beliefs, const std::string& title);

// The embedded data alone (JSON), for tests.
std::string ReplayDataJson(const Replay& replay, const Beliefs* beliefs, const std::string& title);

}  // namespace ka::viewer
