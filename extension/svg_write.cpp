// Serialising documents (svg_write.h).
#include "svg_write.h"

#include <sstream>
#include <string_view>
#include <vector>

namespace vecsym {
namespace {

/// True for an XML declaration that names an encoding other than UTF-8 (pugixml converted the
/// ISO-8859-1 or UTF-16/32 input it came with to UTF-8).
bool declares_other_encoding(pugi::xml_node node) {
  if (node.type() != pugi::node_declaration) return false;
  const pugi::xml_attribute encoding = node.attribute("encoding");
  if (!encoding) return false;
  std::string name = encoding.value();
  for (char& c : name) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return name != "utf-8" && name != "utf8";
}

/// The XML declaration with its encoding turned into UTF-8, the encoding the document is
/// written in, its other pseudo-attributes as they were.
void print_utf8_declaration(pugi::xml_node declaration, std::ostream& out) {
  out << "<?xml";
  for (pugi::xml_attribute a : declaration.attributes())
    out << ' ' << a.name() << "=\"" << (std::string_view(a.name()) == "encoding" ? "UTF-8" : a.value()) << '"';
  out << "?>";
}

/// Names of the general entities the DOCTYPE's internal subset declares (`<!ENTITY name …>`;
/// parameter entities `<!ENTITY % …>` are not referenced from content).
std::vector<std::string> declared_entities(const pugi::xml_document& xml) {
  std::vector<std::string> names;
  for (pugi::xml_node node : xml.children()) {
    if (node.type() != pugi::node_doctype) continue;
    std::string_view text = node.value();
    for (std::size_t at = text.find("<!ENTITY"); at != std::string_view::npos;
         at = text.find("<!ENTITY", at + 1)) {
      std::size_t i = at + 8;
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
      if (i >= text.size() || text[i] == '%') continue;
      std::size_t end = i;
      while (end < text.size() && text[end] != ' ' && text[end] != '\t' && text[end] != '\n' &&
             text[end] != '\r' && text[end] != '>')
        ++end;
      if (end > i) names.emplace_back(text.substr(i, end - i));
    }
  }
  return names;
}

/// pugixml never expands entities the DOCTYPE declares (billion laughs stays harmless, external
/// ones are never read): a reference `&name;` stays in the text as those characters, and
/// printing would escape it to `&amp;name;`, turning the reference into literal text. Put the
/// references back. (A literal "&name;" written as `&amp;name;` in the input, with the same name
/// declared as an entity, becomes a reference: a document that both declares and avoids an
/// entity is not worth losing every reference for.)
std::string restore_entity_references(std::string out, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const std::string escaped = "&amp;" + name + ";";
    const std::string reference = "&" + name + ";";
    std::string result;
    result.reserve(out.size());
    std::size_t from = 0;
    for (std::size_t at = out.find(escaped); at != std::string::npos; at = out.find(escaped, from)) {
      result.append(out, from, at - from).append(reference);
      from = at + escaped.size();
    }
    result.append(out, from, std::string::npos);
    out = std::move(result);
  }
  return out;
}

}  // namespace

std::string serialize_document(const pugi::xml_document& xml) {
  // pugixml keeps no text between top-level nodes (declaration, doctype, comments, root), so
  // each goes on its own line, as editors write them.
  std::ostringstream out;
  for (pugi::xml_node node : xml.children()) {
    if (declares_other_encoding(node))
      print_utf8_declaration(node, out);
    else
      node.print(out, "", pugi::format_raw | pugi::format_no_declaration, pugi::encoding_utf8);
    out << '\n';
  }
  std::vector<std::string> entities = declared_entities(xml);
  if (entities.empty()) return out.str();
  return restore_entity_references(out.str(), entities);
}

}  // namespace vecsym
