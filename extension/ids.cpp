// Fresh XML ids (ids.h).
#include "ids.h"

namespace vecsym {

namespace {
struct IdCollector : pugi::xml_tree_walker {
  std::unordered_set<std::string>* used_;
  bool for_each(pugi::xml_node& node) override {
    if (node.type() == pugi::node_element)
      if (auto id = node.attribute("id")) used_->insert(id.value());
    return true;
  }
};
}  // namespace

IdAllocator::IdAllocator(pugi::xml_node root) {
  IdCollector collector;
  collector.used_ = &used_;
  if (root.type() == pugi::node_element)
    if (auto id = root.attribute("id")) used_.insert(id.value());
  root.traverse(collector);
}

std::string IdAllocator::make(std::string_view base) {
  std::string id(base);
  for (int n = 2; used_.count(id); ++n) id = std::string(base) + "-" + std::to_string(n);
  used_.insert(id);
  return id;
}

}  // namespace vecsym
