#include "report/report_figures.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <sys/wait.h>
#include <unistd.h>

#include "core/base/error.hpp"
#include "core/base/file_output.hpp"

namespace bitsim::report {
namespace {

namespace fs = std::filesystem;

constexpr const char* figure_marker = "<pre class=\"bitsim-figure\" data-name=\"";
constexpr const char* png_prefix = "data:image/png;base64,";
constexpr int browser_timeout_s = 300;  // a page of many results takes its browser a few seconds

std::string browser() {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    std::string dirs = path;
    for (std::size_t from = 0; from <= dirs.size();) {
      const std::size_t to = std::min(dirs.find(':', from), dirs.size());
      const fs::path candidate = fs::path(dirs.substr(from, to - from)) / name;
      std::error_code ec;
      if (!candidate.parent_path().empty() && fs::is_regular_file(candidate, ec)) return candidate.string();
      from = to + 1;
    }
  }
  return "";
}

// `text` as one single-quoted shell word.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A path as the path of a file: URL: the bytes a URL gives a meaning to percent-encoded.
std::string file_url(const fs::path& path) {
  std::string out = "file://";
  for (unsigned char c : path.string()) {
    if (std::isalnum(c) || std::strchr("/-_.~", c)) {
      out += static_cast<char>(c);
    } else {
      char code[4];
      std::snprintf(code, sizeof code, "%%%02X", c);
      out += code;
    }
  }
  return out;
}

// A figure's name as the page gives it, kept to what a file name may safely hold.
bool plain_name(const std::string& name) {
  return !name.empty() && name.size() < 200 &&
         std::all_of(name.begin(), name.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)) ||
                                                                   std::isdigit(static_cast<unsigned char>(c)) || c == '-'; });
}

std::string base64_decoded(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  int bits = 0;
  std::uint32_t buffer = 0;  // unsigned: the bits shifted out past 32 are dropped, as they are used
  for (char c : text) {
    const int v = value(c);
    if (v < 0) continue;  // padding, line breaks
    buffer = (buffer << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buffer >> bits) & 0xff);
    }
  }
  return out;
}

}  // namespace

void remove_figures(const std::string& out_dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(out_dir) / "figures", ec))
    if (entry.path().extension() == ".png") fs::remove(entry.path(), ec);
}

std::string write_figures(const std::string& out_dir) {
  const std::string program = browser();
  if (program.empty()) return "figures: no Chromium found, none written (the page does not need them)";
  const std::string page = file_url(fs::absolute(fs::path(out_dir) / "index.html")) + "#figures";
  // Chromium refuses to run as root inside its sandbox.
  const std::string sandbox = geteuid() == 0 ? " --no-sandbox" : "";
  // The page's DOM into a file, not a pipe: Chromium's helper processes outlive it holding
  // their output open, and a pipe would not end until they do.
  const fs::path dom_file = fs::path(out_dir) / ".figures.html";
  const std::string command = "timeout " + std::to_string(browser_timeout_s) + " " + quoted(program) +
                              " --headless" + sandbox + " --disable-gpu --hide-scrollbars --window-size=1400,1000"
                              " --virtual-time-budget=2000 --dump-dom " +
                              quoted(page) + " > " + quoted(dom_file.string()) + " 2>/dev/null < /dev/null";
  const int status = std::system(command.c_str());
  std::string dom;
  {
    std::ifstream in(dom_file, std::ios::binary);
    dom.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::error_code removed;
  fs::remove(dom_file, removed);
  if (status != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return "figures: " + program + (code == 124 ? std::string(" timed out") : " failed (exit " + std::to_string(code) + ")") +
           ", none written";
  }

  const fs::path folder = fs::path(out_dir) / "figures";
  remove_figures(out_dir);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw core::RunError(folder.string() + ": cannot create: " + ec.message());
  int written = 0;
  for (std::size_t at = dom.find(figure_marker); at != std::string::npos; at = dom.find(figure_marker, at)) {
    at += std::string(figure_marker).size();
    const std::size_t name_end = dom.find('"', at);
    const std::string name = dom.substr(at, name_end - at);
    const std::size_t data = dom.find(png_prefix, name_end);
    const std::size_t end = dom.find("</pre>", name_end);
    if (!plain_name(name) || data == std::string::npos || end == std::string::npos || data > end) continue;
    const std::string png = base64_decoded(dom.substr(data + std::string(png_prefix).size(), end - data));
    core::write_file_atomically((folder / (name + ".png")).string(), [&png](std::ostream& out) { out << png; });
    ++written;
    at = end;
  }
  if (written == 0) return "figures: " + program + " drew none, none written";
  return "figures: " + std::to_string(written) + " written in " + folder.string();
}

}  // namespace bitsim::report
