// Serialising documents (svg_write.h).
#include "svg_write.h"

#include <sstream>

namespace vecsym {

std::string serialize_document(const pugi::xml_document& xml) {
  // pugixml keeps no text between top-level nodes (declaration, doctype, comments, root), so
  // each goes on its own line, as editors write them.
  std::ostringstream out;
  for (pugi::xml_node node : xml.children()) {
    node.print(out, "", pugi::format_raw | pugi::format_no_declaration, pugi::encoding_utf8);
    out << '\n';
  }
  return out.str();
}

}  // namespace vecsym
