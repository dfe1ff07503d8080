// Canonical XML for tests (canonical.h).
#include "canonical.h"

#include <algorithm>
#include <utility>
#include <vector>

#include <pugixml.hpp>

namespace vecsym::test {
namespace {

/// One node's opening (or, for a node without an end tag, its whole) form.
void write_open(pugi::xml_node node, std::string& out) {
  switch (node.type()) {
    case pugi::node_element: {
      out += '<';
      out += node.name();
      std::vector<std::pair<std::string, std::string>> attrs;
      for (auto a : node.attributes()) {
        std::string_view name = a.name();
        if (name == "xmlns" || name.substr(0, 6) == "xmlns:") continue;
        attrs.emplace_back(a.name(), a.value());
      }
      std::sort(attrs.begin(), attrs.end());
      for (const auto& [n, v] : attrs) out += " " + n + "=\"" + v + "\"";
      out += '>';
      break;
    }
    case pugi::node_pcdata:
    case pugi::node_cdata:
      out += "[text:";
      out += node.value();
      out += ']';
      break;
    case pugi::node_comment:
      out += "<!--";
      out += node.value();
      out += "-->";
      break;
    case pugi::node_pi:
      out += "<?";
      out += node.name();
      out += ' ';
      out += node.value();
      out += "?>";
      break;
    case pugi::node_doctype:
      out += "<!DOCTYPE ";
      out += node.value();
      out += '>';
      break;
    default:
      break;
  }
}

/// The whole subtree, without recursion: test documents nest 10,000 deep (test_bad_input), too
/// deep for the stack of a sanitizer build.
void write(pugi::xml_node root, std::string& out) {
  struct Step {
    pugi::xml_node node_;
    bool close_;
  };
  std::vector<Step> stack{{root, false}};
  while (!stack.empty()) {
    const Step step = stack.back();
    stack.pop_back();
    if (step.close_) {
      out += "</";
      out += step.node_.name();
      out += '>';
      continue;
    }
    write_open(step.node_, out);
    const auto type = step.node_.type();
    if (type != pugi::node_element && type != pugi::node_document) continue;
    if (type == pugi::node_element) stack.push_back({step.node_, true});
    std::vector<pugi::xml_node> children(step.node_.begin(), step.node_.end());
    for (auto c = children.rbegin(); c != children.rend(); ++c) stack.push_back({*c, false});
  }
}

}  // namespace

std::string canonical_xml(std::string_view bytes) {
  pugi::xml_document doc;
  auto flags = pugi::parse_full & ~pugi::parse_ws_pcdata;
  auto result = doc.load_buffer(bytes.data(), bytes.size(), flags);
  if (!result) return std::string("<unparsable: ") + result.description() + ">";
  std::string out;
  write(doc, out);
  return out;
}

}  // namespace vecsym::test
