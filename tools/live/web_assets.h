#pragma once
// The live page's files (tools/live/web/), embedded by CMake at build time: nothing is fetched from
// elsewhere when the page runs.

#include <string_view>

namespace hashire::tools {

extern const std::string_view kLivePage;    // index.html
extern const std::string_view kLiveScript;  // live.js
extern const std::string_view kLiveStyle;   // live.css

}  // namespace hashire::tools
