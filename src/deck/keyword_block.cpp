#include "deck/keyword_block.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/text.h"

namespace pdamp {
namespace {

namespace fs = std::filesystem;

// The include stack: one entry per open file, so a cycle is an attempt to open a file already on it.
struct OpenFile {
  fs::path canonical;
  std::string shown;  // the name as the user wrote it, for messages
};

class DeckFileReader {
 public:
  std::vector<KeywordBlock> blocks;

  void read(const fs::path& path, const std::string& shown, bool is_main) {
    std::ifstream in(path);
    if (!in) throw InputError(shown + ": cannot open the deck");
    stack_.push_back({fs::weakly_canonical(path), shown});

    std::string raw;
    int line_number = 0;
    bool seen_any_keyword = false;
    bool in_include = false;
    bool include_named = false;  // the open *INCLUDE has had a file name
    SourceLocation include_where;
    auto close_include = [&]() {
      if (in_include && !include_named)
        throw InputError(include_where, "INCLUDE", "FILENAME", "required, but no file name follows *INCLUDE");
      in_include = false;
    };
    bool in_block = false;    // a keyword of this file is open and takes data lines
    bool in_comment = false;  // *COMMENT: its lines, up to the next keyword, are notes
    while (std::getline(in, raw)) {
      ++line_number;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      const SourceLocation where{shown, line_number};
      // A UTF-8 byte order mark (editors on Windows write one) is not part of the first line; a
      // UTF-16 file would be read as garbage, so it is refused by name.
      if (line_number == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);
      if (line_number == 1 && (raw.rfind("\xFF\xFE", 0) == 0 || raw.rfind("\xFE\xFF", 0) == 0))
        throw InputError(where, "", "", "the file is UTF-16 text: save it as UTF-8 or ASCII");
      if (!raw.empty() && raw[0] == '$') continue;
      if (trim(raw).empty()) {
        // A blank line inside a keyword is a card of defaults (LS-DYNA's rule); elsewhere it is nothing.
        if (in_block) blocks.back().lines.push_back({"", where});
        continue;
      }

      if (raw[0] == '*') {
        in_comment = false;
        const std::string head = trim(raw.substr(1));
        const std::string name = to_upper(head.substr(0, head.find_first_of(" \t")));
        if (name.empty()) throw InputError(where, "", "", "a '*' with no keyword name");
        close_include();
        in_block = false;
        if (!seen_any_keyword && is_main && name != "KEYWORD")
          throw InputError(where, name, "", "the deck must start with *KEYWORD");
        seen_any_keyword = true;
        if (name == "KEYWORD") continue;  // also allowed at the top of an included file
        if (name == "COMMENT") {
          in_comment = true;
          continue;
        }
        if (name == "END") break;  // text after *END is ignored (in an include: the rest of that file)
        if (name == "INCLUDE") {
          in_include = true;
          include_named = false;
          include_where = where;
          continue;
        }
        blocks.push_back({name, where, {}});
        in_block = true;
        continue;
      }

      if (in_comment) continue;
      if (in_include) {
        include_named = true;
        include(trim(raw), where, path);
        continue;
      }
      if (!in_block) throw InputError(where, "", "", "data line before any keyword: '" + trim(raw) + "'");
      blocks.back().lines.push_back({raw, where});
    }
    close_include();
    if (is_main && !seen_any_keyword)
      throw InputError(SourceLocation{shown, 1}, "KEYWORD", "", "the deck has no *KEYWORD card (is this a deck?)");
    stack_.pop_back();
  }

 private:
  std::vector<OpenFile> stack_;

  void include(const std::string& name, const SourceLocation& where, const fs::path& including_file) {
    const fs::path target = fs::path(name).is_absolute() ? fs::path(name) : including_file.parent_path() / name;
    std::error_code ec;
    if (!fs::is_regular_file(target, ec))
      throw InputError(where, "INCLUDE", "FILENAME", "cannot open '" + name + "' (looked for " + target.string() + ")");
    const fs::path canonical = fs::weakly_canonical(target);
    for (const OpenFile& open : stack_) {
      if (open.canonical == canonical) {
        std::string chain;
        for (const OpenFile& f : stack_) chain += f.shown + " -> ";
        throw InputError(where, "INCLUDE", "FILENAME", "include cycle: " + chain + target.string());
      }
    }
    read(target, target.lexically_normal().string(), false);
  }
};

}  // namespace

std::vector<KeywordBlock> read_keyword_blocks(const std::string& deck_path) {
  DeckFileReader reader;
  reader.read(fs::path(deck_path), deck_path, true);
  return std::move(reader.blocks);
}

}  // namespace pdamp
