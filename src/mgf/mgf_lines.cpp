#include "mgf/mgf_lines.h"

namespace entropic {

std::vector<MgfLine> split_mgf_lines(const std::string& text) {
  std::vector<MgfLine> lines;
  MgfLine current;
  std::string word;
  int physical = 1;
  current.number = 1;
  auto end_word = [&] {
    if (!word.empty()) current.words.push_back(std::move(word));
    word.clear();
  };
  auto end_line = [&] {
    end_word();
    if (!current.words.empty()) lines.push_back(std::move(current));
    current = MgfLine{};
    current.number = physical;
  };
  // A UTF-8 byte-order mark, which some editors write, is not part of the first line.
  size_t start = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  for (size_t i = start; i < text.size(); ++i) {
    char c = text[i];
    bool newline = c == '\n' || c == '\r';
    if (c == '\\') {
      // A backslash right before a line end joins the next line, as whitespace.
      size_t j = i + 1;
      if (j < text.size() && (text[j] == '\n' || text[j] == '\r')) {
        if (text[j] == '\r' && j + 1 < text.size() && text[j + 1] == '\n') ++j;
        i = j;
        ++physical;
        end_word();
        continue;
      }
    }
    if (newline) {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      ++physical;
      end_line();
    } else if (c == ' ' || c == '\t' || c == '\f' || c == '\v') {
      end_word();
    } else {
      word.push_back(c);
    }
  }
  end_line();
  return lines;
}

}  // namespace entropic
