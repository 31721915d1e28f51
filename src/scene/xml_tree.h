#pragma once
// A light XML tree owned by the scene reader: tags, attributes and children, each attribute with the
// place it was written (file, line, element), so that errors found after include merging still name
// the line a value came from (DESIGN.md convention 2). Built from tinyxml2, which is private to it.
#include <optional>
#include <string>
#include <vector>

#include "core/source_loc.h"

namespace chutesim {

struct XmlAttribute {
  std::string name;
  std::string value;
  SourceLoc loc;  // file and line of this attribute, element = its element's tag
  // The value parsed once, by the grammar check (scene/attribute_value.h): in SI for a quantity, or
  // a whole number. The scenario builder reads these, never the text again.
  std::optional<double> checked_si;
  std::optional<long long> checked_integer;
};

// An attribute as written, not checked yet.
inline XmlAttribute writtenAttribute(std::string name, std::string value, SourceLoc loc) {
  XmlAttribute a;
  a.name = std::move(name);
  a.value = std::move(value);
  a.loc = std::move(loc);
  return a;
}

struct XmlNode {
  std::string tag;
  SourceLoc loc;  // where the element starts (the last file that wrote it, after merging)
  std::vector<XmlAttribute> attributes;  // in document order
  std::vector<XmlNode> children;         // elements only (comments dropped; text is an error)

  const XmlAttribute* find(const std::string& attribute_name) const;
  XmlAttribute* find(const std::string& attribute_name);
};

// Parses XML text as if it were the file `file` (the label used in every SourceLoc). Throws
// InputError at tinyxml2's error line for malformed XML, or for character data inside an element.
XmlNode parseXmlText(const std::string& text, const std::string& file);

// Reads and parses the file `path`; `where` is the place that asked for it (an include element or
// nothing for the top file), used when the file cannot be read.
XmlNode parseXmlFile(const std::string& path, const SourceLoc& where);

}  // namespace chutesim
