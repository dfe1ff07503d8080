#pragma once
/// XML canonical form for round-trip tests (docs/design: clear after detect gives back the input
/// "equal after XML canonicalisation, ignoring only whitespace between elements and namespace
/// declarations"): whitespace-only text dropped, attributes sorted, xmlns declarations dropped,
/// comments, processing instructions and all other text kept.
#include <string>
#include <string_view>

namespace vecsym::test {

/// Canonical text of an XML document; "<unparsable: …>" when it does not parse.
std::string canonical_xml(std::string_view bytes);

}  // namespace vecsym::test
