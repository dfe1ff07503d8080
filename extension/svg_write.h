#pragma once
/// Document ─► SVG bytes, keeping the user's document as it was written: raw output (no
/// re-indentation; the whitespace text nodes the loader kept are written back as they were),
/// and no XML declaration added (one that was in the input is a node and stays).
#include <string>

#include <pugixml.hpp>

namespace vecsym {

std::string serialize_document(const pugi::xml_document& xml);

}  // namespace vecsym
