// Paths to one attribute of a scenario XML document, a small subset of XPath:
//
//     subject@mass
//     muscles/lambda@kp
//     muscles/stim[@target='abdominal']@value
//     discs/level[@name='L4L5']@variant
//     stop[@time]@time                      (the <stop> that has a time attribute)
//
// Steps name child elements from the root <scenario>; each step may carry predicates [@a='v']
// (attribute a equals v) or [@a] (attribute a present); the path ends with @attribute. A bare
// "@name" is an attribute of the root.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace spine::study {

struct PathStep {
  std::string element;
  std::vector<std::pair<std::string, std::optional<std::string>>> predicates;   // (attribute, value)
};

struct AttributePath {
  std::string text;                 // as written
  std::vector<PathStep> steps;
  std::string attribute;
};

// A path that is malformed, or does not lead to exactly one element. problem() and expected()
// are the parts of the one-line study error (docs/studies.md §Error messages).
class PathError : public std::runtime_error {
 public:
  PathError(std::string problem, std::string expected)
      : std::runtime_error(problem + "; expected " + expected), m_problem(std::move(problem)),
        m_expected(std::move(expected)) {}
  const std::string& problem() const { return m_problem; }
  const std::string& expected() const { return m_expected; }

 private:
  std::string m_problem, m_expected;
};

// Parses the text of a path; throws PathError naming the character where it went wrong.
AttributePath parseAttributePath(const std::string& text);

// The element the path's steps lead to, below the document's root element.
// Without `create`: nullptr when a step matches nothing. With `create`: a missing element is
// added under its parent with the step's [@a='v'] predicates as attributes (a step with an [@a]
// predicate cannot be created: PathError). More than one match is always a PathError.
tinyxml2::XMLElement* findElement(tinyxml2::XMLDocument& doc, const AttributePath& path, bool create);

// The attribute's text in `doc`, or nothing when the element or the attribute is absent.
std::optional<std::string> attributeValue(tinyxml2::XMLDocument& doc, const AttributePath& path);

// Sets the attribute (creating the element when needed, as findElement with create).
void setAttribute(tinyxml2::XMLDocument& doc, const AttributePath& path, const std::string& value);

}  // namespace spine::study
