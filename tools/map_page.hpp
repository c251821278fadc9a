// The map explorer page: one self-contained HTML file (no network, data inline) built from the
// page template, style and script in tools/page/ (embedded at build time) and the page data
// (map_page_data.hpp). The data goes into a <script type="application/json"> block, escaped so
// that no string from a config can end the block or become markup; a Content Security Policy
// allows only the page's own script and style (by hash), no network.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace drft::cli {

// JSON text safe inside a <script> element: '<', '>', '&', U+2028 and U+2029 as \u escapes;
// invalid UTF-8 replaced.
std::string script_safe_json(const nlohmann::json& data);

// Base64 of the bytes whose hex digits are given (a CSP hash source from a SHA-256 hex digest).
std::string hex_to_base64(const std::string& hex);

// The Content-Security-Policy of the page.
std::string map_page_csp();

// The whole page for this data.
std::string map_page_html(const nlohmann::json& data);

// Read the map directories and write the page atomically to `out_path`. Returns its size [bytes].
std::size_t write_map_page(const std::vector<std::string>& dirs, const std::string& out_path);

}  // namespace drft::cli
