// Reading JSON a user wrote, by one set of rules (json_text.hpp).
#include "core/base/json_text.hpp"

#include <set>
#include <vector>

#include "core/base/error.hpp"

namespace bitsim::core {
namespace {

using json = nlohmann::json;

// The byte where `text` first nests deeper than max_json_depth, or npos. Brackets inside
// strings (and escaped quotes in them) do not count; comments are skipped as the parser skips
// them.
std::size_t too_deep_at(const std::string& text) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      const std::size_t end = text.find("*/", i + 2);
      i = end == std::string::npos ? text.size() : end + 1;
    } else if (c == '[' || c == '{') {
      if (++depth > max_json_depth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string::npos;
}

// The parser's message without its "[json.exception...] parse error at line 1, column 2: "
// prefix, which repeats the place.
std::string reason_of(const std::string& what) {
  for (const char* start : {"syntax error", "number overflow"}) {
    const auto at = what.find(start);
    if (at != std::string::npos) return what.substr(at);
  }
  return what;
}

// Refuses a key given twice in one object, as the parser reads it (it would keep the last).
class DuplicateKeys {
public:
  explicit DuplicateKeys(const std::string& where) : where_(where) {}
  bool operator()(int depth, json::parse_event_t event, json& parsed) {
    const auto level = static_cast<std::size_t>(depth);
    if (event == json::parse_event_t::object_start) {
      if (keys_.size() <= level + 1) keys_.resize(level + 2);
      keys_[level + 1].clear();
    } else if (event == json::parse_event_t::key) {
      if (keys_.size() <= level) keys_.resize(level + 1);
      const std::string key = parsed.get<std::string>();
      if (!keys_[level].insert(key).second) throw InputError(where_ + ": key '" + key + "' given twice in one object");
    }
    return true;
  }

private:
  const std::string& where_;
  std::vector<std::set<std::string>> keys_;
};

json parse_checked(const std::string& text, const std::string& where, bool allow_text, bool& is_text) {
  is_text = false;
  if (const std::size_t at = too_deep_at(text); at != std::string::npos)
    throw InputError(where + ":" + line_and_column(text, at + 1) + ": nested deeper than " +
                     std::to_string(max_json_depth) + " levels");
  try {
    return json::parse(text, DuplicateKeys(where), true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    if (allow_text) {
      is_text = true;
      return json();
    }
    throw InputError(where + ":" + line_and_column(text, e.byte) + ": invalid JSON: " + reason_of(e.what()));
  } catch (const json::out_of_range& e) {
    // Number overflow: not text that merely looks like a number.
    throw InputError(where + ": " + reason_of(e.what()) + " (beyond the range of a double)");
  }
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& where) {
  bool is_text = false;
  return parse_checked(text, where, false, is_text);
}

std::optional<json> parse_json_value(const std::string& text, const std::string& where) {
  bool is_text = false;
  json value = parse_checked(text, where, true, is_text);
  if (is_text) return std::nullopt;
  return value;
}

std::string line_and_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace bitsim::core
