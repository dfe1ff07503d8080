#include "svg_style.h"

#include <cctype>

#include "svg_values.h"

namespace vecsym::svg {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (is_wsp(s.front()))) s.remove_prefix(1);
  while (!s.empty() && (is_wsp(s.back()))) s.remove_suffix(1);
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

/// Remove CSS comments (CSS 2.1 §4.1.9) so that "display:/*x*/none" reads as "display:none".
std::string strip_comments(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      const std::size_t end = s.find("*/", i + 2);
      if (end == std::string_view::npos) break;
      i = end + 1;
      out.push_back(' ');
      continue;
    }
    out.push_back(s[i]);
  }
  return out;
}

/// Value of `name` in a CSS declaration block: the last declaration wins, except that an
/// `!important` one beats later normal ones (CSS 2.1 §6.4.2).
std::optional<std::string> declaration(std::string_view block, std::string_view name) {
  const std::string text = strip_comments(block);
  std::optional<std::string> result;
  bool result_important = false;
  std::size_t start = 0;
  while (start <= text.size()) {
    // Split at ';' outside quotes and parentheses.
    std::size_t end = start;
    char quote = 0;
    int depth = 0;
    for (; end < text.size(); ++end) {
      const char c = text[end];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '(') {
        ++depth;
      } else if (c == ')') {
        if (depth > 0) --depth;
      } else if (c == ';' && depth == 0) {
        break;
      }
    }
    std::string_view decl(text.data() + start, end - start);
    const std::size_t colon = decl.find(':');
    if (colon != std::string_view::npos && iequals(trim(decl.substr(0, colon)), name)) {
      std::string_view value = trim(decl.substr(colon + 1));
      bool important = false;
      const std::size_t bang = value.rfind('!');
      if (bang != std::string_view::npos && iequals(trim(value.substr(bang + 1)), "important")) {
        important = true;
        value = trim(value.substr(0, bang));
      }
      if (important || !result_important) {
        result = std::string(value);
        result_important = important;
      }
    }
    start = end + 1;
  }
  return result;
}

}  // namespace

std::optional<std::string> property(pugi::xml_node element, std::string_view name) {
  if (pugi::xml_attribute style = element.attribute("style")) {
    if (auto value = declaration(style.value(), name)) return value;
  }
  for (pugi::xml_attribute a = element.first_attribute(); a; a = a.next_attribute()) {
    if (name == a.name()) return std::string(trim(a.value()));
  }
  return std::nullopt;
}

bool display_none(pugi::xml_node element) {
  const auto value = property(element, "display");
  return value && iequals(*value, "none");
}

bool visible(pugi::xml_node element, bool parent_visible) {
  const auto value = property(element, "visibility");
  if (!value || iequals(*value, "inherit")) return parent_visible;
  if (iequals(*value, "hidden") || iequals(*value, "collapse")) return false;
  if (iequals(*value, "visible")) return true;
  return parent_visible;  // invalid value: ignored
}

}  // namespace vecsym::svg
