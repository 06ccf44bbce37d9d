#pragma once
// A small, strict XML reader for robot descriptions (URDF): elements with attributes, in document
// order; text, comments, CDATA sections, processing instructions and the document type
// declaration are skipped. Attribute values are unescaped (&lt; &gt; &amp; &quot; &apos; and
// character references). What it does not accept is an error naming the line and column:
// mismatched or unclosed tags, duplicate attributes, a second root element, nesting deeper than
// kMaxXmlDepth (parsing uses no recursion whose depth the input controls).
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glissade::detail {

inline constexpr int kMaxXmlDepth = 256;

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< in document order
  std::vector<XmlElement> children;                             ///< child elements, in document order
  int line = 0;                                                 ///< of the start tag (1-based)

  /// The value of attribute `name`, or null.
  const std::string* attribute(std::string_view name) const;
};

/// The root element of `text`. Throws XmlError on malformed input.
XmlElement parseXml(std::string_view text);

struct XmlError : std::runtime_error {
  XmlError(int line, int column, const std::string& reason);
  int line, column;
  std::string reason;
};

}  // namespace glissade::detail
