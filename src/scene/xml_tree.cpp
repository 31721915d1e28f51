#include "scene/xml_tree.h"

#include <tinyxml2.h>

#include <fstream>
#include <sstream>

#include "core/input_error.h"
#include "core/input_file.h"

namespace chutesim {
namespace {

bool isBlank(const char* text) {
  for (const char* c = text; c != nullptr && *c != '\0'; ++c) {
    if (*c != ' ' && *c != '\t' && *c != '\n' && *c != '\r') return false;
  }
  return true;
}

// What a tinyxml2 error usually means in a hand-written scene file.
std::string explain(tinyxml2::XMLError id) {
  switch (id) {
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: return "an element is malformed (check its '<', '>' or '/>' and quotes)";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: return "an attribute is malformed (write name=\"value\")";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: return "an end tag does not match the element it closes";
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: return "the document is empty";
    case tinyxml2::XML_ERROR_PARSING_COMMENT: return "a comment is not closed with '-->'";
    case tinyxml2::XML_ERROR_PARSING_TEXT: return "text could not be parsed";
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: return "the <?xml ...?> declaration is malformed";
    default: return "the file is not well-formed XML";
  }
}

// Copies one tinyxml2 element (and its subtree) into the light tree.
XmlNode convert(const tinyxml2::XMLElement& element, const std::string& file) {
  XmlNode node;
  node.tag = element.Name();
  node.loc = SourceLoc{file, element.GetLineNum(), node.tag};
  for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
    node.attributes.push_back(writtenAttribute(a->Name(), a->Value(), SourceLoc{file, a->GetLineNum(), node.tag}));
  }
  for (const tinyxml2::XMLNode* child = element.FirstChild(); child != nullptr; child = child->NextSibling()) {
    if (const tinyxml2::XMLElement* e = child->ToElement()) {
      node.children.push_back(convert(*e, file));
    } else if (const tinyxml2::XMLText* t = child->ToText()) {
      if (!isBlank(t->Value())) {
        throw InputError(SourceLoc{file, t->GetLineNum(), node.tag},
                         "text is not allowed inside an element (write values as attributes)");
      }
    }
  }
  return node;
}

}  // namespace

const XmlAttribute* XmlNode::find(const std::string& attribute_name) const {
  for (const auto& a : attributes) {
    if (a.name == attribute_name) return &a;
  }
  return nullptr;
}

XmlAttribute* XmlNode::find(const std::string& attribute_name) {
  for (auto& a : attributes) {
    if (a.name == attribute_name) return &a;
  }
  return nullptr;
}

XmlNode parseXmlText(const std::string& text, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    std::string message = std::string("malformed XML (") + doc.ErrorName() + "): " + explain(doc.ErrorID());
    // tinyxml2's ErrorStr() is "Error=... ErrorID=... Line number=N" plus ": detail" when it has one.
    const std::string detail = doc.ErrorStr() != nullptr ? doc.ErrorStr() : "";
    const auto at = detail.find(": ", detail.find("Line number="));
    if (detail.find("Line number=") != std::string::npos && at != std::string::npos) message += " (" + detail.substr(at + 2) + ")";
    throw InputError(SourceLoc{file, doc.ErrorLineNum(), ""}, message);
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) throw InputError(SourceLoc{file, 1, ""}, "no root element (expected <scene>)");
  return convert(*root, file);
}

XmlNode parseXmlFile(const std::string& path, const SourceLoc& where) {
  return parseXmlText(readInputFile(path, where, "scene file", kMaxSceneFileBytes), path);
}

}  // namespace chutesim
