#include "report/report_page.hpp"

#include <filesystem>

#include "core/base/error.hpp"
#include "core/base/file_output.hpp"
#include "report/report_data.hpp"

namespace bitsim::report {
namespace {

// `text` with `marker` replaced by `with` (the template holds each marker once).
std::string replaced(std::string text, const std::string& marker, std::string_view with) {
  const auto at = text.find(marker);
  if (at == std::string::npos) throw core::RunError("report page template: no " + marker);
  return text.replace(at, marker.size(), with);
}

// The data as JSON that can stand inside a <script> element whatever names it holds: every "<"
// written \u003c (the same JSON), so that no "</script" or "<!--" in a folder or part name can
// end the element or change how the page is read; invalid UTF-8 in a name replaced, not fatal.
std::string script_safe(const nlohmann::ordered_json& data) {
  const std::string json = data.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  std::string out;
  out.reserve(json.size());
  for (char c : json) out += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return out;
}

// A library's text with the scheme of the addresses in its comments dropped ("www.chartjs.org"):
// the page names no address it could be asked to fetch. XHTML's namespace name, which three.js
// makes its canvas in (document.createElementNS("http://www.w3.org/1999/xhtml", ...)), is a
// name, never fetched, that must stay whole: it is written as two joined string literals, the
// same string at run time, so that no address stands in the page.
std::string without_url_schemes(std::string_view text) {
  constexpr std::string_view xhtml = "\"http://www.w3.org/1999/xhtml\"";
  constexpr std::string_view joined = "\"http:/\" + \"/www.w3.org/1999/xhtml\"";
  std::string out(text);
  for (std::size_t at = 0; (at = out.find(xhtml, at)) != std::string::npos; at += joined.size())
    out.replace(at, xhtml.size(), joined);
  for (const std::string scheme : {"https://", "http://"})
    for (std::size_t at; (at = out.find(scheme)) != std::string::npos;) out.erase(at, scheme.size());
  return out;
}

}  // namespace

std::string report_page(const nlohmann::ordered_json& data) {
  // The data last: nothing in it is taken for a marker.
  std::string page(asset_page_html());
  page = replaced(page, "<!--bitsim:style-->", asset_page_css());
  page = replaced(page, "<!--bitsim:chartjs-->", without_url_schemes(asset_chartjs()));
  page = replaced(page, "<!--bitsim:threejs-->", without_url_schemes(asset_threejs()));
  page = replaced(page, "<!--bitsim:orbit-->", without_url_schemes(asset_orbit()));
  page = replaced(page, "<!--bitsim:script-->", asset_page_js());
  page = replaced(page, "<!--bitsim:data-->", script_safe(data));
  return page;
}

void write_report(const std::vector<std::string>& folders, const std::string& out_dir) {
  const nlohmann::ordered_json data = report_data(folders);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw core::RunError(out_dir + ": cannot create the report folder: " + ec.message());
  const std::filesystem::path dir(out_dir);
  core::write_file_atomically((dir / "report.json").string(), [&data](std::ostream& out) {
    out << data.dump(1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  });
  const std::string page = report_page(data);
  core::write_file_atomically((dir / "index.html").string(), [&page](std::ostream& out) { out << page; });
}

}  // namespace bitsim::report
