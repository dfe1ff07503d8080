// Editing arrangements in a tagged document (edit_document.h).
#include "edit_document.h"

#include "edit_record.h"

namespace vecsym {

Expected<int> edit_document(pugi::xml_document& xml, const std::vector<std::string>& ids,
                            const EditDocumentOptions& options) {
  pugi::xml_node root = xml.document_element();
  const VecsymNames names(root);
  const std::vector<RecordArrangement> arrangements = read_arrangements(root, names);
  const std::vector<Picked> picked = pick(arrangements, ids, root, names);
  // Check everything before the first write: an error leaves the document as it was.
  for (const Picked& p : picked)
    for (const RecordElement& e : arrangements[p.arrangement_].elements_)
      if (!e.movable_)
        return Error{"element " + e.id_ + " of arrangement " + arrangements[p.arrangement_].id_ +
                     " shares its nodes with other elements and cannot move on its own"};
  // The dialog's opening values move nothing: the document stays as it was, byte for byte, so
  // that live preview shows it unchanged until a value changes.
  const EditOptions& e = options.edit_;
  if (e.slide_ == 0.0 && e.spacing_ == 1.0 && e.scale_ == 1.0) return static_cast<int>(picked.size());
  for (const Picked& p : picked) {
    const RecordArrangement& a = arrangements[p.arrangement_];
    EditOptions o = options.edit_;
    o.anchor_ = p.element_.value_or(0);
    const EditResult result = edit_arrangement(a.arrangement_, o);
    for (std::size_t i = 0; i < a.elements_.size(); ++i)
      for (pugi::xml_node n : a.elements_[i].nodes_)
        if (auto moved = move_node(n, result.transforms_[i]); !moved) return moved.error();
    write_edited_record(a, apply_edit(a.arrangement_, result), result.transforms_, names);
  }
  return static_cast<int>(picked.size());
}

}  // namespace vecsym
