// Serialising documents (svg_write.h).
#include "svg_write.h"

#include <sstream>

namespace vecsym {

std::string serialize_document(const pugi::xml_document& xml) {
  std::ostringstream out;
  xml.save(out, "", pugi::format_raw | pugi::format_no_declaration, pugi::encoding_utf8);
  std::string bytes = out.str();
  // pugixml keeps no text outside the root element; end the file with a newline as editors do.
  if (bytes.empty() || bytes.back() != '\n') bytes += '\n';
  return bytes;
}

}  // namespace vecsym
