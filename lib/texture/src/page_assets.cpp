#include "page_assets.h"

// The assembler copies each file into the library's read-only data (.incbin), between two hidden
// labels: no generated source of a megabyte of escaped text to compile, and the files are found
// wherever the library is installed. CMake passes the paths (AUVNET_MODEL_VIEWER_JS,
// AUVNET_RESULTS_PAGE_JS) and makes this file depend on them.
#define AUVNET_EMBED(label, file)                      \
  asm(".pushsection .rodata\n"                         \
      ".global " #label "_begin\n"                     \
      ".hidden " #label "_begin\n"                     \
      ".global " #label "_end\n"                       \
      ".hidden " #label "_end\n" #label "_begin:\n"    \
      ".incbin \"" file "\"\n" #label "_end:\n"        \
      ".byte 0\n"                                      \
      ".popsection\n")

AUVNET_EMBED(auvnet_model_viewer_js, AUVNET_MODEL_VIEWER_JS);
AUVNET_EMBED(auvnet_results_page_js, AUVNET_RESULTS_PAGE_JS);

extern "C" const char auvnet_model_viewer_js_begin[], auvnet_model_viewer_js_end[];
extern "C" const char auvnet_results_page_js_begin[], auvnet_results_page_js_end[];

namespace auvnet::texture {

std::string_view model_viewer_script() {
  return {auvnet_model_viewer_js_begin, static_cast<size_t>(auvnet_model_viewer_js_end - auvnet_model_viewer_js_begin)};
}

std::string_view results_page_script() {
  return {auvnet_results_page_js_begin, static_cast<size_t>(auvnet_results_page_js_end - auvnet_results_page_js_begin)};
}

}  // namespace auvnet::texture
