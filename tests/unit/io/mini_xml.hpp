#pragma once
// A deliberately strict, tiny XML reader for tests: elements, attributes, text, the XML declaration,
// a DOCTYPE and comments. Throws std::runtime_error on anything malformed (unclosed or mismatched
// tags, bad attributes), so a test that parses a document also checks that it is well formed.
#include <cctype>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphcut::io::test {

struct XmlNode {
  std::string name, text;
  std::map<std::string, std::string> attributes;
  std::vector<std::unique_ptr<XmlNode>> children;
  /// Children with this element name.
  std::vector<const XmlNode*> all(const std::string& n) const {
    std::vector<const XmlNode*> out;
    for (const auto& c : children)
      if (c->name == n) out.push_back(c.get());
    return out;
  }
  const XmlNode& one(const std::string& n) const {
    const auto v = all(n);
    if (v.size() != 1) throw std::runtime_error("expected one <" + n + "> in <" + name + ">");
    return *v[0];
  }
};

class MiniXml {
 public:
  static std::unique_ptr<XmlNode> parse(const std::string& doc) {
    MiniXml p(doc);
    p.skip_prolog();
    auto root = p.element();
    p.skip_space_and_comments();
    if (p.i_ != doc.size()) throw std::runtime_error("content after the root element");
    return root;
  }

 private:
  explicit MiniXml(const std::string& d) : d_(d) {}
  const std::string& d_;
  std::size_t i_ = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("XML error at offset " + std::to_string(i_) + ": " + what);
  }
  bool starts(const char* s) const { return d_.compare(i_, std::char_traits<char>::length(s), s) == 0; }
  void space() {
    while (i_ < d_.size() && std::isspace(static_cast<unsigned char>(d_[i_]))) ++i_;
  }
  void skip_until(const char* end) {
    const auto p = d_.find(end, i_);
    if (p == std::string::npos) fail(std::string("missing ") + end);
    i_ = p + std::char_traits<char>::length(end);
  }
  void skip_space_and_comments() {
    for (space(); starts("<!--"); space()) skip_until("-->");
  }
  void skip_prolog() {
    for (skip_space_and_comments(); starts("<?") || starts("<!DOCTYPE"); skip_space_and_comments())
      skip_until(starts("<?") ? "?>" : ">");
  }
  std::string name() {
    const std::size_t b = i_;
    while (i_ < d_.size() && (std::isalnum(static_cast<unsigned char>(d_[i_])) || d_[i_] == '_' ||
                              d_[i_] == ':' || d_[i_] == '-' || d_[i_] == '.'))
      ++i_;
    if (i_ == b) fail("expected a name");
    return d_.substr(b, i_ - b);
  }
  static std::string unescape(const std::string& s) {
    std::string out;
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (s[k] != '&') {
        out += s[k];
        continue;
      }
      const auto semi = s.find(';', k);
      if (semi == std::string::npos) throw std::runtime_error("bad entity");
      const std::string e = s.substr(k + 1, semi - k - 1);
      static const std::map<std::string, char> ents{
          {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
      const auto it = ents.find(e);
      if (it == ents.end()) throw std::runtime_error("unknown entity &" + e + ";");
      out += it->second;
      k = semi;
    }
    return out;
  }
  std::unique_ptr<XmlNode> element() {
    if (i_ >= d_.size() || d_[i_] != '<') fail("expected '<'");
    ++i_;
    auto node = std::make_unique<XmlNode>();
    node->name = name();
    for (;;) {
      space();
      if (starts("/>")) {
        i_ += 2;
        return node;
      }
      if (starts(">")) {
        ++i_;
        break;
      }
      const std::string key = name();
      space();
      if (!starts("=")) fail("expected '=' after attribute " + key);
      ++i_;
      space();
      if (i_ >= d_.size() || (d_[i_] != '"' && d_[i_] != '\'')) fail("expected a quoted value");
      const char q = d_[i_++];
      const auto end = d_.find(q, i_);
      if (end == std::string::npos) fail("unterminated attribute value");
      if (!node->attributes.emplace(key, unescape(d_.substr(i_, end - i_))).second) fail("duplicate " + key);
      i_ = end + 1;
    }
    for (;;) {
      const auto lt = d_.find('<', i_);
      if (lt == std::string::npos) fail("unclosed <" + node->name + ">");
      node->text += unescape(d_.substr(i_, lt - i_));
      i_ = lt;
      if (starts("<!--")) {
        skip_until("-->");
      } else if (starts("</")) {
        i_ += 2;
        if (name() != node->name) fail("mismatched </...> for <" + node->name + ">");
        space();
        if (!starts(">")) fail("expected '>'");
        ++i_;
        return node;
      } else {
        node->children.push_back(element());
      }
    }
  }
};

}  // namespace sphcut::io::test
