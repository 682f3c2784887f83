// Generated sections of documents between <!-- NAME:begin --> / <!-- NAME:end --> markers
// (marked_section.hpp).
#include "magfx/analysis/marked_section.hpp"

#include <stdexcept>
#include <utility>

#include "magfx/analysis/text_file.hpp"

namespace magfx::analysis {

namespace {

/// [start, end) of the section's content: after the begin marker's newline, up to the end marker.
std::pair<std::size_t, std::size_t> section_span(const std::string& text, const std::string& name,
                                                 const std::string& origin) {
  const std::string b = section_begin_marker(name), e = section_end_marker(name);
  const auto i = text.find(b), j = text.find(e);
  if (i == std::string::npos || j == std::string::npos || j < i + b.size())
    throw std::runtime_error(origin + ": markers " + b + " / " + e + " not found");
  std::size_t start = i + b.size();
  if (start < j && text[start] == '\n') ++start;
  return {start, j};
}

}  // namespace

std::string section_begin_marker(const std::string& name) {
  return "<!-- " + name + ":begin -->";
}

std::string section_end_marker(const std::string& name) {
  return "<!-- " + name + ":end -->";
}

std::string marked_section(const std::string& text, const std::string& name,
                           const std::string& origin) {
  const auto [start, end] = section_span(text, name, origin);
  return text.substr(start, end - start);
}

std::string replace_marked_section(const std::string& text, const std::string& name,
                                   const std::string& content, const std::string& origin) {
  const auto [start, end] = section_span(text, name, origin);
  std::string out = text.substr(0, start);
  if (out.back() != '\n') out += '\n';
  return out + content + text.substr(end);
}

void update_marked_section(const std::string& path, const std::string& name,
                           const std::string& content) {
  write_text_file(path, replace_marked_section(read_text_file(path), name, content, path));
}

}  // namespace magfx::analysis
