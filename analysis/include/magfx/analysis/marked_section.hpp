// The one way generated text enters a hand-written document: between the lines
// `<!-- NAME:begin -->` and `<!-- NAME:end -->`. Used by `magfx budget --update-readme`
// (budget-table), the rounding table test (rounding-table) and scripts/synth-table.sh
// (synth-table, same convention in awk).
//
//   std::string doc = read_text_file("README.md");
//   write_text_file("README.md", replace_marked_section(doc, "budget-table", table));
#pragma once

#include <string>

namespace magfx::analysis {

/// "<!-- NAME:begin -->" and "<!-- NAME:end -->".
std::string section_begin_marker(const std::string& name);
std::string section_end_marker(const std::string& name);

/// The text between the begin marker's line and the end marker (what replace_marked_section
/// puts there). Throws std::runtime_error naming `origin` and the markers when they are missing.
std::string marked_section(const std::string& text, const std::string& name,
                           const std::string& origin);

/// `text` with the section between the markers replaced by `content` (which should end with a
/// newline); the markers stay. Throws as marked_section.
std::string replace_marked_section(const std::string& text, const std::string& name,
                                   const std::string& content, const std::string& origin);

/// Rewrites the section NAME of the file `path` in place.
void update_marked_section(const std::string& path, const std::string& name,
                           const std::string& content);

}  // namespace magfx::analysis
