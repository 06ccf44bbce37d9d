#include "xml.hpp"

#include <cstdint>

namespace glissade::detail {

XmlError::XmlError(int l, int c, const std::string& r)
    : std::runtime_error("line " + std::to_string(l) + ", column " + std::to_string(c) + ": " + r),
      line(l),
      column(c),
      reason(r) {}

const std::string* XmlElement::attribute(std::string_view name) const {
  for (const auto& [key, value] : attributes)
    if (key == name) return &value;
  return nullptr;
}

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isNameStart(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == ':' || static_cast<unsigned char>(c) >= 0x80;
}
bool isNameChar(char c) { return isNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  XmlElement document() {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") advance(3);  // byte order mark
    skipMisc();
    if (done() || peek() != '<') fail("a root element");
    XmlElement root;
    bool open = startTag(root);
    std::vector<XmlElement*> stack;  // open elements, innermost last
    if (open) stack.push_back(&root);
    while (!stack.empty()) {
      if (done()) fail("a closing tag </" + stack.back()->name + "> (the document ends first)");
      if (peek() != '<') {
        if (peek() == '&') entity();  // checked, skipped: text is not kept
        else advance(1);
        continue;
      }
      if (skipSpecial()) continue;
      if (at("</")) {
        advance(2);
        const std::string name = readName();
        skipSpaces();
        expect('>');
        if (name != stack.back()->name) fail("</" + stack.back()->name + "> (got </" + name + ">)");
        stack.pop_back();
        continue;
      }
      if (static_cast<int>(stack.size()) >= kMaxXmlDepth)
        fail("elements nested at most " + std::to_string(kMaxXmlDepth) + " deep");
      XmlElement& parent = *stack.back();
      parent.children.emplace_back();
      XmlElement& child = parent.children.back();
      if (startTag(child)) stack.push_back(&child);
    }
    skipMisc();
    if (!done()) fail("nothing after the root element");
    return root;
  }

 private:
  bool done() const { return pos_ >= s_.size(); }
  char peek() const { return s_[pos_]; }
  bool at(std::string_view t) const { return s_.substr(pos_, t.size()) == t; }
  void advance(std::size_t n) {
    for (std::size_t i = 0; i < n && pos_ < s_.size(); ++i, ++pos_) {
      if (s_[pos_] == '\n') {
        ++line_;
        column_ = 1;
      } else {
        ++column_;
      }
    }
  }
  [[noreturn]] void fail(const std::string& expected) const { throw XmlError(line_, column_, "expected " + expected); }
  void expect(char c) {
    if (done() || peek() != c) fail(std::string("'") + c + "'");
    advance(1);
  }
  void skipSpaces() {
    while (!done() && isSpace(peek())) advance(1);
  }
  /// Skips up to and including `end`; fails when it never comes.
  void skipPast(std::string_view end, const char* what) {
    const std::size_t found = s_.find(end, pos_);
    if (found == std::string_view::npos) fail(std::string("the end of ") + what);
    advance(found + end.size() - pos_);
  }
  /// Comments, processing instructions, CDATA and the document type declaration.
  bool skipSpecial() {
    if (at("<!--")) {
      skipPast("-->", "a comment");
    } else if (at("<?")) {
      skipPast("?>", "a processing instruction");
    } else if (at("<![CDATA[")) {
      skipPast("]]>", "a CDATA section");
    } else if (at("<!DOCTYPE")) {
      const std::size_t close = s_.find('>', pos_), subset = s_.find('[', pos_);
      if (subset != std::string_view::npos && subset < close) fail("a document type declaration without an internal subset");
      skipPast(">", "the document type declaration");
    } else {
      return false;
    }
    return true;
  }
  void skipMisc() {
    while (true) {
      skipSpaces();
      if (done() || !skipSpecial()) return;
    }
  }
  std::string readName() {
    if (done() || !isNameStart(peek())) fail("a name");
    const std::size_t start = pos_;
    while (!done() && isNameChar(peek())) advance(1);
    return std::string(s_.substr(start, pos_ - start));
  }
  /// An entity or character reference at '&', decoded.
  std::string entity() {
    const std::size_t semicolon = s_.find(';', pos_);
    if (semicolon == std::string_view::npos || semicolon - pos_ > 12) fail("an entity such as &amp; ended by ';'");
    const std::string_view name = s_.substr(pos_ + 1, semicolon - pos_ - 1);
    std::string out;
    const std::pair<std::string_view, char> named[] = {{"lt", '<'}, {"gt", '>'}, {"amp", '&'}, {"quot", '"'}, {"apos", '\''}};
    for (const auto& [entity, c] : named)
      if (name == entity) out.push_back(c);
    if (out.empty()) {
      if (name.size() < 2 || name[0] != '#')
        fail("a known entity (&lt; &gt; &amp; &quot; &apos; or a character reference)");
      const bool hex = name[1] == 'x';
      std::uint32_t cp = 0;
      const std::string_view digits = name.substr(hex ? 2 : 1);
      if (digits.empty()) fail("a character reference with digits");
      for (const char c : digits) {
        int d = -1;
        if (c >= '0' && c <= '9') d = c - '0';
        else if (hex && c >= 'a' && c <= 'f') d = c - 'a' + 10;
        else if (hex && c >= 'A' && c <= 'F') d = c - 'A' + 10;
        if (d < 0) fail("a character reference of digits");
        cp = cp * (hex ? 16 : 10) + static_cast<std::uint32_t>(d);
        if (cp > 0x10FFFF) fail("a character reference below U+110000");
      }
      appendUtf8(out, cp);
    }
    advance(semicolon + 1 - pos_);
    return out;
  }
  /// A start tag at '<' into `e`; returns whether the element stays open (not "/>").
  bool startTag(XmlElement& e) {
    e.line = line_;
    expect('<');
    e.name = readName();
    while (true) {
      const bool spaced = !done() && isSpace(peek());
      skipSpaces();
      if (done()) fail("the end of the start tag <" + e.name + ">");
      if (at("/>")) {
        advance(2);
        return false;
      }
      if (peek() == '>') {
        advance(1);
        return true;
      }
      if (!spaced) fail("a space before an attribute");
      std::string key = readName();
      skipSpaces();
      expect('=');
      skipSpaces();
      if (done() || (peek() != '"' && peek() != '\'')) fail("a quoted attribute value");
      const char quote = peek();
      advance(1);
      std::string value;
      while (true) {
        if (done()) fail("the closing quote of attribute '" + key + "'");
        const char c = peek();
        if (c == quote) break;
        if (c == '<') fail("no '<' in an attribute value");
        if (c == '&') {
          value += entity();
        } else {
          value += c;
          advance(1);
        }
      }
      advance(1);
      if (e.attribute(key)) fail("attribute '" + key + "' once");
      e.attributes.emplace_back(std::move(key), std::move(value));
    }
  }

  std::string_view s_;
  std::size_t pos_ = 0;
  int line_ = 1, column_ = 1;
};

}  // namespace

XmlElement parseXml(std::string_view text) { return Parser(text).document(); }

}  // namespace glissade::detail
