// The keyword manual (docs/keywords.md) documents every keyword of the keyword table and every
// field of every card, so the manual cannot fall behind the reader.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "deck/keyword_table.h"

namespace {

const char* kManualPath = PDAMP_SOURCE_DIR "/docs/keywords.md";

struct Section {
  std::string heading;  // the heading line, '#'s removed
  int level = 0;        // number of leading '#'
  std::string body;     // the heading and everything up to the next heading of the same or a higher level
};

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

int heading_level(const std::string& line) {
  size_t n = 0;
  while (n < line.size() && line[n] == '#') ++n;
  return n > 0 && n < line.size() && line[n] == ' ' ? static_cast<int>(n) : 0;
}

// Headings inside fenced code blocks (``` ... ```) are not headings.
std::vector<Section> sections(const std::vector<std::string>& lines) {
  std::vector<Section> result;
  bool in_code = false;
  std::vector<std::pair<size_t, int>> heads;  // line index, level
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("```", 0) == 0) in_code = !in_code;
    if (!in_code && heading_level(lines[i]) > 0) heads.emplace_back(i, heading_level(lines[i]));
  }
  for (size_t h = 0; h < heads.size(); ++h) {
    const auto [start, level] = heads[h];
    size_t end = lines.size();
    for (size_t k = h + 1; k < heads.size(); ++k)
      if (heads[k].second <= level) {
        end = heads[k].first;
        break;
      }
    Section s;
    s.level = level;
    s.heading = lines[start].substr(static_cast<size_t>(level) + 1);
    for (size_t i = start; i < end; ++i) s.body += lines[i] + "\n";
    result.push_back(std::move(s));
  }
  return result;
}

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '*'; }

// Whether `word` occurs in `text` as a whole token (not as part of a longer name).
bool contains_word(const std::string& text, const std::string& word) {
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const bool left = at == 0 || !is_name_char(text[at - 1]);
    const size_t after = at + word.size();
    const bool right = after >= text.size() || !is_name_char(text[after]);
    if (left && right) return true;
  }
  return false;
}

// The sections whose heading names `*NAME` as a whole token.
std::vector<const Section*> keyword_sections(const std::vector<Section>& all, const std::string& name) {
  std::vector<const Section*> found;
  for (const Section& s : all)
    if (contains_word(s.heading, "*" + name)) found.push_back(&s);
  return found;
}

}  // namespace

TEST_CASE("the keyword manual documents every keyword and every field", "[deck][manual]") {
  const std::vector<std::string> lines = read_lines(kManualPath);
  INFO("manual: " << kManualPath);
  REQUIRE_FALSE(lines.empty());
  const std::vector<Section> all = sections(lines);

  REQUIRE_FALSE(pdamp::keyword_table().empty());
  for (const pdamp::KeywordSpec& spec : pdamp::keyword_table()) {
    const std::vector<const Section*> found = keyword_sections(all, spec.name);
    if (found.empty()) {
      FAIL_CHECK("docs/keywords.md has no heading for *" << spec.name);
      continue;
    }
    std::string text;
    for (const Section* s : found) text += s->body;

    std::vector<const pdamp::CardSpec*> cards;
    for (const pdamp::CardSpec& c : spec.head) cards.push_back(&c);
    for (const pdamp::CardSpec& c : spec.repeat) cards.push_back(&c);
    for (size_t i = 0; i < cards.size(); ++i)
      for (const pdamp::FieldSpec& field : cards[i]->fields)
        if (!contains_word(text, field.name))
          FAIL_CHECK("docs/keywords.md: the section of *" << spec.name << " does not mention field " << field.name
                                                          << " (card " << i + 1 << ")");
  }
}

TEST_CASE("the keyword manual documents the reader's own keywords", "[deck][manual]") {
  const std::vector<Section> all = sections(read_lines(kManualPath));
  for (const char* name : {"KEYWORD", "INCLUDE", "INCLUDE_PATH", "INCLUDE_PATH_RELATIVE", "COMMENT", "END"})
    if (keyword_sections(all, name).empty()) FAIL_CHECK("docs/keywords.md has no heading for *" << name);
}

TEST_CASE("every keyword heading of the manual names a keyword pdamp reads", "[deck][manual]") {
  const std::vector<std::string> known = pdamp::all_keyword_names();
  const std::set<std::string> names(known.begin(), known.end());
  for (const Section& s : sections(read_lines(kManualPath))) {
    // A keyword section's heading is `*NAME` alone (section headings elsewhere are prose).
    std::string h = s.heading;
    while (!h.empty() && std::isspace(static_cast<unsigned char>(h.back()))) h.pop_back();
    if (h.size() < 2 || h[0] != '*') continue;
    const std::string name = h.substr(1);
    if (!std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isupper(static_cast<unsigned char>(c)) || c == '_'; }))
      continue;
    if (!names.count(name)) FAIL_CHECK("docs/keywords.md documents *" << name << ", which pdamp does not read");
  }
}
