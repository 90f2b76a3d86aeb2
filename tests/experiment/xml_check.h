// A small XML well-formedness checker for the report's and the replay's SVG and HTML (which
// are written as XHTML-style markup): tags nest and close, attributes are quoted and unique,
// entities are known, CDATA sections and comments end. Collects every element for queries.
#pragma once

#include <cctype>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace shepherd::experiment::testing {

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // direct text content (entities kept as written)
};

struct XmlDocument {
  std::vector<Element> elements;  // in document order
  std::string error;              // empty when well-formed

  int Count(std::string_view name) const {
    int n = 0;
    for (const auto& e : elements) n += e.name == name;
    return n;
  }
  // Elements named `name` whose attribute `attr` equals `value`.
  int CountWith(std::string_view name, std::string_view attr, std::string_view value) const {
    int n = 0;
    for (const auto& e : elements) {
      auto it = e.attributes.find(std::string(attr));
      n += e.name == name && it != e.attributes.end() && it->second == value;
    }
    return n;
  }
  const Element* FindById(std::string_view id) const {
    for (const auto& e : elements) {
      auto it = e.attributes.find("id");
      if (it != e.attributes.end() && it->second == id) return &e;
    }
    return nullptr;
  }
};

inline XmlDocument ParseXml(std::string_view s) {
  XmlDocument doc;
  std::vector<size_t> open;  // indices into doc.elements
  size_t i = 0;
  auto fail = [&](const std::string& what) {
    doc.error = what + " at offset " + std::to_string(i);
    return doc;
  };
  auto is_name = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.';
  };
  bool root_seen = false;
  while (i < s.size()) {
    if (s[i] != '<') {
      if (s[i] == '&') {
        const size_t semi = s.find(';', i);
        if (semi == std::string_view::npos) return fail("unterminated entity");
        const std::string_view entity = s.substr(i + 1, semi - i - 1);
        if (!(entity == "amp" || entity == "lt" || entity == "gt" || entity == "quot" ||
              entity == "apos" || (!entity.empty() && entity[0] == '#'))) {
          return fail("unknown entity &" + std::string(entity) + ";");
        }
      } else if (open.empty() && !std::isspace(static_cast<unsigned char>(s[i]))) {
        return fail("text outside the root element");
      }
      if (!open.empty()) doc.elements[open.back()].text += s[i];
      ++i;
      continue;
    }
    if (s.substr(i, 4) == "<!--") {
      const size_t end = s.find("-->", i + 4);
      if (end == std::string_view::npos) return fail("unterminated comment");
      i = end + 3;
    } else if (s.substr(i, 9) == "<![CDATA[") {
      const size_t end = s.find("]]>", i + 9);
      if (end == std::string_view::npos) return fail("unterminated CDATA");
      if (!open.empty()) doc.elements[open.back()].text += s.substr(i + 9, end - i - 9);
      i = end + 3;
    } else if (s.substr(i, 2) == "<!" || s.substr(i, 2) == "<?") {
      const size_t end = s.find('>', i);
      if (end == std::string_view::npos) return fail("unterminated declaration");
      i = end + 1;
    } else if (s.substr(i, 2) == "</") {
      size_t j = i + 2;
      while (j < s.size() && is_name(s[j])) ++j;
      const std::string name(s.substr(i + 2, j - i - 2));
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j >= s.size() || s[j] != '>') return fail("bad end tag");
      if (open.empty() || doc.elements[open.back()].name != name) {
        return fail("end tag </" + name + "> does not match " +
                    (open.empty() ? std::string("nothing") : "<" + doc.elements[open.back()].name + ">"));
      }
      open.pop_back();
      i = j + 1;
    } else {
      if (open.empty() && root_seen) return fail("second root element");
      size_t j = i + 1;
      while (j < s.size() && is_name(s[j])) ++j;
      Element e;
      e.name = std::string(s.substr(i + 1, j - i - 1));
      if (e.name.empty()) return fail("empty tag name");
      bool self_closing = false;
      while (true) {
        while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
        if (j >= s.size()) return fail("unterminated tag <" + e.name + ">");
        if (s[j] == '>') { ++j; break; }
        if (s.substr(j, 2) == "/>") { self_closing = true; j += 2; break; }
        size_t k = j;
        while (k < s.size() && is_name(s[k])) ++k;
        if (k == j) return fail("bad attribute in <" + e.name + ">");
        const std::string attr(s.substr(j, k - j));
        if (k >= s.size() || s[k] != '=') return fail("attribute " + attr + " has no value");
        ++k;
        if (k >= s.size() || (s[k] != '"' && s[k] != '\'')) return fail("attribute " + attr + " is not quoted");
        const char quote = s[k];
        const size_t close = s.find(quote, k + 1);
        if (close == std::string_view::npos) return fail("unterminated attribute " + attr);
        const std::string value(s.substr(k + 1, close - k - 1));
        if (value.find('<') != std::string::npos) return fail("'<' in attribute " + attr);
        if (!e.attributes.emplace(attr, value).second) return fail("duplicate attribute " + attr);
        j = close + 1;
      }
      root_seen = true;
      doc.elements.push_back(std::move(e));
      if (!self_closing) open.push_back(doc.elements.size() - 1);
      i = j;
    }
  }
  if (!open.empty()) {
    i = s.size();
    return fail("unclosed <" + doc.elements[open.back()].name + ">");
  }
  if (!root_seen) return fail("no element");
  return doc;
}

}  // namespace shepherd::experiment::testing
