/// Bytes ─► Document: pugixml parsing with the flags that make the document round-trip, and
/// errors with line and column (issue 2 "Bad input").
#include <string>

#include "vecsym/document.h"

namespace vecsym {

namespace {

/// Keep everything that the writers must give back: comments, processing instructions, the
/// DOCTYPE (its internal subset stays text: pugixml never expands custom entities and never
/// fetches external ones), the XML declaration and whitespace-only text between elements.
constexpr unsigned kParseFlags = pugi::parse_full | pugi::parse_ws_pcdata;

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

/// 1-based line and column of byte `offset` (columns count UTF-8 code points; a BOM is not counted).
Error located(std::string message, std::string_view bytes, std::size_t offset) {
  offset = std::min(offset, bytes.size());
  int line = 1, column = 1;
  const std::size_t start = bytes.substr(0, kUtf8Bom.size()) == kUtf8Bom ? kUtf8Bom.size() : 0;
  for (std::size_t i = start; i < offset; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c == '\n') {
      ++line;
      column = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++column;  // not a UTF-8 continuation byte
    }
  }
  return Error{std::move(message), line, column};
}

}  // namespace

std::string_view local_name(pugi::xml_node node) {
  std::string_view name = node.name();
  const std::size_t colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

Document Document::clone() const {
  Document copy;
  copy.xml_->reset(*xml_);
  return copy;
}

Expected<Document> load_document(std::string_view bytes, const LoadOptions& options) {
  if (bytes.size() > options.max_bytes_) {
    return Error{"document is larger than the limit of " + std::to_string(options.max_bytes_) +
                     " bytes (vecsym --max-input-mb raises it)",
                 0, 0};
  }
  std::string_view content = bytes;
  if (content.substr(0, kUtf8Bom.size()) == kUtf8Bom) content.remove_prefix(kUtf8Bom.size());
  if (content.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    return Error{"empty document", 0, 0};
  }
  Document document;
  // encoding_auto: UTF-8 unless a BOM or the declaration says UTF-16/32 or Latin-1. Invalid
  // UTF-8 sequences are kept as bytes; nothing here decodes them.
  const pugi::xml_parse_result result =
      document.xml_mutable().load_buffer(bytes.data(), bytes.size(), kParseFlags, pugi::encoding_auto);
  if (!result) {
    std::size_t offset = result.offset < 0 ? 0 : static_cast<std::size_t>(result.offset);
    // pugixml reports offsets in the converted buffer; for UTF-8 input that is the input itself.
    return located(result.description(), bytes, offset);
  }
  const pugi::xml_node root = document.root();
  if (!root) return Error{"no root element", 0, 0};
  if (local_name(root) != "svg") {
    const std::string message = "the root element is <" + std::string(root.name()) + ">, not <svg>";
    if (root.offset_debug() < 0) return Error{message, 0, 0};
    // offset_debug points at the name; the element starts at its '<'.
    const auto at = static_cast<std::size_t>(root.offset_debug());
    return located(message, bytes, at > 0 ? at - 1 : 0);
  }
  return document;
}

}  // namespace vecsym
