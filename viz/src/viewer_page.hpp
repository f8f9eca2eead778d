// The viewer's page template (src/viewer.html, compiled in by CMake): the scene JSON replaces
// the token kViewerSceneToken.
#pragma once

#include <string_view>

namespace jl2p::viz {

inline constexpr std::string_view kViewerSceneToken = "\"@@JL2P_SCENE@@\"";
extern const std::string_view kViewerPageTemplate;

}  // namespace jl2p::viz
