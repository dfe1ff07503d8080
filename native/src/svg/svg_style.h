#pragma once
/// The few CSS properties the scene stage needs (display, visibility), read the way SVG
/// defines them: a declaration in the `style` attribute overrides the presentation attribute
/// of the same name (SVG 1.1 §6.4, CSS 2.1 §6.4.4). Stylesheets in `<style>` are not applied.
#include <optional>
#include <string>
#include <string_view>

#include <pugixml.hpp>

namespace vecsym::svg {

/// The specified value of property `name` on `element` (trimmed), or nullopt when neither the
/// style attribute nor a presentation attribute sets it.
std::optional<std::string> property(pugi::xml_node element, std::string_view name);

/// `display: none` on this element (the subtree is not rendered; SVG 1.1 §14.3.5).
bool display_none(pugi::xml_node element);

/// The element's `visibility` given its parent's (inherited; SVG 1.1 §14.3.5): true = visible.
bool visible(pugi::xml_node element, bool parent_visible);

}  // namespace vecsym::svg
