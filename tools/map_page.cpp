#include "map_page.hpp"

#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "map_page_assets.hpp"
#include "map_page_data.hpp"

namespace drft::cli {

std::string script_safe_json(const nlohmann::json& data) {
  const std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + text.size() / 64);
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else if (c == '\xE2' && k + 2 < text.size() && text[k + 1] == '\x80' && (text[k + 2] == '\xA8' || text[k + 2] == '\xA9')) {
      out += text[k + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      k += 2;
    } else {
      out += c;
    }
  }
  return out;
}

std::string hex_to_base64(const std::string& hex) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  for (std::size_t k = 0; k + 1 < hex.size(); k += 2) bytes += static_cast<char>(std::stoi(hex.substr(k, 2), nullptr, 16));
  std::string out;
  for (std::size_t k = 0; k < bytes.size(); k += 3) {
    const unsigned b0 = static_cast<unsigned char>(bytes[k]);
    const unsigned b1 = k + 1 < bytes.size() ? static_cast<unsigned char>(bytes[k + 1]) : 0;
    const unsigned b2 = k + 2 < bytes.size() ? static_cast<unsigned char>(bytes[k + 2]) : 0;
    const unsigned v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += k + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += k + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

std::string map_page_csp() {
  return "default-src 'none'; script-src 'sha256-" + hex_to_base64(page_assets::kScriptSha256) +
         "'; style-src 'sha256-" + hex_to_base64(page_assets::kStyleSha256) +
         "'; img-src data:; connect-src 'none'; base-uri 'none'; form-action 'none'";
}

namespace {
void replace_once(std::string& s, const std::string& key, const std::string& value) {
  const std::size_t at = s.find(key);
  if (at == std::string::npos) throw Error("map page template: no " + key);
  s.replace(at, key.size(), value);
}
}  // namespace

std::string map_page_html(const nlohmann::json& data) {
  std::string page = page_assets::kTemplate;
  // The data last: it is the only part not written by the project, so nothing in it is ever
  // searched for a placeholder.
  replace_once(page, "@CSP@", map_page_csp());
  replace_once(page, "@STYLE@", page_assets::kStyle);
  replace_once(page, "@SCRIPT@", page_assets::kScript);
  replace_once(page, "@DATA@", script_safe_json(data));
  return page;
}

std::size_t write_map_page(const std::vector<std::string>& dirs, const std::string& out_path) {
  const std::string page = map_page_html(map_page_data(dirs));
  write_file_atomic(out_path, page);
  return page.size();
}

}  // namespace drft::cli
