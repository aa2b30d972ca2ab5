#pragma once
// A minimal XML tag/attribute scanner for the subset libzome writes (elements, attributes in
// double quotes, comments, the XML declaration; no entities in attribute values). Enough to
// read a .vZome document back in tests without a full XML library.
#include <cctype>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace zome::fixture {

struct XmlElement {
  std::string name;  ///< qualified name as written ("vzome:vZome", "EditHistory")
  std::map<std::string, std::string> attributes;
  std::vector<XmlElement> children;
};

inline XmlElement parseXml(const std::string& text) {
  size_t i = 0;
  auto fail = [&](const std::string& why) { throw std::runtime_error("xml: " + why + " at offset " + std::to_string(i)); };
  auto skipSpace = [&]() {
    while (i < text.size() && std::isspace((unsigned char)text[i])) ++i;
  };
  std::vector<XmlElement> stack;
  XmlElement root;
  bool haveRoot = false;
  while (i < text.size()) {
    if (text[i] != '<') {
      if (!std::isspace((unsigned char)text[i])) fail("unexpected text");
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      const size_t e = text.find("-->", i);
      if (e == std::string::npos) fail("unterminated comment");
      i = e + 3;
      continue;
    }
    if (text.compare(i, 2, "<?") == 0) {
      const size_t e = text.find("?>", i);
      if (e == std::string::npos) fail("unterminated declaration");
      i = e + 2;
      continue;
    }
    if (text.compare(i, 2, "</") == 0) {
      const size_t e = text.find('>', i);
      if (e == std::string::npos) fail("unterminated end tag");
      const std::string name = text.substr(i + 2, e - i - 2);
      if (stack.empty() || stack.back().name != name) fail("mismatched end tag " + name);
      XmlElement done = std::move(stack.back());
      stack.pop_back();
      if (stack.empty()) {
        root = std::move(done);
        haveRoot = true;
      } else
        stack.back().children.push_back(std::move(done));
      i = e + 1;
      continue;
    }
    ++i;
    XmlElement el;
    while (i < text.size() && !std::isspace((unsigned char)text[i]) && text[i] != '>' && text[i] != '/') el.name += text[i++];
    if (el.name.empty()) fail("empty tag name");
    bool selfClosing = false;
    for (;;) {
      skipSpace();
      if (i >= text.size()) fail("unterminated tag");
      if (text[i] == '/') {
        if (text.compare(i, 2, "/>") != 0) fail("bad '/'");
        selfClosing = true;
        i += 2;
        break;
      }
      if (text[i] == '>') {
        ++i;
        break;
      }
      std::string key;
      while (i < text.size() && text[i] != '=' && !std::isspace((unsigned char)text[i])) key += text[i++];
      skipSpace();
      if (i >= text.size() || text[i] != '=') fail("attribute without value");
      ++i;
      skipSpace();
      if (i >= text.size() || text[i] != '"') fail("attribute value not quoted");
      const size_t e = text.find('"', i + 1);
      if (e == std::string::npos) fail("unterminated attribute value");
      if (el.attributes.count(key)) fail("duplicate attribute " + key);
      el.attributes[key] = text.substr(i + 1, e - i - 1);
      i = e + 1;
    }
    if (selfClosing) {
      if (stack.empty()) {
        root = std::move(el);
        haveRoot = true;
      } else
        stack.back().children.push_back(std::move(el));
    } else
      stack.push_back(std::move(el));
  }
  if (!stack.empty()) throw std::runtime_error("xml: unclosed element " + stack.back().name);
  if (!haveRoot) throw std::runtime_error("xml: no root element");
  return root;
}

}  // namespace zome::fixture
