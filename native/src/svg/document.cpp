/// Bytes ─► Document: pugixml parsing with the flags that make the document round-trip, and
/// errors with line and column.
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

/// Offset of the first byte that does not belong to a well-formed UTF-8 sequence (RFC 3629: no
/// overlong forms, no surrogates, nothing past U+10FFFF), or npos when there is none.
std::size_t invalid_utf8(std::string_view bytes) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = b[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;  // range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) low = 0xA0;
      if (c == 0xED) high = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) low = 0x90;
      if (c == 0xF4) high = 0x8F;
    } else {
      return i;
    }
    if (i + length > n || b[i + 1] < low || b[i + 1] > high) return i;
    for (std::size_t k = 2; k < length; ++k)
      if ((b[i + k] & 0xC0) != 0x80) return i;
    i += length;
  }
  return std::string_view::npos;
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
  // encoding_auto: UTF-8 unless a BOM or the declaration says UTF-16/32 or Latin-1 (which pugixml
  // converts to UTF-8). Input read as UTF-8 must be UTF-8: anything else would be carried into
  // the output as invalid bytes.
  const pugi::xml_parse_result result =
      document.xml_mutable().load_buffer(bytes.data(), bytes.size(), kParseFlags, pugi::encoding_auto);
  if (!result) {
    std::size_t offset = result.offset < 0 ? 0 : static_cast<std::size_t>(result.offset);
    // pugixml reports offsets in the converted buffer; for UTF-8 input that is the input itself.
    return located(result.description(), bytes, offset);
  }
  if (result.encoding == pugi::encoding_utf8) {
    if (const std::size_t bad = invalid_utf8(bytes); bad != std::string_view::npos)
      return located("invalid UTF-8 at byte offset " + std::to_string(bad) +
                         ": the document is not UTF-8 and its XML declaration names no other encoding "
                         "vecsym reads (ISO-8859-1, UTF-16, UTF-32)",
                     bytes, bad);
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
