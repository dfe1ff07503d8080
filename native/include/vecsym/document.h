#pragma once
/// The SVG document as parsed bytes (pugixml). First stage of the pipeline:
/// bytes ─► Document. Nothing here reads files or streams; the caller passes the bytes.
#include <memory>
#include <string_view>

#include <pugixml.hpp>

#include "vecsym/error.h"

namespace vecsym {

/// Namespace of everything vecsym writes into a document (docs/design "SVG written back").
constexpr const char* kVecsymNamespace = "urn:vecsym:1";
constexpr const char* kSvgNamespace = "http://www.w3.org/2000/svg";
constexpr const char* kInkscapeNamespace = "http://www.inkscape.org/namespaces/inkscape";

struct LoadOptions {
  /// Largest document accepted, in bytes (default 256 MiB). Larger input is an Error.
  std::size_t max_bytes_ = 256u << 20;
};

/// A parsed SVG document. Cheap to copy (shared, immutable by convention: stages only read it;
/// only extension/ writes into a document, on its own copy made with `clone()`).
class Document {
 public:
  Document() : xml_(std::make_shared<pugi::xml_document>()) {}
  const pugi::xml_document& xml() const { return *xml_; }
  pugi::xml_document& xml_mutable() { return *xml_; }
  /// The root `<svg>` element (prefixed roots such as `svg:svg` included).
  pugi::xml_node root() const { return xml_->document_element(); }
  /// A deep copy, for writers.
  Document clone() const;

 private:
  std::shared_ptr<pugi::xml_document> xml_;
};

/// Parse SVG bytes. Fails on unreadable XML, a root that is not `svg`, empty input; the Error
/// carries line and column. DOCTYPE entities are never expanded and nothing external is fetched.
Expected<Document> load_document(std::string_view bytes, const LoadOptions& options = {});

/// Local name of a node without its namespace prefix ("svg:path" -> "path").
std::string_view local_name(pugi::xml_node node);

}  // namespace vecsym
