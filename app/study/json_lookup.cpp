#include "app/study/json_lookup.h"

#include <cctype>
#include <stdexcept>
#include <vector>

namespace spine::study {
namespace {

// A recursive-descent walk over the text that only keeps the value at the wanted path.
class Walker {
 public:
  Walker(const std::string& t, std::vector<std::string> path) : m_t(t), m_path(std::move(path)) {}

  std::optional<JsonScalar> run() {
    value(0, true);
    skip();
    if (m_i != m_t.size()) fail("trailing characters");
    return m_found;
  }

 private:
  const std::string& m_t;
  std::vector<std::string> m_path;
  std::size_t m_i = 0;
  std::optional<JsonScalar> m_found;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("malformed JSON at character " + std::to_string(m_i + 1) + ": " + what);
  }
  void skip() {
    while (m_i < m_t.size() && std::isspace(static_cast<unsigned char>(m_t[m_i]))) ++m_i;
  }
  char peek() {
    skip();
    if (m_i >= m_t.size()) fail("unexpected end");
    return m_t[m_i];
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++m_i;
  }

  std::string string() {
    expect('"');
    std::string s;
    while (true) {
      if (m_i >= m_t.size()) fail("unterminated string");
      const char c = m_t[m_i++];
      if (c == '"') return s;
      if (c != '\\') {
        s += c;
        continue;
      }
      if (m_i >= m_t.size()) fail("unterminated escape");
      const char e = m_t[m_i++];
      switch (e) {
        case 'n': s += '\n'; break;
        case 't': s += '\t'; break;
        case 'r': s += '\r'; break;
        case 'b': s += '\b'; break;
        case 'f': s += '\f'; break;
        case 'u': {
          if (m_i + 4 > m_t.size()) fail("short \\u escape");
          const unsigned code = unsigned(std::stoul(m_t.substr(m_i, 4), nullptr, 16));
          m_i += 4;
          if (code < 0x80) s += char(code);
          else if (code < 0x800) s += char(0xC0 | (code >> 6)), s += char(0x80 | (code & 0x3F));
          else s += char(0xE0 | (code >> 12)), s += char(0x80 | ((code >> 6) & 0x3F)), s += char(0x80 | (code & 0x3F));
          break;
        }
        default: s += e;
      }
    }
  }

  // Reads one value; `onPath` says whether it lies on the wanted path, at `depth` members deep.
  void value(std::size_t depth, bool onPath) {
    const bool wanted = onPath && depth == m_path.size();
    const char c = peek();
    JsonScalar v;
    if (c == '{') {
      ++m_i;
      v.kind = JsonScalar::Kind::Object;
      if (peek() == '}') {
        ++m_i;
      } else {
        while (true) {
          const std::string key = string();
          expect(':');
          value(depth + 1, onPath && depth < m_path.size() && key == m_path[depth]);
          if (peek() == ',') {
            ++m_i;
            continue;
          }
          expect('}');
          break;
        }
      }
    } else if (c == '[') {
      ++m_i;
      v.kind = JsonScalar::Kind::Array;
      if (peek() == ']') {
        ++m_i;
      } else {
        while (true) {
          value(depth + 1, false);
          if (peek() == ',') {
            ++m_i;
            continue;
          }
          expect(']');
          break;
        }
      }
    } else if (c == '"') {
      v.kind = JsonScalar::Kind::String;
      v.text = string();
    } else if (m_t.compare(m_i, 4, "true") == 0 || m_t.compare(m_i, 5, "false") == 0) {
      v.kind = JsonScalar::Kind::Bool;
      v.text = m_t[m_i] == 't' ? "true" : "false";
      m_i += v.text.size();
    } else if (m_t.compare(m_i, 4, "null") == 0) {
      m_i += 4;
    } else if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
      const std::size_t b = m_i;
      while (m_i < m_t.size() && (std::isdigit(static_cast<unsigned char>(m_t[m_i])) || std::string("+-.eE").find(m_t[m_i]) != std::string::npos))
        ++m_i;
      v.kind = JsonScalar::Kind::Number;
      v.text = m_t.substr(b, m_i - b);
    } else {
      fail(std::string("unexpected '") + c + "'");
    }
    if (wanted) m_found = v;
  }
};

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t b = 0;
  while (true) {
    const std::size_t e = key.find('.', b);
    parts.push_back(key.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) return parts;
    b = e + 1;
  }
}

}  // namespace

std::optional<JsonScalar> jsonLookup(const std::string& json, const std::string& dottedKey) {
  return Walker(json, split(dottedKey)).run();
}

}  // namespace spine::study
