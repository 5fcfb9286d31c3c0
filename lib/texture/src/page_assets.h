#pragma once
// The files compiled into the library for the results page (results_page.cpp): the viewer
// (third_party/model-viewer/model-viewer-umd.min.js) and the page's own script (results_page.js).
#include <string_view>

namespace auvnet::texture {

std::string_view model_viewer_script();
std::string_view results_page_script();

}  // namespace auvnet::texture
