#include "app/study/attribute_path.h"

#include <tinyxml2.h>

#include <cctype>

namespace spine::study {
namespace {

bool nameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool nameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
}

const char* kForm =
    "a path such as subject@mass, muscles/lambda@kp or muscles/stim[@target='abdominal']@value";

class Parser {
 public:
  explicit Parser(const std::string& t) : m_t(t) {}

  AttributePath parse() {
    AttributePath p;
    p.text = m_t;
    if (m_t.empty()) fail("the path is empty");
    while (peek() != '@') {
      PathStep step;
      step.element = name("an element name");
      while (peek() == '[') step.predicates.push_back(predicate());
      p.steps.push_back(step);
      if (peek() == '/') {
        ++m_i;
        if (peek() == '@' || atEnd()) fail("a '/' is followed by an element name");
        continue;
      }
      if (peek() != '@') fail(atEnd() ? "the path ends without an @attribute" : "unexpected " + here());
    }
    ++m_i;  // '@'
    p.attribute = name("an attribute name after '@'");
    if (!atEnd()) fail("unexpected " + here() + " after the attribute");
    return p;
  }

 private:
  const std::string& m_t;
  std::size_t m_i = 0;

  bool atEnd() const { return m_i >= m_t.size(); }
  char peek() const { return atEnd() ? '\0' : m_t[m_i]; }
  std::string here() const { return "'" + std::string(1, m_t[m_i]) + "' at character " + std::to_string(m_i + 1); }

  [[noreturn]] void fail(const std::string& problem) const {
    throw PathError("malformed path \"" + m_t + "\": " + problem, kForm);
  }

  std::string name(const std::string& what) {
    if (atEnd() || !nameStart(peek()))
      fail("expected " + what + (atEnd() ? " at the end" : ", found " + here()));
    const std::size_t b = m_i;
    while (!atEnd() && nameChar(peek())) ++m_i;
    return m_t.substr(b, m_i - b);
  }

  std::pair<std::string, std::optional<std::string>> predicate() {
    ++m_i;  // '['
    if (peek() != '@') fail("a predicate starts with '@' (as in [@target='back']), found " + (atEnd() ? std::string("the end") : here()));
    ++m_i;
    std::pair<std::string, std::optional<std::string>> pred;
    pred.first = name("an attribute name in the predicate");
    if (peek() == '=') {
      ++m_i;
      const char quote = peek();
      if (quote != '\'' && quote != '"') fail("the value of a predicate is quoted ('...'), found " + (atEnd() ? std::string("the end") : here()));
      const std::size_t b = ++m_i;
      while (!atEnd() && peek() != quote) ++m_i;
      if (atEnd()) fail("unterminated quote in a predicate");
      pred.second = m_t.substr(b, m_i - b);
      ++m_i;
    }
    if (peek() != ']') fail("a predicate ends with ']', found " + (atEnd() ? std::string("the end") : here()));
    ++m_i;
    return pred;
  }
};

bool matches(const tinyxml2::XMLElement* e, const PathStep& step) {
  if (step.element != e->Name()) return false;
  for (const auto& [attribute, value] : step.predicates) {
    const char* v = e->Attribute(attribute.c_str());
    if (!v || (value && *value != v)) return false;
  }
  return true;
}

std::string describeStep(const PathStep& step) {
  std::string s = "<" + step.element;
  for (const auto& [a, v] : step.predicates) s += v ? " " + a + "=\"" + *v + "\"" : " " + a + "=...";
  return s + ">";
}

}  // namespace

AttributePath parseAttributePath(const std::string& text) { return Parser(text).parse(); }

tinyxml2::XMLElement* findElement(tinyxml2::XMLDocument& doc, const AttributePath& path, bool create) {
  tinyxml2::XMLElement* at = doc.RootElement();
  if (!at) throw PathError("the scenario document has no root element", "a <scenario> document");
  for (const PathStep& step : path.steps) {
    tinyxml2::XMLElement* found = nullptr;
    std::vector<int> lines;
    for (tinyxml2::XMLElement* c = at->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (!matches(c, step)) continue;
      if (!found) found = c;
      lines.push_back(c->GetLineNum());
    }
    if (lines.size() > 1) {
      std::string where;
      for (std::size_t i = 0; i < lines.size(); ++i) where += (i ? ", " : "") + std::to_string(lines[i]);
      throw PathError("path \"" + path.text + "\": " + describeStep(step) + " matches " +
                          std::to_string(lines.size()) + " elements inside <" + at->Name() +
                          "> (lines " + where + " of the base scenario)",
                      "a path to exactly one element: add a predicate such as [@target='...'] or [@time]");
    }
    if (!found) {
      if (!create) return nullptr;
      for (const auto& [a, v] : step.predicates)
        if (!v)
          throw PathError("path \"" + path.text + "\": the base scenario has no " + describeStep(step) +
                              " inside <" + at->Name() + ">, and a predicate [@" + a + "] cannot create one",
                          "an element that exists in the base scenario, or predicates [@a='v'] only");
      found = doc.NewElement(step.element.c_str());
      for (const auto& [a, v] : step.predicates) found->SetAttribute(a.c_str(), v->c_str());
      at->InsertEndChild(found);
    }
    at = found;
  }
  return at;
}

std::optional<std::string> attributeValue(tinyxml2::XMLDocument& doc, const AttributePath& path) {
  const tinyxml2::XMLElement* e = findElement(doc, path, false);
  if (!e) return std::nullopt;
  const char* v = e->Attribute(path.attribute.c_str());
  if (!v) return std::nullopt;
  return std::string(v);
}

void setAttribute(tinyxml2::XMLDocument& doc, const AttributePath& path, const std::string& value) {
  findElement(doc, path, true)->SetAttribute(path.attribute.c_str(), value.c_str());
}

}  // namespace spine::study
