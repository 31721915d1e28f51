#include "scene/include_merge.h"

#include <filesystem>
#include <map>
#include <utility>
#include <vector>

#include "core/input_error.h"
#include "core/quoted_input.h"
#include "scene/attribute_value.h"
#include "scene/grammar.h"
#include "scene/quantity.h"
#include "scene/scene_path.h"

namespace chutesim {
namespace {

namespace fs = std::filesystem;

const ChildRule* childRuleOf(const std::string& parent_tag, const std::string& child_tag) {
  const ElementRule* parent = findElementRule(parent_tag);
  return parent != nullptr ? parent->child(child_tag) : nullptr;
}

bool isListChild(const std::string& parent_tag, const std::string& child_tag) {
  const ChildRule* c = childRuleOf(parent_tag, child_tag);
  return c != nullptr && isListCount(c->count);
}

bool isByPathChild(const std::string& parent_tag, const std::string& child_tag) {
  const ChildRule* c = childRuleOf(parent_tag, child_tag);
  return c != nullptr && c->count == ChildCount::kByPath;
}

// Merge key of a child: its tag, plus its name for named elements or its path for by-path ones.
std::string keyOf(const std::string& parent_tag, const XmlNode& child) {
  const ChildRule* c = childRuleOf(parent_tag, child.tag);
  const char* key_attribute = nullptr;
  if (c != nullptr && isNamedCount(c->count)) key_attribute = "name";
  if (c != nullptr && c->count == ChildCount::kByPath) key_attribute = "path";
  if (key_attribute == nullptr) return child.tag;
  const XmlAttribute* key = child.find(key_attribute);
  return child.tag + "\n" + (key != nullptr ? key->value : std::string());
}

// Within one file, a non-list element may appear once per key (two <mass>, two parachutes of the
// same name are mistakes, not overrides).
void checkDuplicates(const XmlNode& node) {
  std::map<std::string, const XmlNode*> seen;
  for (const auto& child : node.children) {
    const ChildRule* c = childRuleOf(node.tag, child.tag);
    if (c != nullptr && !isListCount(c->count)) {
      const auto [it, fresh] = seen.emplace(keyOf(node.tag, child), &child);
      if (!fresh) {
        const std::string first = " (first at line " + std::to_string(it->second->loc.line) + ")";
        if (isNamedCount(c->count)) {
          const XmlAttribute* name = child.find("name");
          throw InputError(child.loc, "<" + child.tag + "> name " + quotedInput(name != nullptr ? name->value : "") +
                                          " is not unique" + first + "; names must be unique within a file");
        }
        if (c->count == ChildCount::kByPath) {
          const XmlAttribute* p = child.find("path");
          throw InputError(child.loc, "<" + child.tag + "> path " + quotedInput(p != nullptr ? p->value : "") +
                                          " is already dispersed" + first + "; combine them into one <dispersion>");
        }
        throw InputError(child.loc, "duplicate <" + child.tag + ">" + first + "; at most one is allowed in <" +
                                        node.tag + ">");
      }
    }
    checkDuplicates(child);
  }
}

// Applies an element-wide unit="..." to that element's dimensional quantities written without a
// unit, then drops it. Elements that take no unit keep it, so the grammar check reports it.
void applyElementUnits(XmlNode& node) {
  for (auto& child : node.children) applyElementUnits(child);
  const ElementRule* rule = findElementRule(node.tag);
  const XmlAttribute* unit_attr = node.find("unit");
  if (rule == nullptr || unit_attr == nullptr || !rule->acceptsUnit()) return;
  const XmlAttribute unit = *unit_attr;
  // The dimensions this element's quantities have, for messages.
  std::string wanted;
  bool fits_some = false;
  const auto info = lookupUnit(unit.value);
  for (const auto& a : rule->attributes) {
    if (a.kind != ValueKind::kQuantity || a.dimension == Dimension::kNone) continue;
    const std::string dim(dimensionName(a.dimension));
    if (wanted.find(dim) == std::string::npos) {
      wanted += (wanted.empty() ? "" : "; ") + dim + ": " + unitsOf(a.dimension);
    }
    if (info && info->dimension == a.dimension) fits_some = true;
  }
  if (!info) throw InputError(unit.loc, "unknown unit " + quotedInput(unit.value) + " (units here: " + wanted + ")");
  if (!fits_some) {
    throw InputError(unit.loc, "unit " + quotedInput(unit.value) + " is of " + std::string(dimensionName(info->dimension)) +
                                   ", which fits no attribute of <" + node.tag + "> (" + wanted + ")");
  }
  for (auto& a : node.attributes) {
    const AttributeRule* r = rule->attribute(a.name);
    if (r == nullptr || r->kind != ValueKind::kQuantity || r->dimension == Dimension::kNone) continue;
    if (!splitQuantity(a.value, a.name, a.loc).unit.empty()) continue;
    if (r->dimension != info->dimension) {
      throw InputError(unit.loc, "unit " + quotedInput(unit.value) + " is of " + std::string(dimensionName(info->dimension)) +
                                     " but attribute '" + a.name + "' is a " + std::string(dimensionName(r->dimension)) +
                                     " (" + unitsOf(r->dimension) + "); give that attribute its own unit");
    }
    a.value += " " + unit.value;
  }
  std::erase_if(node.attributes, [](const XmlAttribute& a) { return a.name == "unit"; });
}

class IncludeResolver {
 public:
  XmlNode resolve(XmlNode tree) { return resolveTree(std::move(tree), 0); }

 private:
  std::vector<std::string> m_chain;  // canonical paths of the files being read, outermost first
  int m_files_read = 0;              // through includes, repeats counted

  XmlNode resolveTree(XmlNode tree, int depth) {
    const std::string file = tree.loc.file;
    if (tree.tag != "scene") {
      throw InputError(tree.loc, "the root element must be <scene>, not <" + tree.tag + ">");
    }
    m_chain.push_back(canonical(file));
    // Split off the leading includes.
    std::vector<XmlNode> includes;
    std::vector<XmlNode> rest;
    for (auto& child : tree.children) {
      if (child.tag == "include") {
        if (!rest.empty()) {
          throw InputError(child.loc, "<include> must come before every other element (found after <" +
                                          rest.back().tag + "> at line " + std::to_string(rest.back().loc.line) + ")");
        }
        includes.push_back(std::move(child));
      } else {
        rest.push_back(std::move(child));
      }
    }
    tree.children = std::move(rest);
    checkDuplicates(tree);
    applyElementUnits(tree);

    XmlNode merged;
    bool have_base = false;
    for (const auto& inc : includes) {
      XmlNode base = resolveTree(readInclude(inc, depth), depth + 1);
      if (!have_base) {
        merged = std::move(base);
        have_base = true;
      } else {
        mergeInto(merged, base);
      }
    }
    m_chain.pop_back();
    if (!have_base) return tree;
    mergeInto(merged, tree);
    return merged;
  }

  XmlNode readInclude(const XmlNode& inc, int depth) {
    const ElementRule& rule = *findElementRule("include");
    for (const auto& a : inc.attributes) {
      if (rule.attribute(a.name) == nullptr) {
        throw InputError(a.loc, "attribute '" + a.name + "' is not allowed (allowed: " + rule.allowedAttributes() + ")");
      }
    }
    const XmlAttribute* file_attr = inc.find("file");
    if (file_attr == nullptr) throw InputError(inc.loc, "missing required attribute 'file'");
    XmlAttribute file = *file_attr;
    checkAttributeValue(*rule.attribute("file"), file);
    if (depth + 1 > kMaxIncludeDepth) {
      throw InputError(inc.loc, "includes nested deeper than " + std::to_string(kMaxIncludeDepth) + " levels");
    }
    if (++m_files_read > kMaxIncludedFiles) {
      throw InputError(inc.loc, "more than " + std::to_string(kMaxIncludedFiles) + " files included by this scene; that is the limit");
    }
    const std::string path = resolveScenePath(inc.loc.file, file_attr->value);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      throw InputError(inc.loc, "included file " + quotedInput(path, kQuotedPathChars) + " does not exist or is not a regular file");
    }
    const std::string canon = canonical(path);
    for (std::size_t i = 0; i < m_chain.size(); ++i) {
      if (m_chain[i] == canon) {
        std::string cycle;
        for (std::size_t j = i; j < m_chain.size(); ++j) cycle += fs::path(m_chain[j]).filename().string() + " -> ";
        throw InputError(inc.loc, "include cycle: " + cycle + fs::path(canon).filename().string());
      }
    }
    return parseXmlFile(path, inc.loc);
  }

  static std::string canonical(const std::string& path) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    return ec ? fs::path(path).lexically_normal().string() : p.string();
  }

};

}  // namespace

void mergeInto(XmlNode& base, const XmlNode& override_node) {
  base.loc = override_node.loc;
  for (const auto& a : override_node.attributes) {
    if (XmlAttribute* existing = base.find(a.name)) {
      *existing = a;
    } else {
      base.attributes.push_back(a);
    }
  }
  // LIST tags the override writes replace the base's list wholesale.
  for (const auto& child : override_node.children) {
    if (!isListChild(base.tag, child.tag)) continue;
    std::erase_if(base.children, [&](const XmlNode& c) { return c.tag == child.tag; });
  }
  for (const auto& child : override_node.children) {
    if (isListChild(base.tag, child.tag)) {
      base.children.push_back(child);
      continue;
    }
    const std::string key = keyOf(base.tag, child);
    XmlNode* match = nullptr;
    for (auto& c : base.children) {
      if (c.tag == child.tag && keyOf(base.tag, c) == key) {
        match = &c;
        break;
      }
    }
    if (match != nullptr && isByPathChild(base.tag, child.tag)) {
      *match = child;  // a dispersion is replaced whole: its parameters depend on its distribution
    } else if (match != nullptr) {
      mergeInto(*match, child);
    } else {
      base.children.push_back(child);
    }
  }
}

XmlNode loadMergedScene(const std::string& path) {
  return IncludeResolver().resolve(parseXmlFile(path, SourceLoc{}));
}

XmlNode loadMergedSceneText(const std::string& text, const std::string& name) {
  return IncludeResolver().resolve(parseXmlText(text, name));
}

}  // namespace chutesim
