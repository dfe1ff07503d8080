// Canonical XML for tests (canonical.h).
#include "canonical.h"

#include <algorithm>
#include <utility>
#include <vector>

#include <pugixml.hpp>

namespace vecsym::test {
namespace {

void write(pugi::xml_node node, std::string& out) {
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
      for (auto c : node.children()) write(c, out);
      out += "</";
      out += node.name();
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
      for (auto c : node.children()) write(c, out);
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
